// The band's fit at a point and at three points a small step from it along the axes, in one pass over
// the points: the field and its gradient by forward differences (vertex_normals.cpp's normals,
// rim_refinement.cpp's Newton steps onto the zero set).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>

#include "spatial/grid.hpp"
#include "spatial/vec.hpp"

namespace brink::surface {

// The band's field (PointSetField's: the fit at x of the points within 3h, Gaussian weights, NaN
// beyond `band` of every point) at x and at x + step along each axis, in one pass over the points:
// the shifted weights are w exp(e) with e = (2 step p_k - step^2) / h^2, |e| < 1e-2, from a cubic
// Taylor polynomial (relative error e^4 / 24 < 1e-9) instead of three more exponentials.
template <class Fit>
std::array<double, 4> field_and_steps(const SparseGrid<3>& grid, std::span<const double> normals,
                                      const Vec<3>& x, double h, double band, double step) {
  const double inv_h2 = 1.0 / (h * h), cutoff2 = 9.0 * h * h;
  std::array<Fit, 4> fits;
  double nearest = INFINITY;
  grid.for_each_within(x, 3.0 * h + step, [&](std::uint32_t s, double r2) {
    const double* m = &normals[3 * std::size_t(grid.input_index(s))];
    const Vec<3> n = {m[0], m[1], m[2]}, p = grid.local_point(s) - x;
    nearest = std::min(nearest, r2);
    const double w = std::exp(-r2 * inv_h2);
    if (r2 <= cutoff2) fits[0].add(w, p, n, r2);
    for (int k = 0; k < 3; ++k) {
      Vec<3> q = p;
      q[k] -= step;
      const double r2k = r2 - 2.0 * step * p[k] + step * step;
      if (r2k > cutoff2) continue;
      const double e = (2.0 * step * p[k] - step * step) * inv_h2;
      fits[k + 1].add(w * (1.0 + e * (1.0 + e * (0.5 + e / 6.0))), q, n, r2k);
    }
  });
  if (nearest > band * band) return {NAN, NAN, NAN, NAN};
  return {fits[0].distance(), fits[1].distance(), fits[2].distance(), fits[3].distance()};
}

}  // namespace brink::surface
