// Exact area comparison of two curve sets with CGAL's Boolean operations on polygons.
#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_set_2.h>
#include <fmt/format.h>

#include "brink/curve.hpp"
#include "brink/error.hpp"

namespace brink {
namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Polygon = CGAL::Polygon_2<Kernel>;
using PolygonSet = CGAL::Polygon_set_2<Kernel>;

// The region a set encloses, even-odd: each curve toggles its inside, so a hole inside a droplet and a
// droplet inside that hole come out right whatever their orientation.
PolygonSet region(const CurveSet& set, const char* which) {
  PolygonSet r;
  for (std::size_t c = 0; c < set.curves.size(); ++c) {
    Polygon p;
    for (const auto& q : set.curves[c].points) p.push_back(Kernel::Point_2(q[0], q[1]));
    if (p.size() < 3) continue;
    if (!p.is_simple())
      throw InputError(fmt::format("symmetric difference: curve {} of the {} set is not simple", c, which));
    if (p.is_clockwise_oriented()) p.reverse_orientation();
    r.symmetric_difference(p);
  }
  return r;
}

}  // namespace

double symmetric_difference_area(const CurveSet& a, const CurveSet& b) {
  PolygonSet s = region(a, "first");
  s.symmetric_difference(region(b, "second"));
  std::vector<CGAL::Polygon_with_holes_2<Kernel>> parts;
  s.polygons_with_holes(std::back_inserter(parts));
  Kernel::FT area = 0;
  for (const auto& part : parts) {
    area += part.outer_boundary().area();
    for (auto h = part.holes_begin(); h != part.holes_end(); ++h) area += h->area();  // holes are clockwise
  }
  return CGAL::to_double(area);
}

}  // namespace brink
