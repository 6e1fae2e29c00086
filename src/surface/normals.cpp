// Boundary normals from the gradient of a Gaussian-smoothed colour field, summed over the sparse grid.
#include "brink/normals.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <cmath>
#include <utility>
#include <vector>

#include "brink/error.hpp"
#include "spatial/grid.hpp"
#include "sph/particles.hpp"
#include "validation/checks.hpp"
#include "validation/interrupt.hpp"
#include "validation/team.hpp"

namespace brink {
namespace {

void check(const ValidatedPoints& points, std::span<const std::uint8_t> is_boundary, const NormalOptions& o) {
  const Checks check{"normals"};
  if (is_boundary.size() != points.size())
    throw InputError(
        fmt::format("normals: {} boundary flags for {} particles", is_boundary.size(), points.size()));
  check.positive("rho", o.rho);
  check.non_negative("h", o.h);
  if (!(o.support >= 1.0 && o.support <= 10.0))
    throw InputError(fmt::format("normals: support must be in [1, 10] (got {})", o.support));
  check.threads(o.threads);
}

template <int D>
std::vector<double> compute(std::span<const double> coordinates, const Vec<D>& lower,
                            std::span<const std::uint8_t> is_boundary, double h, double support,
                            int threads) {
  const int team = team_size(threads);
  // Cells of half the support: a search spans 5 cells per axis and skips those beyond the ball. With
  // the row-wise search and the branch-free gathering below, the 113K bunny's normals take 0.052 CPU s
  // (0.093 s cell by cell, the same bits); cells of 0.6 or 1 times the support: 0.049 s, 0.4: 0.062 s.
  // The grid reads the coordinates in place.
  SparseGrid<D> grid;
  grid.build(coordinates, lower, 0.5 * support * h, team);

  std::vector<std::uint32_t> slots;  // boundary particles in slot order, which keeps neighbours close
  for (std::uint32_t s = 0; s < grid.point_count(); ++s)
    if (is_boundary[grid.input_index(s)]) slots.push_back(s);

  std::vector<double> normals(coordinates.size(), 0.0);
  const double radius = support * h, radius2 = radius * radius;
  const double inv_h2 = 1.0 / (h * h);
  InterruptCheck stop;  // Ctrl-C from Python: the rest of the particles are skipped
  sph::parallel_for(static_cast<std::uint32_t>(slots.size()), team, [&](std::uint32_t b) {
    if (stop.requested()) return;
    const std::uint32_t s = slots[b];
    const Vec<D>& xs = grid.local_point(s);
    // The neighbours within the radius, in slot order, gathered without a branch (whether a particle
    // of a row lies within is a coin flip for the branch predictor), then summed.
    static thread_local std::vector<std::pair<std::uint32_t, double>> near;
    std::size_t count = 0;
    auto add = [&](std::uint32_t t) {
      const double d2 = squared_distance<D>(grid.local_point(t), xs);
      near[count] = {t, d2};
      count += d2 <= radius2;
    };
    // The grid's runs of slots near the ball: one a row of cells (a hashed table's row is one
    // lookup, where this file's own walk looked up each row's end cells, one probe each).
    grid.for_each_run_within(xs, radius, [&](std::uint32_t begin, std::uint32_t end) {
      if (near.size() < count + (end - begin)) near.resize(2 * (count + (end - begin)));
      for (std::uint32_t t = begin; t < end; ++t) add(t);
    });
    // -grad W(p_i - p_j) is proportional to exp(-r^2 / h^2) (p_i - p_j): the constant factor 2 / h^2 and
    // the normalisation of W drop out of the direction.
    Vec<D> n{};
    double total = 0.0;
    for (std::size_t j = 0; j < count; ++j) {
      const auto [t, r2] = near[j];
      // Single precision is ample for a weight (1e-7 of it turns a normal by 1e-7 rad) and its exp
      // takes half the time.
      const double w = std::exp(static_cast<float>(-r2 * inv_h2));
      const Vec<D>& xt = grid.local_point(t);
      for (int k = 0; k < D; ++k) n[k] += w * (xs[k] - xt[k]);
      total += w;
    }
    // Balanced: the sum is below rounding of its terms (each at most w * support * h long).
    const double length = std::sqrt(squared_norm<D>(n));
    if (!(length > 1e-9 * h * total)) return;
    double* out = &normals[std::size_t(grid.input_index(s)) * D];
    for (int k = 0; k < D; ++k) out[k] = n[k] / length;
  });
  stop.throw_if_requested("normals");
  return normals;
}

}  // namespace

std::vector<double> boundary_normals(std::span<const double> coordinates, int dim,
                                     std::span<const std::uint8_t> is_boundary,
                                     const NormalOptions& options) {
  return boundary_normals(check_points(coordinates, dim, "normals"), is_boundary, options);
}

std::vector<double> boundary_normals(const ValidatedPoints& points, std::span<const std::uint8_t> is_boundary,
                                     const NormalOptions& options) {
  check(points, is_boundary, options);
  const double h = options.h > 0.0 ? options.h : options.rho;
  return sph::with_dim(points.dim(), [&](auto d) {
    constexpr int D = decltype(d)::value;
    return compute<D>(points.coordinates(), points.lower<D>(), is_boundary, h, options.support,
                      options.threads);
  });
}

}  // namespace brink
