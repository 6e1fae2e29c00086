// A scalar field sampled at the vertices of a uniform grid in 2D or 3D, only in the blocks of vertices
// where it can reach the contour level (the band around the boundary particles); everywhere else it
// holds a constant `outside` value (NaN: unknown, no cell touching it is contoured). What marching
// squares (2D, curve/) and marching tetrahedra (3D, surface/) contour.
#pragma once

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <memory>
#include <new>
#include <utility>
#include <vector>

#include "spatial/grid.hpp"
#include "spatial/vec.hpp"
#include "validation/interrupt.hpp"

namespace brink::band {

template <int D, int Edge>
class BlockGrid {
 public:
  static constexpr int dim = D;
  static constexpr int edge = Edge;  // vertices per block and axis
  static constexpr int per_block = [] {
    int n = 1;
    for (int k = 0; k < D; ++k) n *= Edge;
    return n;
  }();

  // Vertex v of the grid lies at origin + spacing * v; block b holds the vertices edge * b + (0..edge-1)
  // on each axis, axis 0 fastest. `blocks` must be sorted (cell_before) and unique.
  BlockGrid(const Vec<D>& origin, double spacing, std::vector<CellCoord<D>> blocks, double outside);
  // The same with the blocks' values left unwritten, for a caller that fills them next (fill_blocks
  // writes every vertex): the values' first write is then the fill's, shared by its threads, with no
  // pass of `outside` over them first.
  struct Unfilled {};
  BlockGrid(const Vec<D>& origin, double spacing, std::vector<CellCoord<D>> blocks, double outside, Unfilled);

  // Fills every block's values: value(position) for each vertex, blocks shared by `threads` threads
  // (`lipschitz` as below).
  template <class F>
  void fill(int threads, F&& value, double lipschitz = 0.0) {
    fill_blocks(
        threads, [&](const Vec<D>&, const Vec<D>&) { return [&](const Vec<D>& x) { return value(x); }; },
        lipschitz);
  }

  // The same with make(lo, hi) giving each block its own value function for the vertices in the box
  // [lo, hi] (a field gathers the points near the block once). With `lipschitz` > 0 the value is
  // taken to change by at most that much per unit length (a distance: 1), and is first computed on
  // every other vertex: a cell of 2 x ... x 2 grid cells whose corners share a sign and lie farther
  // from zero than lipschitz x its diagonal cannot hold the zero level set, and its vertices get the
  // corners' sign and least magnitude instead of their own values. Every vertex of an edge that the
  // level 0 crosses keeps its computed value. Deterministic for any thread count. Returns the number
  // of values computed.
  template <class Make>
  std::size_t fill_blocks(int threads, Make&& make, double lipschitz = 0.0);

  const Vec<D>& origin() const { return origin_; }
  double spacing() const { return spacing_; }
  double outside() const { return outside_; }
  std::size_t block_count() const { return blocks_.size(); }
  const CellCoord<D>& block(std::size_t b) const { return blocks_[b]; }
  // Index of a block, or -1 where the field is not sampled.
  std::int32_t find(const CellCoord<D>& block) const { return table_.find(block); }
  const double* values(std::size_t b) const { return &values_[b * per_block]; }
  // The value at grid vertex v; outside() where no block holds it.
  double value_at(const CellCoord<D>& v) const;
  Vec<D> position(const CellCoord<D>& v) const {
    Vec<D> p;
    for (int k = 0; k < D; ++k) p[k] = origin_[k] + spacing_ * static_cast<double>(v[k]);
    return p;
  }
  template <class... I>
  requires(sizeof...(I) == D) Vec<D> position(I... v)
  const { return position(CellCoord<D>{static_cast<std::int64_t>(v)...}); }

 private:
  // What an interrupted fill says: the stage of each dimension's stack.
  static constexpr const char* kStage = D == 2 ? "curves" : "surface";

