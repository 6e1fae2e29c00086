#include "hpr/viewpoints.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "hpr/cavity_cover.hpp"
#include "spatial/binned_block.hpp"
#include "spatial/neighbour_cells.hpp"
#include "validation/interrupt.hpp"

namespace brink {

namespace {

// Empty cells with a full neighbour, sorted in the grid's cell order and without repeats.
template <int D>
std::vector<CellCoord<D>> empty_cells_next_to_full(const SparseGrid<D>& grid,
                                                   const std::vector<CellCoord<D>>& offsets,
                                                   std::span<const std::int32_t> neighbours, int threads) {
  const std::size_t per_cell = offsets.size();
  const std::int64_t cell_count = static_cast<std::int64_t>(grid.cell_count());
  std::vector<CellCoord<D>> empty;
#pragma omp parallel num_threads(threads)
  {
    std::vector<CellCoord<D>> mine;
#pragma omp for schedule(static) nowait
    for (std::int64_t c = 0; c < cell_count; ++c)
      for (std::size_t o = 0; o < per_cell; ++o)
        if (neighbours[static_cast<std::size_t>(c) * per_cell + o] < 0)
          mine.push_back(shifted<D>(grid.cell(static_cast<std::size_t>(c)), offsets[o]));
#pragma omp critical
    empty.insert(empty.end(), mine.begin(), mine.end());
  }
  if (empty.empty()) return empty;
  // Sorted as packed 64-bit keys when they fit (one cell of room around the full cells' box).
  const CellKeys<D> keys(grid.cells_lo(), grid.cells_hi(), 1);
  if (!keys.fits()) {
    std::sort(empty.begin(), empty.end(), cell_before<D>);
    empty.erase(std::unique(empty.begin(), empty.end()), empty.end());
    return empty;
  }
  std::vector<std::uint64_t> packed(empty.size());
  for (std::size_t i = 0; i < empty.size(); ++i) packed[i] = keys.pack(empty[i]);
  std::sort(packed.begin(), packed.end());
  packed.erase(std::unique(packed.begin(), packed.end()), packed.end());
  empty.resize(packed.size());
  for (std::size_t i = 0; i < packed.size(); ++i) empty[i] = keys.unpack(packed[i]);
  return empty;
}

// Two lanes (one SSE2 register): each keeps its own partial sums, so the loop is branch-free without
// reassociation, and the result does not depend on the thread count.
using Lanes = double __attribute__((vector_size(2 * sizeof(double))));
using LaneMask = std::int64_t __attribute__((vector_size(2 * sizeof(std::int64_t))));

// Eq. 3: V_i = p_i + rho * delta_i / |delta_i|, delta_i = p_i - mean of the particles within 2 rho.
// `block` holds every particle within 2 rho (one cell edge) of p_i, so also every particle that can be
// within clearance * rho < rho of V_i. Returns the viewpoint when delta_i is not zero and no particle
// is closer than clearance * rho.
template <int D>
std::optional<Vec<D>> cavity_viewpoint(const Vec<D>& p, const BinnedBlock<D>& block, double rho,
                                       double clearance) {
  const double reach = 2.0 * rho;
  const double reach2 = reach * reach;
  // Summing offsets q - p (not positions) keeps the mean exact on lattices far from the origin.
  // A select rather than a branch: whether a block particle is inside the ball is a coin toss.
  const Lanes zero = {}, one = zero + 1.0;
  Lanes sum[D] = {}, counts = {};
  block.for_each_row(p, reach, [&](std::uint32_t begin, std::uint32_t end) {
    for (std::uint32_t j = begin; j < end; j += 2) {
      // The second lane of an odd row's last pair reads the next slot (the block is padded) and is
      // masked off.
      const LaneMask valid = LaneMask{j, j + 1} < static_cast<std::int64_t>(end);
      Lanes d[D], d2 = {};
      for (int k = 0; k < D; ++k) {
        d[k] = Lanes{block.axis(k)[j], block.axis(k)[j + 1]} - p[k];
        d2 += d[k] * d[k];
      }
      const LaneMask inside = (d2 <= reach2) & valid;
      for (int k = 0; k < D; ++k) sum[k] += inside ? d[k] : zero;
      counts += inside ? one : zero;
    }
  });
  Vec<D> delta;
  const double count = counts[0] + counts[1];  // >= 1: p itself
  for (int k = 0; k < D; ++k) delta[k] = -(sum[k][0] + sum[k][1]) / count;
  const double length = std::sqrt(squared_norm<D>(delta));
  double magnitude = rho;
  for (int k = 0; k < D; ++k) magnitude = std::max(magnitude, std::abs(p[k]));
  const double noise = 64.0 * std::numeric_limits<double>::epsilon() * magnitude;
  if (!(length > std::max(cavity_delta_tolerance * rho, noise))) return std::nullopt;
  const Vec<D> v = p + (rho / length) * delta;
  if (block.any_closer_than(v, clearance * rho)) return std::nullopt;
  return v;
}

}  // namespace

template <int D>
void place_viewpoints(const SparseGrid<D>& grid, std::span<const std::uint8_t> duplicate_of_previous,
                      const DetectOptions& options, int threads, ViewpointSet<D>& out) {
  out.clear();
  const auto offsets = neighbour_offsets<D>();
  const std::size_t per_cell = offsets.size();
  const auto neighbours = neighbour_table<D>(grid, offsets, threads);
  for (const auto& cell : empty_cells_next_to_full<D>(grid, offsets, neighbours, threads)) {
    out.local_positions.push_back(grid.centre_of(cell));
    out.kinds.push_back(ViewpointKind::empty_cell);
  }
  out.empty_cell_count = out.local_positions.size();
  if (!options.cavity_viewpoints) return;

  // A cell is a cavity candidate when all its neighbours are full (condition (a)); each of its
  // particles proposes one viewpoint, kept when its ball of radius clearance*rho is empty (b).
  const std::int64_t cell_count = static_cast<std::int64_t>(grid.cell_count());
  // Each thread keeps what it finds with its slot; sorting by slot afterwards gives the same list
  // for any schedule, without an array over all particles (cavity viewpoints are few).
  std::vector<std::pair<std::uint32_t, Vec<D>>> found;
  HalfCells<D> halves;
  halves.build(grid, threads);
  std::vector<std::uint8_t> candidate(grid.cell_count());
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::int64_t c = 0; c < cell_count; ++c)
    candidate[c] = std::all_of(neighbours.begin() + c * per_cell, neighbours.begin() + (c + 1) * per_cell,
                               [](std::int32_t n) { return n >= 0; });
  const CavityCover<D> cover(grid, halves, neighbours, offsets, candidate, options.rho,
                             options.cavity_clearance, threads);
  std::size_t free_cells = 0;
  InterruptCheck stop;
#pragma omp parallel num_threads(threads) reduction(+ : free_cells)
  {
    BinnedBlock<D> block;
    std::vector<std::pair<std::uint32_t, Vec<D>>> mine;
#pragma omp for schedule(dynamic, 64) nowait
    for (std::int64_t c = 0; c < cell_count; ++c) {
      if (!candidate[c] || stop.requested()) continue;
      const std::span<const std::int32_t> around(neighbours.data() + c * per_cell, per_cell);
      block.build(grid, halves, static_cast<std::int32_t>(c), around, offsets);
      const unsigned free = cover.free_halves(c, block);
      if (free == (1u << HalfCells<D>::per_cell) - 1) {
        ++free_cells;
        continue;
      }
      const auto& cell = grid.cell(static_cast<std::size_t>(c));
      for (std::uint32_t s = grid.cell_begin(c); s < grid.cell_end(c); ++s)
        if (!duplicate_of_previous[s] &&
            !((free >> HalfCells<D>::half_of(grid.local_point(s), cell, grid.cell_size())) & 1))
          if (const auto v =
                  cavity_viewpoint<D>(grid.local_point(s), block, options.rho, options.cavity_clearance))
            mine.emplace_back(s, *v);
    }
#pragma omp critical
    found.insert(found.end(), mine.begin(), mine.end());
  }
  stop.throw_if_requested("hpr");
  out.cavity_free_cell_count = free_cells;
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [slot, v] : found) {
    out.local_positions.push_back(v);
    out.kinds.push_back(ViewpointKind::cavity);
  }
  out.cavity_count = out.local_positions.size() - out.empty_cell_count;
}

template void place_viewpoints<2>(const SparseGrid<2>&, std::span<const std::uint8_t>, const DetectOptions&,
                                  int, ViewpointSet<2>&);
template void place_viewpoints<3>(const SparseGrid<3>&, std::span<const std::uint8_t>, const DetectOptions&,
                                  int, ViewpointSet<3>&);

}  // namespace brink
