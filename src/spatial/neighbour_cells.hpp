// The cells around a grid cell: their offsets, and a table of their indices for every cell.
#pragma once

#include <cstdint>
#include <vector>

#include "spatial/grid.hpp"

namespace brink {

// The 3^D - 1 offsets of a cell's neighbours (diagonals included), axis 0 fastest: the order in which
// the grid sorts cells, so a block read in this order is read in slot order.
template <int D>
std::vector<CellCoord<D>> neighbour_offsets();

template <int D>
CellCoord<D> shifted(const CellCoord<D>& c, const CellCoord<D>& offset) {
  CellCoord<D> r;
  for (int k = 0; k < D; ++k) r[k] = c[k] + offset[k];
  return r;
}

// The index of each cell's neighbours at `offsets` (-1: empty), cell by cell (offsets.size() per cell),
// so that each neighbour is looked up once however many passes read it.
template <int D>
std::vector<std::int32_t> neighbour_table(const SparseGrid<D>& grid, const std::vector<CellCoord<D>>& offsets,
                                          int threads);

extern template std::vector<CellCoord<2>> neighbour_offsets<2>();
extern template std::vector<CellCoord<3>> neighbour_offsets<3>();
extern template std::vector<std::int32_t> neighbour_table<2>(const SparseGrid<2>&,
                                                             const std::vector<CellCoord<2>>&, int);
extern template std::vector<std::int32_t> neighbour_table<3>(const SparseGrid<3>&,
                                                             const std::vector<CellCoord<3>>&, int);

}  // namespace brink
