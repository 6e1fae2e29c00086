// exact_boundary(): validation, the neighbour grid, and the parallel loop over its cells.
#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "brink/error.hpp"
#include "brink/exact.hpp"
#include "exact/boundary_flags.hpp"
#include "exact/cell_polygon.hpp"
#include "exact/cell_polyhedron.hpp"
#include "exact/cell_reach.hpp"
#include "exact/neighbour_block.hpp"
#include "spatial/binned_block.hpp"
#include "spatial/grid.hpp"
#include "spatial/grid_build.hpp"
#include "spatial/grid_frame.hpp"
#include "spatial/neighbour_cells.hpp"
#include "validation/interrupt.hpp"
#include "validation/option_ranges.hpp"
#include "validation/team.hpp"

namespace brink {
namespace {

template <int D>
using CellOf = std::conditional_t<D == 2, exact::CellPolygon, exact::CellPolyhedron>;

// Offsets from the lower corner below rho * 2^-200 (but not zero) are refused: the squared distances
// and the cells' plane products of such neighbours underflow, and seven points 1e-262 apart with
// rho = 1 came out all boundary (their bisectors all collapsed onto the particle).
constexpr double kFinestOffset = 0x1p-200;

// The points moved to the lower corner and scaled by a power of two so that rho lies in [1, 2): exact
// (no rounding), and the cell computation then works at the scale it was written for whatever the
// data's unit (exact_grid_frame: `lo` is the frame's origin). They are computed where the grid reads
// them, not stored.
template <int D>
struct RhoUnits {
  std::span<const double> coordinates;
  Vec<D> lo;
  int exponent;

  Vec<D> operator()(std::size_t i) const {
    Vec<D> p;
    for (int k = 0; k < D; ++k) p[k] = std::ldexp(coordinates[i * D + k] - lo[k], -exponent);
    return p;
  }
};

// Throws InputError for offsets the rho units cannot resolve.
template <int D>
void check_offsets(const RhoUnits<D>& units, double rho, int threads) {
  const auto n = static_cast<std::int64_t>(units.coordinates.size() / D);
  std::int64_t bad = n;
#pragma omp parallel for num_threads(threads) reduction(min : bad)
  for (std::int64_t i = 0; i < n; ++i) {
    const Vec<D> local = units(static_cast<std::size_t>(i));
    for (int k = 0; k < D; ++k)
      if (local[k] != 0.0 && local[k] < kFinestOffset) bad = std::min(bad, i);
  }
  if (bad < n) {
    const Vec<D> local = units(static_cast<std::size_t>(bad));
    double offset = 0.0;
    for (int k = 0; k < D; ++k) offset = std::max(offset, local[k]);
    throw InputError(fmt::format(
        "exact: particle {} lies {} from the data's lower corner, finer than rho * 2^-200 (rho = {}): "
        "its cell would underflow; rescale the coordinates or raise rho",
        bad, std::ldexp(offset, units.exponent), rho));
  }
}

// `frame_lower`: the lower corner of the frame these particles are a share of (null: their own).
template <int D>
std::vector<std::uint8_t> label(const ValidatedPoints& points, const ExactOptions& options,
                                const std::array<double, 3>* frame_lower) {
  const std::size_t n = points.size();
  std::vector<std::uint8_t> flags(n, 0);
  if (n == 0) return flags;

  const int threads = team_size(options.threads);
  Vec<D> lo = points.lower<D>();
  if (frame_lower) lo = checked_frame_lower<D>("exact", *frame_lower, lo);
  const GridFrame<D> frame = exact_grid_frame<D>(lo, options.rho);
  const RhoUnits<D> units{points.coordinates(), frame.origin, frame.exponent};
  check_offsets<D>(units, options.rho, threads);
  // Cells of edge 2 rho: the 3^D block around a cell holds every neighbour within 2 rho.
  const double rho = std::ldexp(options.rho, -units.exponent), cell_size = frame.cell;
  SparseGrid<D> grid;  // its sorted copy of the points is the only one
  grid.build_with(units, n, Vec<D>{}, cell_size, threads);

  const double reach = rho * (1.0 - options.tie_tolerance);
  const double reach2 = reach * reach, near2 = cell_size * cell_size;
  const auto cells = static_cast<std::int64_t>(grid.cell_count());
  const auto offsets = neighbour_offsets<D>();
  const auto neighbours = neighbour_table<D>(grid, offsets, threads);
  HalfCells<D> halves;
  halves.build(grid, threads, /*keep_slots=*/true);

  InterruptCheck stop;  // Ctrl-C from Python: the rest of the cells are skipped
#pragma omp parallel num_threads(threads)
  {
    // Per-thread buffers, grown once and reused for every cell.
    exact::NeighbourBlock<D> block;
    CellOf<D> cell;
#pragma omp for schedule(dynamic, 8)
    for (std::int64_t c = 0; c < cells; ++c) {
      if (stop.requested()) continue;
      const std::span<const std::int32_t> around(neighbours.data() + c * offsets.size(), offsets.size());
      block.gather(grid, halves, static_cast<std::int32_t>(c), around, offsets);
      for (std::uint32_t s = grid.cell_begin(c); s < grid.cell_end(c); ++s) {
        // A twin (exact duplicate, the previous slot: the grid orders a cell by position) has its
        // twin's neighbours and so its cell: it takes its flag, as in HPR. k copies of each site
        // once cost k times the cells, each clipped by k copies of every neighbour.
        if (s > grid.cell_begin(c) && grid.local_point(s) == grid.local_point(s - 1)) {
          flags[grid.input_index(s)] = flags[grid.input_index(s - 1)];
          continue;
        }
        block.start(grid.local_point(s), near2);
        flags[grid.input_index(s)] = exact::cell_reaches<D>(cell, block, rho, reach2) ? 1 : 0;
      }
    }
  }
  stop.throw_if_requested("exact");
  return flags;
}

}  // namespace

std::vector<std::uint8_t> exact::boundary_flags(const ValidatedPoints& points, const ExactOptions& options) {
  return points.dim() == 2 ? label<2>(points, options, nullptr) : label<3>(points, options, nullptr);
}

std::vector<std::uint8_t> exact::boundary_flags(const ValidatedPoints& points, const ExactOptions& options,
                                                const std::array<double, 3>& frame_lower) {
  return points.dim() == 2 ? label<2>(points, options, &frame_lower)
                           : label<3>(points, options, &frame_lower);
}

std::vector<std::uint8_t> exact_boundary(std::span<const double> coordinates, int dim,
                                         const ExactOptions& options) {
  validate(options);
  return exact::boundary_flags(check_points(coordinates, dim, "exact"), options);
}

std::vector<std::uint8_t> exact_boundary(std::span<const double> coordinates, int dim,
                                         const ExactOptions& options,
                                         const std::array<double, 3>& frame_lower) {
  validate(options);
  return exact::boundary_flags(check_points(coordinates, dim, "exact"), options, frame_lower);
}

}  // namespace brink
