// Viewpoint placement (paper, Sec. 3.1): centres of empty cells next to full cells, and points inside
// cavities found from the particles of cells that are surrounded by full cells (Eq. 3).
#pragma once

#include <vector>

#include "brink/options.hpp"
#include "brink/result.hpp"
#include "spatial/grid.hpp"

namespace brink {

template <int D>
struct ViewpointSet {
  std::vector<Vec<D>> local_positions;  // relative to the grid origin
  std::vector<ViewpointKind> kinds;
  std::size_t empty_cell_count = 0;
  std::size_t cavity_count = 0;
  std::size_t cavity_free_cell_count = 0;  // candidate cells all of whose halves CavityCover proved free

  void clear() {
    local_positions.clear();
    kinds.clear();
    empty_cell_count = cavity_count = cavity_free_cell_count = 0;
  }
};

// Relative size of delta_i (against rho) below which it counts as zero: on a regular lattice the
// neighbour mean equals p_i up to rounding, and a direction made of rounding noise is meaningless.
inline constexpr double cavity_delta_tolerance = 1e-9;

// Fills `out` with the viewpoints of the grid, empty-cell ones first, each group in grid order, so the
// list is the same for any thread count. `duplicate_of_previous[s]` marks sorted slots whose position
// repeats the previous slot's (they yield no second cavity viewpoint).
template <int D>
void place_viewpoints(const SparseGrid<D>& grid, std::span<const std::uint8_t> duplicate_of_previous,
                      const DetectOptions& options, int threads, ViewpointSet<D>& out);

extern template void place_viewpoints<2>(const SparseGrid<2>&, std::span<const std::uint8_t>,
                                         const DetectOptions&, int, ViewpointSet<2>&);
extern template void place_viewpoints<3>(const SparseGrid<3>&, std::span<const std::uint8_t>,
                                         const DetectOptions&, int, ViewpointSet<3>&);

}  // namespace brink
