#include "spatial/neighbour_cells.hpp"

#include <algorithm>

namespace brink {

template <int D>
std::vector<CellCoord<D>> neighbour_offsets() {
  std::vector<CellCoord<D>> offsets;
  CellCoord<D> o;
  o.fill(-1);
  while (true) {
    if (std::any_of(o.begin(), o.end(), [](std::int64_t v) { return v != 0; })) offsets.push_back(o);
    int k = 0;
    while (k < D && o[k] == 1) o[k++] = -1;
    if (k == D) break;
    ++o[k];
  }
  return offsets;
}

template <int D>
std::vector<std::int32_t> neighbour_table(const SparseGrid<D>& grid, const std::vector<CellCoord<D>>& offsets,
                                          int threads) {
  const std::size_t per_cell = offsets.size();
  const std::int64_t cell_count = static_cast<std::int64_t>(grid.cell_count());
  std::vector<std::int32_t> table(grid.cell_count() * per_cell);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::int64_t c = 0; c < cell_count; ++c) {
    const auto& cell = grid.cell(static_cast<std::size_t>(c));
    for (std::size_t o = 0; o < per_cell; ++o)
      table[static_cast<std::size_t>(c) * per_cell + o] = grid.find(shifted<D>(cell, offsets[o]));
  }
  return table;
}

template std::vector<CellCoord<2>> neighbour_offsets<2>();
template std::vector<CellCoord<3>> neighbour_offsets<3>();
template std::vector<std::int32_t> neighbour_table<2>(const SparseGrid<2>&, const std::vector<CellCoord<2>>&,
                                                      int);
template std::vector<std::int32_t> neighbour_table<3>(const SparseGrid<3>&, const std::vector<CellCoord<3>>&,
                                                      int);

}  // namespace brink
