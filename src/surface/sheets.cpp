#include "surface/sheets.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "methods/particles.hpp"
#include "spatial/grid.hpp"

namespace brink::surface {
namespace {

// Eigenvalues of a symmetric 3x3 matrix (upper triangle), ascending: the trigonometric solution of the
// characteristic cubic (Smith 1961).
std::array<double, 3> eigenvalues(const double a[3][3]) {
  const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
  const double q = (a[0][0] + a[1][1] + a[2][2]) / 3.0;
  const double d0 = a[0][0] - q, d1 = a[1][1] - q, d2 = a[2][2] - q;
  const double p = std::sqrt((d0 * d0 + d1 * d1 + d2 * d2 + 2.0 * off) / 6.0);
  if (p == 0.0) return {q, q, q};
  const double b00 = d0 / p, b11 = d1 / p, b22 = d2 / p;
  const double b01 = a[0][1] / p, b02 = a[0][2] / p, b12 = a[1][2] / p;
  const double det =
      b00 * (b11 * b22 - b12 * b12) - b01 * (b01 * b22 - b12 * b02) + b02 * (b01 * b12 - b11 * b02);
  const double phi = std::acos(std::clamp(0.5 * det, -1.0, 1.0)) / 3.0;
  const double hi = q + 2.0 * p * std::cos(phi), lo = q + 2.0 * p * std::cos(phi + 2.0 * std::numbers::pi / 3.0);
  return {lo, 3.0 * q - hi - lo, hi};
}

}  // namespace

std::vector<std::uint8_t> sheet_particles(const std::vector<Vec<3>>& particles,
                                          std::span<const std::uint8_t> is_boundary, double rho, int threads) {
  std::vector<std::uint8_t> sheet(particles.size(), 0);
  Vec<3> lo = particles.empty() ? Vec<3>{} : particles[0];
  for (const Vec<3>& p : particles)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]);
  SparseGrid<3> grid;
  grid.build(particles, lo, rho, threads);
  constexpr double kThickness = 0.2, kSpan = 0.25;
  methods::parallel_for(static_cast<std::uint32_t>(grid.point_count()), threads, [&](std::uint32_t s) {
    const std::uint32_t i = grid.input_index(s);
    if (!is_boundary[i]) return;
    const Vec<3>& x = grid.local_point(s);
    double m[3][3] = {};
    int count = 0;
    grid.for_each_within(x, rho, [&](std::uint32_t t, double) {
      if (t == s) return;
      const Vec<3> d = grid.local_point(t) - x;
      for (int a = 0; a < 3; ++a)
        for (int b = a; b < 3; ++b) m[a][b] += d[a] * d[b];
      ++count;
    });
    if (count < 3) return;
    const std::array<double, 3> e = eigenvalues(m);
    sheet[i] = e[1] >= kSpan * e[2] && e[0] <= kThickness * kThickness * rho * rho * count;
  });
  return sheet;
}

}  // namespace brink::surface
