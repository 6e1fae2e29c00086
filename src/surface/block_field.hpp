// A scalar field sampled at the vertices of a uniform grid, only in the blocks of vertices where it
// can reach the contour level; everywhere else it holds a constant `outside` value (NaN: unknown, no
// cube touching it is contoured). What marching tetrahedra contours.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "spatial/grid.hpp"
#include "spatial/vec.hpp"
#include "validation/interrupt.hpp"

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

  // The same with make(lo, hi) giving each block its own value function for the vertices in the box
  // [lo, hi] (a field gathers the points near the block once). With `lipschitz` > 0 the value is
  // taken to change by at most that much per unit length (a distance: 1), and is first computed on
  // every other vertex: a cube of 2 x 2 x 2 cells whose corners share a sign and lie farther from zero
  // than lipschitz x its diagonal cannot hold the zero level set, and its vertices get the corners'
  // sign and least magnitude instead of their own values. Every vertex of an edge that the level 0
  // crosses keeps its computed value. Deterministic for any thread count. Returns the number of
  // values computed.
  template <class Make>
  std::size_t fill_blocks(int threads, Make&& make, double lipschitz = 0.0);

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
  InterruptCheck stop;  // Ctrl-C from Python: the rest of the blocks are skipped
#pragma omp parallel for num_threads(threads) schedule(dynamic, 4)
  for (std::int64_t b = 0; b < n; ++b) {
    if (stop.requested()) continue;
    const CellCoord<3>& c = blocks_[b];
    double* out = &values_[static_cast<std::size_t>(b) * per_block];
    for (int z = 0; z < edge; ++z)
      for (int y = 0; y < edge; ++y)
        for (int x = 0; x < edge; ++x)
          *out++ = value(position(edge * c[0] + x, edge * c[1] + y, edge * c[2] + z));
  }
  stop.throw_if_requested("surface");
}

template <class Make>
std::size_t BlockField::fill_blocks(int threads, Make&& make, double lipschitz) {
  constexpr int kStep = 2, kCoarse = edge / kStep + 1;
  const auto n = static_cast<std::int64_t>(blocks_.size());
  const double reach = lipschitz * kStep * spacing_ * std::sqrt(3.0);
  std::size_t computed = 0;
  InterruptCheck stop;  // Ctrl-C from Python: the rest of the blocks are skipped
#pragma omp parallel for num_threads(threads) schedule(dynamic, 2) reduction(+ : computed)
  for (std::int64_t b = 0; b < n; ++b) {
    if (stop.requested()) continue;
    const CellCoord<3> first = {edge * blocks_[b][0], edge * blocks_[b][1], edge * blocks_[b][2]};
    double* out = &values_[static_cast<std::size_t>(b) * per_block];
    const auto f = make(position(first[0], first[1], first[2]),
                        position(first[0] + edge, first[1] + edge, first[2] + edge));
    auto at = [&](int x, int y, int z) {
      ++computed;
      return f(position(first[0] + x, first[1] + y, first[2] + z));
    };
    auto node = [&](int x, int y, int z) -> double& { return out[(z * edge + y) * edge + x]; };
    if (!(lipschitz > 0.0)) {
      for (int z = 0; z < edge; ++z)
        for (int y = 0; y < edge; ++y)
          for (int x = 0; x < edge; ++x) node(x, y, z) = at(x, y, z);
      continue;
    }
    // [z][y][x]; the last layer on each axis lies on the next block's first vertices.
    double coarse[kCoarse][kCoarse][kCoarse];
    for (int z = 0; z < kCoarse; ++z)
      for (int y = 0; y < kCoarse; ++y)
        for (int x = 0; x < kCoarse; ++x) coarse[z][y][x] = at(kStep * x, kStep * y, kStep * z);
    for (int cz = 0; cz + 1 < kCoarse; ++cz)
      for (int cy = 0; cy + 1 < kCoarse; ++cy)
        for (int cx = 0; cx + 1 < kCoarse; ++cx) {
          double least = INFINITY;
          const bool negative = coarse[cz][cy][cx] < 0.0;
          bool far = true;
          for (int c = 0; c < 8; ++c) {
            const double v = coarse[cz + (c >> 2)][cy + ((c >> 1) & 1)][cx + (c & 1)];
            far = far && std::isfinite(v) && (v < 0.0) == negative && std::abs(v) > reach;
            least = std::min(least, std::abs(v));
          }
          for (int z = kStep * cz; z < kStep * (cz + 1); ++z)
            for (int y = kStep * cy; y < kStep * (cy + 1); ++y)
              for (int x = kStep * cx; x < kStep * (cx + 1); ++x) {
                if (x % kStep == 0 && y % kStep == 0 && z % kStep == 0)
                  node(x, y, z) = coarse[z / kStep][y / kStep][x / kStep];
                else
                  node(x, y, z) = far ? (negative ? -least : least) : at(x, y, z);
              }
        }
  }
  stop.throw_if_requested("surface");
  return computed;
}

}  // namespace brink::surface
