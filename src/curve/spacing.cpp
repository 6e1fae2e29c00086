// Particle spacing from the Delaunay triangles between interior particles.
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <fmt/format.h>

#include <cmath>
#include <vector>

#include "brink/curve.hpp"
#include "brink/error.hpp"
#include "curve/oriented_points.hpp"
#include "validation/checks.hpp"

namespace brink {

// A Delaunay triangulation of V points spread over an area A has about 2V triangles (Euler), so its
// triangles' mean area is A / (2V) = s^2 / 2 wherever the points are evenly spread, however the
// region is shaped: unlike a count of neighbours within a radius, it is not thinned near the surface
// or in a filament a few particles wide. Only triangles between interior (non-boundary) particles
// count, and none with an edge over 2 rho, which would span a gap rather than the fluid.
double estimate_spacing(std::span<const double> coordinates, std::span<const std::uint8_t> is_boundary,
                        double rho) {
  return estimate_spacing(check_points(coordinates, 2, "spacing"), is_boundary, rho);
}

double estimate_spacing(const ValidatedPoints& particles, std::span<const std::uint8_t> is_boundary,
                        double rho) {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Triangulation = CGAL::Delaunay_triangulation_2<Kernel>;
  const Checks check{"spacing"};
  curve::check_two_dimensional("spacing", particles);
  check.length("rho", rho);
  const std::span<const double> coordinates = particles.coordinates();
  const std::size_t n = particles.size();
  if (is_boundary.size() != n)
    throw InputError(fmt::format("spacing: {} boundary flags for {} particles", is_boundary.size(), n));
  std::vector<Kernel::Point_2> interior;
  for (std::size_t p = 0; p < n; ++p)
    if (!is_boundary[p]) interior.emplace_back(coordinates[2 * p], coordinates[2 * p + 1]);
  Triangulation dt(interior.begin(), interior.end());
  const double longest2 = 4.0 * rho * rho;
  double twice_area = 0.0;
  std::size_t triangles = 0;
  for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f) {
    const auto& a = f->vertex(0)->point();
    const auto& b = f->vertex(1)->point();
    const auto& c = f->vertex(2)->point();
    if (CGAL::squared_distance(a, b) > longest2 || CGAL::squared_distance(b, c) > longest2 ||
        CGAL::squared_distance(c, a) > longest2)
      continue;
    twice_area += std::abs(CGAL::to_double(CGAL::area(a, b, c))) * 2.0;
    ++triangles;
  }
  if (triangles == 0)
    throw InputError(
        fmt::format("spacing: no triangle of interior particles with edges up to 2 rho = {}, so the particle "
                    "spacing cannot be "
                    "estimated: give the spacing or the offset",
                    2.0 * rho));
  return std::sqrt(twice_area / static_cast<double>(triangles));
}

}  // namespace brink
