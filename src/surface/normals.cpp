// Boundary normals from the gradient of a Gaussian-smoothed colour field, summed over the sparse grid.
#include "brink/normals.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <cmath>

#include "brink/error.hpp"
#include "methods/particles.hpp"
#include "spatial/grid.hpp"
#include "spatial/point_copy.hpp"
#include "validation/checks.hpp"

namespace brink {
namespace {

void check(std::span<const double> coordinates, int dim, std::span<const std::uint8_t> is_boundary,
           const NormalOptions& o) {
  const Checks check{"normals"};
  check.positions(coordinates, dim);
  if (is_boundary.size() != coordinates.size() / dim)
    throw InputError(fmt::format("normals: {} boundary flags for {} particles", is_boundary.size(),
                                 coordinates.size() / dim));
  check.positive("rho", o.rho);
  check.non_negative("h", o.h);
  if (!(o.support >= 1.0 && o.support <= 10.0))
    throw InputError(fmt::format("normals: support must be in [1, 10] (got {})", o.support));
  check.threads(o.threads);
}

template <int D>
std::vector<double> compute(std::span<const double> coordinates, std::span<const std::uint8_t> is_boundary,
                            double h, double support, int threads) {
  const int team = threads > 0 ? threads : omp_get_max_threads();
  std::vector<Vec<D>> points;
  const Vec<D> lo = copy_points<D>(coordinates, team, points);
  // Cells of half the support: a search spans 5 cells per axis and skips those beyond the ball. Measured
  // on the 113K bunny: 0.08 s against 0.24 s with cells of h (more cells to look up) and 0.16 s with
  // cells of the whole support (more particles to test).
  SparseGrid<D> grid;
  grid.build(points, lo, 0.5 * support * h, team);

  std::vector<std::uint32_t> slots;  // boundary particles in slot order, which keeps neighbours close
  for (std::uint32_t s = 0; s < grid.point_count(); ++s)
    if (is_boundary[grid.input_index(s)]) slots.push_back(s);

  std::vector<double> normals(coordinates.size(), 0.0);
  const double radius = support * h;
  const double inv_h2 = 1.0 / (h * h);
  methods::parallel_for(static_cast<std::uint32_t>(slots.size()), team, [&](std::uint32_t b) {
    const std::uint32_t s = slots[b];
    const Vec<D>& xs = grid.local_point(s);
    // -grad W(p_i - p_j) is proportional to exp(-r^2 / h^2) (p_i - p_j): the constant factor 2 / h^2 and
    // the normalisation of W drop out of the direction.
    Vec<D> n{};
    double total = 0.0;
    grid.for_each_within(xs, radius, [&](std::uint32_t t, double r2) {
      // Single precision is ample for a weight (1e-7 of it turns a normal by 1e-7 rad) and its exp
      // takes half the time.
      const double w = std::exp(static_cast<float>(-r2 * inv_h2));
      const Vec<D>& xt = grid.local_point(t);
      for (int k = 0; k < D; ++k) n[k] += w * (xs[k] - xt[k]);
      total += w;
    });
    // Balanced: the sum is below rounding of its terms (each at most w * support * h long).
    const double length = std::sqrt(squared_norm<D>(n));
    if (!(length > 1e-9 * h * total)) return;
    double* out = &normals[std::size_t(grid.input_index(s)) * D];
    for (int k = 0; k < D; ++k) out[k] = n[k] / length;
  });
  return normals;
}

}  // namespace

std::vector<double> boundary_normals(std::span<const double> coordinates, int dim,
                                     std::span<const std::uint8_t> is_boundary,
                                     const NormalOptions& options) {
  check(coordinates, dim, is_boundary, options);
  const double h = options.h > 0.0 ? options.h : options.rho;
  return methods::with_dim(dim, [&](auto d) {
    return compute<decltype(d)::value>(coordinates, is_boundary, h, options.support, options.threads);
  });
}

}  // namespace brink
