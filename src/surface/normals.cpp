// Boundary normals from the gradient of a Gaussian-smoothed colour field, summed over the sparse grid.
#include "brink/normals.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "brink/error.hpp"
#include "spatial/grid.hpp"
#include "spatial/grid_build.hpp"
#include "sph/particles.hpp"
#include "surface/normals_at.hpp"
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

// Calls row(begin, end) for the slots of the cells that SparseGrid::for_each_within() reads for a ball
// of `radius` around `centre`, in its order, one row of cells (the same coordinates but on axis 0) at
// a time: the full cells of a row hold consecutive slots, so a row costs a lookup at each end of its
// cells within reach instead of a lookup per cell. `row_all(s)` is called instead for each slot when
// the ball spans more than 16 cells.
template <int D, class Row, class Slot>
void for_each_row_within(const SparseGrid<D>& grid, const Vec<D>& centre, double radius, Row&& row,
                         Slot&& row_all) {
  const double cell = grid.cell_size(), r2 = radius * radius;
  constexpr int kMaxLayers = 16;
  CellCoord<D> lo, hi;
  double gap2[D][kMaxLayers];
  for (int k = 0; k < D; ++k) {
    lo[k] = static_cast<std::int64_t>(std::floor((centre[k] - radius) / cell));
    hi[k] = static_cast<std::int64_t>(std::floor((centre[k] + radius) / cell));
    if (hi[k] - lo[k] >= kMaxLayers) {  // a radius of many cells: not this file's grids
      grid.for_each_within(centre, radius, [&](std::uint32_t s, double) { row_all(s); });
      return;
    }
    // The same gaps as for_each_within(), so that the same cells are read.
    const double margin = rounding_margin(cell, std::abs(centre[k]) + radius);
    for (std::int64_t i = lo[k]; i <= hi[k]; ++i)
      gap2[k][i - lo[k]] = squared_gap(centre[k], static_cast<double>(i) * cell, cell, margin);
  }
  CellCoord<D> c = lo;
  while (true) {
    double across = 0.0;  // the gap on the row's other axes
    for (int k = 1; k < D; ++k) across += gap2[k][c[k] - lo[k]];
    if (across <= r2) {
      // The cells within reach form one run on axis 0 around the centre; its first and last full ones.
      std::int64_t a = lo[0], b = hi[0];
      while (a <= b && gap2[0][a - lo[0]] + across > r2) ++a;
      while (b >= a && gap2[0][b - lo[0]] + across > r2) --b;
      std::int32_t first = -1, last = -1;
      for (; a <= b && first < 0; ++a) {
        c[0] = a;
        first = grid.find(c);
      }
      for (; b >= a && last < 0; --b) {
        c[0] = b;
        last = grid.find(c);
      }
      if (first >= 0) row(grid.cell_begin(first), grid.cell_end(last >= 0 ? last : first));
    }
    if (!next_cell<D>(c, lo, hi, 1)) return;  // axis 0 is the row
  }
}

// Cells of half the support: a search spans 5 cells per axis and skips those beyond the ball. With
// the row-wise search and the branch-free gathering below, the 113K bunny's normals take 0.052 CPU s
// (0.093 s cell by cell, the same bits); cells of 0.6 or 1 times the support: 0.049 s, 0.4: 0.062 s.
constexpr double kCellOverSupport = 0.5;

// compute() on a grid already built (cells of kCellOverSupport * support * h, origin the particles'
// lower corner) over every particle, or over a subset that holds every particle within support * h
// of each flagged one: `particle` gives a grid index's particle index. The grid's order (by cell, then
// position, then index) is total, so a subset listed in index order holds the same neighbours in the
// same order, and each sum is the same.
template <int D, class Particle, class Write>
void compute_in(const SparseGrid<D>& grid, Particle&& particle, std::span<const std::uint8_t> is_boundary,
                double h, double support, int team, Write&& write) {
  std::vector<std::uint32_t> slots;  // boundary particles in slot order, which keeps neighbours close
  for (std::uint32_t s = 0; s < grid.point_count(); ++s)
    if (is_boundary[particle(grid.input_index(s))]) slots.push_back(s);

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
    auto row = [&](std::uint32_t begin, std::uint32_t end) {
      if (near.size() < count + (end - begin)) near.resize(2 * (count + (end - begin)));
      for (std::uint32_t t = begin; t < end; ++t) add(t);
    };
    // A hashed table (a large sparse frame): the grid's own runs, one probe a row instead of one at
    // each end of it; the same slots in the same order, so the same bits.
    if (!grid.dense_table())
      grid.for_each_run_within(xs, radius, row);
    else
      for_each_row_within<D>(grid, xs, radius, row, [&](std::uint32_t t) {
        if (near.size() < count + 1) near.resize(2 * (count + 1));
        add(t);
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
    Vec<D> unit;
    for (int k = 0; k < D; ++k) unit[k] = n[k] / length;
    write(particle(grid.input_index(s)), unit);
  });
  stop.throw_if_requested("normals");
}

