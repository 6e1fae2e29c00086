#include "curve/oriented_points.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "brink/error.hpp"

namespace brink::curve {
namespace {

// Boundary particles on one line (or one point) bound no area. Their scatter matrix is singular
// then; the test is relative to its size so that it does not depend on the unit.
void check_not_collinear(const std::vector<Vec<2>>& p) {
  Vec<2> mean{};
  for (const auto& q : p) mean = mean + q;
  mean = (1.0 / static_cast<double>(p.size())) * mean;
  double xx = 0.0, xy = 0.0, yy = 0.0;
  for (const auto& q : p) {
    const Vec<2> d = q - mean;
    xx += d[0] * d[0];
    xy += d[0] * d[1];
    yy += d[1] * d[1];
  }
  const double trace = xx + yy;
  const double det = xx * yy - xy * xy;
  // det / trace^2 is the product of the eigenvalues over the square of their sum: 1/4 for a round set,
  // 0 for a line. Below 1e-12 the narrow side is a millionth of the long one: rounding noise.
  if (!(trace > 0.0) || det <= 1e-12 * trace * trace)
    throw InputError(
        fmt::format("curves: the {} boundary particles lie on one line: they enclose no area", p.size()));
}

}  // namespace

void check_two_dimensional(std::string_view stage, const ValidatedPoints& particles) {
  if (particles.dim() != 2)
    throw InputError(
        fmt::format("{}: closed curves need 2D particles (got dimension {})", stage, particles.dim()));
}

OrientedPoints gather_oriented_points(const ValidatedPoints& particles,
                                      std::span<const std::uint8_t> is_boundary,
                                      std::span<const double> normals) {
  const std::span<const double> coordinates = particles.coordinates();
  const std::size_t n = particles.size();
  if (is_boundary.size() != n)
    throw InputError(fmt::format("curves: {} boundary flags for {} particles", is_boundary.size(), n));
  const std::size_t boundary = static_cast<std::size_t>(
      std::count_if(is_boundary.begin(), is_boundary.end(), [](std::uint8_t b) { return b != 0; }));
  const bool per_particle = normals.size() == 2 * n;
  if (!per_particle && normals.size() != 2 * boundary)
    throw InputError(fmt::format(
        "curves: {} normal components: expected 2 per particle ({}) or 2 per boundary particle ({})",
        normals.size(), 2 * n, 2 * boundary));

  OrientedPoints out;
  out.particles = n;
  out.boundary = boundary;
  std::size_t b = 0;  // index among the boundary particles
  for (std::size_t i = 0; i < n; ++i) {
    if (!is_boundary[i]) continue;
    const double* m = &normals[2 * (per_particle ? i : b)];
    ++b;
    if (!std::isfinite(m[0]) || !std::isfinite(m[1]))
      throw InputError(fmt::format("curves: particle {} has a non-finite normal ({}, {})", i, m[0], m[1]));
    const double length = std::hypot(m[0], m[1]);
    if (length == 0.0) {
      out.unoriented.push_back({coordinates[2 * i], coordinates[2 * i + 1]});
      continue;
    }
    out.points.push_back({coordinates[2 * i], coordinates[2 * i + 1]});
    out.normals.push_back({m[0] / length, m[1] / length});
  }
  if (out.points.size() < 3)
    throw InputError(fmt::format(
        "curves: {} boundary particles with a normal ({} boundary of {} particles): a curve needs at least 3",
        out.points.size(), boundary, n));
  check_not_collinear(out.points);
  if (boundary == n)
    throw InputError(fmt::format(
        "curves: all {} particles are boundary particles: they sample no area (rho below the particle "
        "spacing, or a strip at most two particles across, which the curves do not wrap)",
        n));
  return out;
}

}  // namespace brink::curve