  Vec<D> origin_;
  double spacing_;
  std::vector<CellCoord<D>> blocks_;
  CellTable<D> table_;
  // Like std::allocator, but resize() leaves a double as it was (unwritten) instead of zeroing it.
  template <class T>
  struct Uninitialised : std::allocator<T> {
    template <class U>
    struct rebind {
      using other = Uninitialised<U>;
    };
    using std::allocator<T>::allocator;
    template <class U>
    void construct(U* p) noexcept {
      ::new (static_cast<void*>(p)) U;
    }
    template <class U, class... A>
    void construct(U* p, A&&... a) {
      ::new (static_cast<void*>(p)) U(std::forward<A>(a)...);
    }
  };
  std::vector<double, Uninitialised<double>> values_;
  double outside_;
};

template <int D, int Edge>
template <class Make>
std::size_t BlockGrid<D, Edge>::fill_blocks(int threads, Make&& make, double lipschitz) {
  constexpr int kStep = 2, kCoarse = Edge / kStep + 1, kCells = Edge / kStep;
  constexpr int kCorners = 1 << D;
  constexpr int kCoarseCount = [] {
    int n = 1;
    for (int k = 0; k < D; ++k) n *= kCoarse;
    return n;
  }();
  constexpr int kCellCount = [] {
    int n = 1;
    for (int k = 0; k < D; ++k) n *= kCells;
    return n;
  }();
  static_assert(kStep == 2 && Edge % kStep == 0, "a coarse cell's vertices are the bits of its index");
  constexpr int kInCell = 1 << D;  // kStep^D vertices of the fine grid per coarse cell
  const auto n = static_cast<std::int64_t>(blocks_.size());
  const double reach = lipschitz * kStep * spacing_ * std::sqrt(static_cast<double>(D));
  std::size_t computed = 0;
  InterruptCheck stop;  // Ctrl-C from Python: the rest of the blocks are skipped
  // Blocks from the last: a block's upper faces are its upper neighbours' first layers, whose coarse
  // values those blocks (earlier in this order) have usually written by then; such a value is read,
  // not computed again (the same position, the same bits: every field here gives a position the same
  // value from any block around it). Counted as computed, so the count does not depend on the
  // schedule. `done[b]`: block b's values are all written. Each thread takes one run of neighbouring
  // blocks (a static schedule): then a block's upper neighbours are nearly always its own thread's and
  // done, and the threads write apart (dynamic chunks cost the 113K bunny's fill 4 % more CPU at 2
  // threads).
  std::vector<std::atomic<std::uint8_t>> done(lipschitz > 0.0 ? blocks_.size() : 0);
#pragma omp parallel for num_threads(threads) schedule(static) reduction(+ : computed)
  for (std::int64_t i = 0; i < n; ++i) {
    const std::int64_t b = n - 1 - i;
    if (stop.requested()) continue;
    CellCoord<D> first;
    CellCoord<D> last;
    for (int k = 0; k < D; ++k) first[k] = Edge * blocks_[b][k], last[k] = first[k] + Edge;
    double* out = &values_[static_cast<std::size_t>(b) * per_block];
    const auto f = make(position(first), position(last));
    auto at = [&](const std::array<int, D>& x) {
      ++computed;
      CellCoord<D> v;
      for (int k = 0; k < D; ++k) v[k] = first[k] + x[k];
      return f(position(v));
    };
    // Vertex x of the block in its array, axis 0 fastest.
    auto node = [&](const std::array<int, D>& x) -> double& {
      int i = 0;
      for (int k = D - 1; k >= 0; --k) i = i * Edge + x[k];
      return out[i];
    };
    // The digits of i in base `base`, axis 0 first.
    auto digits = [](int i, int base) {
      std::array<int, D> x;
      for (int k = 0; k < D; ++k) x[k] = i % base, i /= base;
      return x;
    };
    if (!(lipschitz > 0.0)) {
      for (int i = 0; i < per_block; ++i) {
        const std::array<int, D> x = digits(i, Edge);
        node(x) = at(x);
      }
      continue;
    }
    // Axis 0 fastest; the last layer on each axis lies on the next block's first vertices.
    // The blocks above this one: offset o (bit k: +1 on axis k) -> its index, or -1.
    std::int32_t above[kCorners];
    above[0] = -1;
    for (int o = 1; o < kCorners; ++o) {
      CellCoord<D> c = blocks_[b];
      for (int k = 0; k < D; ++k) c[k] += (o >> k) & 1;
      above[o] = table_.find(c);
    }
    double coarse[kCoarseCount];
    for (int i = 0; i < kCoarseCount; ++i) {
      std::array<int, D> x = digits(i, kCoarse);
      int o = 0, in = 0;  // the block that holds vertex x, and x's index in it
      for (int k = D - 1; k >= 0; --k) {
        x[k] *= kStep;
        o |= (x[k] == Edge) << k;
        in = in * Edge + (x[k] == Edge ? 0 : x[k]);
      }
      const std::int32_t owner = above[o];
      if (owner >= 0 && done[static_cast<std::size_t>(owner)].load(std::memory_order_acquire)) {
        ++computed;
        coarse[i] = values_[static_cast<std::size_t>(owner) * per_block + static_cast<std::size_t>(in)];
      } else {
        coarse[i] = at(x);
      }
    }
    auto coarse_at = [&](const std::array<int, D>& c) -> double {
      int i = 0;
      for (int k = D - 1; k >= 0; --k) i = i * kCoarse + c[k];
      return coarse[i];
    };
    for (int cell = 0; cell < kCellCount; ++cell) {
      const std::array<int, D> c = digits(cell, kCells);
      double least = INFINITY;
      const bool negative = coarse_at(c) < 0.0;
      bool far = true;
      for (int corner = 0; corner < kCorners; ++corner) {
        std::array<int, D> q = c;
        for (int k = 0; k < D; ++k) q[k] += (corner >> k) & 1;
        const double v = coarse_at(q);
        far = far && std::isfinite(v) && (v < 0.0) == negative && std::abs(v) > reach;
        least = std::min(least, std::abs(v));
      }
      for (int in = 0; in < kInCell; ++in) {
        std::array<int, D> x;
        bool on_coarse = true;
        for (int k = 0; k < D; ++k) {
          const int d = (in >> k) & 1;
          x[k] = kStep * c[k] + d;
          on_coarse = on_coarse && d == 0;
        }
        if (on_coarse)
          node(x) = coarse_at(c);
        else
          node(x) = far ? (negative ? -least : least) : at(x);
      }
    }
    done[static_cast<std::size_t>(b)].store(1, std::memory_order_release);
  }
  stop.throw_if_requested(kStage);
  return computed;
}

extern template class BlockGrid<2, 16>;
extern template class BlockGrid<3, 8>;

}  // namespace brink::band