// Calls write(i, n) with the unit normal n of each particle i that `is_boundary` flags (by input
// index), or not at all where its neighbourhood is balanced (zero normal); from several threads at
// once, each particle once. The grid reads the coordinates in place.
template <int D, class Write>
void compute(std::span<const double> coordinates, const Vec<D>& lower,
             std::span<const std::uint8_t> is_boundary, double h, double support, int threads,
             Write&& write) {
  const int team = team_size(threads);
  SparseGrid<D> grid;
  grid.build(coordinates, lower, kCellOverSupport * support * h, team);
  compute_in<D>(
      grid, [](std::uint32_t i) { return i; }, is_boundary, h, support, team, write);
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
  std::vector<double> normals(points.coordinates().size(), 0.0);
  sph::with_dim(points.dim(), [&](auto d) {
    constexpr int D = decltype(d)::value;
    compute<D>(points.coordinates(), points.lower<D>(), is_boundary, h, options.support, options.threads,
               [&](std::uint32_t i, const Vec<D>& n) {
                 std::copy(n.begin(), n.end(), &normals[std::size_t(i) * D]);
               });
    return 0;
  });
  return normals;
}

std::vector<double> surface::boundary_normals_at(const ValidatedPoints& points,
                                                 std::span<const std::uint32_t> at,
                                                 const NormalOptions& options, const SparseGrid<3>& particles,
                                                 const Vec<3>& origin) {
  if (points.dim() != 3) throw InputError("normals: boundary_normals_at is for 3D particles");
  std::vector<std::uint8_t> wanted(points.size(), 0);
  std::vector<std::uint32_t> place(points.size(), 0);  // where particle i's normal goes
  for (std::uint32_t k = 0; k < at.size(); ++k) wanted[at[k]] = 1, place[at[k]] = k;
  check(points, wanted, options);
  const double h = options.h > 0.0 ? options.h : options.rho;
  const std::span<const double> xyz = points.coordinates();
  // The particles within the support of one of `at`, found in `particles` a millionth farther (the
  // two frames' positions round differently), in index order.
  const double reach = options.support * h * (1.0 + 1e-6);
  std::vector<std::uint8_t> near(points.size(), 0);
  for (const std::uint32_t i : at) {
    const Vec<3> x = {xyz[3 * i] - origin[0], xyz[3 * i + 1] - origin[1], xyz[3 * i + 2] - origin[2]};
    particles.for_each_within(x, reach, [&](std::uint32_t s, double) { near[particles.input_index(s)] = 1; });
  }
  std::vector<std::uint32_t> subset;
  for (std::uint32_t i = 0; i < near.size(); ++i)
    if (near[i]) subset.push_back(i);
  const int team = team_size(options.threads);
  SparseGrid<3> grid;
  grid.build_with(
      [&](std::size_t j) {
        const std::size_t i = subset[j];
        return Vec<3>{xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
      },
      subset.size(), points.lower<3>(), kCellOverSupport * options.support * h, team);
  std::vector<double> normals(3 * at.size(), 0.0);
  compute_in<3>(
      grid, [&](std::uint32_t j) { return subset[j]; }, wanted, h, options.support, team,
      [&](std::uint32_t i, const Vec<3>& n) {
        std::copy(n.begin(), n.end(), &normals[3 * std::size_t(place[i])]);
      });
  return normals;
}

}  // namespace brink
