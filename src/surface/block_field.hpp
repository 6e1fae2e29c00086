// A scalar field sampled at the vertices of a uniform grid, only in the blocks of vertices where it
// can reach the contour level; everywhere else it holds a constant `outside` value. What marching
// tetrahedra contours.
#pragma once

#include <cstdint>
#include <vector>

#include "spatial/grid.hpp"
#include "spatial/vec.hpp"

namespace brink::surface {

class BlockField {
 public:
  static constexpr int edge = 8;  // vertices per block and axis
  static constexpr int per_block = edge * edge * edge;

  // Vertex (i, j, k) of the grid lies at origin + spacing * (i, j, k); block b holds the vertices
  // edge * b + (0..edge-1) on each axis, axis 0 fastest. `blocks` must be sorted (cell_before) and
  // unique.
  BlockField(const Vec<3>& origin, double spacing, std::vector<CellCoord<3>> blocks, double outside);

  // Fills every block's values: value(position) for each vertex, blocks shared by `threads` threads.
  template <class F>
  void fill(int threads, F&& value);

  const Vec<3>& origin() const { return origin_; }
  double spacing() const { return spacing_; }
  double outside() const { return outside_; }
  std::size_t block_count() const { return blocks_.size(); }
  const CellCoord<3>& block(std::size_t b) const { return blocks_[b]; }
  // Index of a block, or -1 where the field is not sampled.
  std::int32_t find(const CellCoord<3>& block) const { return table_.find(block); }
  const double* values(std::size_t b) const { return &values_[b * per_block]; }
  Vec<3> position(std::int64_t i, std::int64_t j, std::int64_t k) const {
    return {origin_[0] + spacing_ * static_cast<double>(i), origin_[1] + spacing_ * static_cast<double>(j),
            origin_[2] + spacing_ * static_cast<double>(k)};
  }

 private:
  Vec<3> origin_;
  double spacing_;
  std::vector<CellCoord<3>> blocks_;
  CellTable<3> table_;
  std::vector<double> values_;
  double outside_;
};

template <class F>
void BlockField::fill(int threads, F&& value) {
  const auto n = static_cast<std::int64_t>(blocks_.size());
#pragma omp parallel for num_threads(threads) schedule(dynamic, 4)
  for (std::int64_t b = 0; b < n; ++b) {
    const CellCoord<3>& c = blocks_[b];
    double* out = &values_[static_cast<std::size_t>(b) * per_block];
    for (int z = 0; z < edge; ++z)
      for (int y = 0; y < edge; ++y)
        for (int x = 0; x < edge; ++x)
          *out++ = value(position(edge * c[0] + x, edge * c[1] + y, edge * c[2] + z));
  }
}

}  // namespace brink::surface
