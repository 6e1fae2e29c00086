// Hull corners through CGAL's convex hull algorithms with exact predicates: the 2D routine, and the 3D
// reference. CGAL reports only extreme points and handles sets of lower dimension.
#include <CGAL/Convex_hull_traits_adapter_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Extreme_points_traits_adapter_3.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/convex_hull_3.h>
#include <CGAL/property_map.h>

#include <numeric>

#include "brink/error.hpp"
#include "hull/hull_corners.hpp"

namespace brink {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

// Per-thread scratch so the hot loop does not allocate.
template <class Point>
struct Scratch {
  std::vector<Point> points;
  std::vector<std::uint32_t> indices;
};

template <class Point>
Scratch<Point>& scratch() {
  thread_local Scratch<Point> s;
  return s;
}

}  // namespace

void hull_corners(std::span<const Vec<2>> points, std::vector<std::uint32_t>& corners) {
  using Point = Kernel::Point_2;
  auto& s = scratch<Point>();
  s.points.clear();
  for (const auto& p : points) s.points.emplace_back(p[0], p[1]);
  s.indices.resize(points.size());
  std::iota(s.indices.begin(), s.indices.end(), 0u);
  using Map = CGAL::Pointer_property_map<Point>::type;
  const Map map = CGAL::make_property_map(s.points);
  try {
    CGAL::convex_hull_2(s.indices.begin(), s.indices.end(), std::back_inserter(corners),
                        CGAL::Convex_hull_traits_adapter_2<Kernel, Map>(map));
  } catch (const std::exception& e) {
    throw InternalError(std::string("visibility: 2D convex hull failed: ") + e.what());
  }
}

void reference_hull_corners(std::span<const Vec<3>> points, std::vector<std::uint32_t>& corners) {
  using Point = Kernel::Point_3;
  auto& s = scratch<Point>();
  s.points.clear();
  for (const auto& p : points) s.points.emplace_back(p[0], p[1], p[2]);
  s.indices.resize(points.size());
  std::iota(s.indices.begin(), s.indices.end(), 0u);
  using Map = CGAL::Pointer_property_map<Point>::type;
  const Map map = CGAL::make_property_map(s.points);
  try {
    CGAL::extreme_points_3(s.indices, std::back_inserter(corners),
                           CGAL::make_extreme_points_traits_adapter(map));
  } catch (const std::exception& e) {
    throw InternalError(std::string("visibility: 3D convex hull failed: ") + e.what());
  }
}

}  // namespace brink
