// Neighbour lists for the exact test: the particles of the 3^D grid cells around one cell (edge 2 rho),
// gathered once and filtered per particle of that cell, nearest first.
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <vector>

#include "core/grid.hpp"
#include "exact/cell_reach.hpp"

namespace brink::exact {

template <int D>
class NeighbourBlock {
 public:
  // Collects the particles of grid cell c and of the cells around it.
  void gather(const SparseGrid<D>& grid, std::size_t c) {
    for (auto& x : x_) x.clear();
    const CellCoord<D>& centre = grid.cell(c);
    CellCoord<D> off;
    off.fill(-1);
    while (true) {
      CellCoord<D> at;
      for (int k = 0; k < D; ++k) at[k] = centre[k] + off[k];
      if (const std::int32_t id = grid.find(at); id >= 0)
        for (std::uint32_t s = grid.cell_begin(id); s < grid.cell_end(id); ++s)
          for (int k = 0; k < D; ++k) x_[k].push_back(grid.local_point(s)[k]);
      int k = 0;
      while (k < D && off[k] == 1) off[k++] = -1;
      if (k == D) break;
      ++off[k];
    }
  }

  // The gathered particles within distance sqrt(near2) of p, relative to p, nearest first (equal
  // distances in gathering order, so the order never depends on threads). Particles at p itself are
  // left out: a twin cannot cover its twin's sphere.
  void nearest_first(const Vec<D>& p, double near2, std::vector<Neighbour<D>>& out) {
    const std::size_t m = x_[0].size();
    d2_.resize(m);
    kept_.resize(m);
    std::array<const double*, D> x;
    for (int k = 0; k < D; ++k) x[k] = x_[k].data();
    double* d2 = d2_.data();
    for (std::size_t b = 0; b < m; ++b) {  // vectorises
      double s = 0.0;
      for (int k = 0; k < D; ++k) s += (x[k][b] - p[k]) * (x[k][b] - p[k]);
      d2[b] = s;
    }
    // Keep the candidates within reach (branch-free: they are accepted at random).
    std::size_t count = 0;
    for (std::size_t b = 0; b < m; ++b) {
      kept_[count] = static_cast<std::uint32_t>(b);
      count += d2[b] > 0.0 && d2[b] <= near2;
    }
    // A counting sort by distance bucket leaves an almost sorted list that a final insertion sort
    // finishes cheaply: far fewer mispredicted branches than a comparison sort. About one bucket per
    // candidate keeps the insertion sort linear (a fixed 32 buckets made it most of the time at 270
    // candidates, rho = 2 spacings).
    keys_.resize(count);
    const std::size_t buckets = std::clamp<std::size_t>(std::bit_ceil(count), 32, 4096);
    start_.assign(buckets + 1, 0);
    std::uint32_t* start = start_.data();
    const double scale = static_cast<double>(buckets) / near2;
    const double last = static_cast<double>(buckets - 1);
    for (std::size_t i = 0; i < count; ++i) {
      const std::uint32_t b = kept_[i];
      const auto bucket = static_cast<std::uint32_t>(std::min(d2[b] * scale, last));
      keys_[i] = {d2[b], b, bucket};
      ++start[bucket + 1];
    }
    for (std::size_t i = 0; i < buckets; ++i) start[i + 1] += start[i];
    sorted_.resize(count);
    for (std::size_t i = 0; i < count; ++i) sorted_[start[keys_[i].bucket]++] = keys_[i];
    for (std::size_t i = 1; i < count; ++i) {
      const Key key = sorted_[i];
      std::size_t j = i;
      for (; j > 0 && before(key, sorted_[j - 1]); --j) sorted_[j] = sorted_[j - 1];
      sorted_[j] = key;
    }
    out.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
      for (int k = 0; k < D; ++k) out[i].rel[k] = x_[k][sorted_[i].index] - p[k];
      out[i].d2 = sorted_[i].d2;
    }
  }

 private:
  struct Key {
    double d2;
    std::uint32_t index;   // in gathering order
    std::uint32_t bucket;  // floor(d2 / near2 * buckets)
  };
  static bool before(const Key& a, const Key& b) {
    return a.d2 < b.d2 || (a.d2 == b.d2 && a.index < b.index);
  }

  std::array<std::vector<double>, D> x_;  // gathered positions, one array per axis
  std::vector<double> d2_;
  std::vector<std::uint32_t> kept_;
  std::vector<Key> keys_, sorted_;
  std::vector<std::uint32_t> start_;
};

}  // namespace brink::exact
