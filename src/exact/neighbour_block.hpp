// Neighbour lists for the exact test: the particles of the 3^D grid cells around one cell (edge 2 rho),
// gathered once and filtered per particle of that cell, nearest first.
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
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

  // Starts the list of the gathered particles within distance sqrt(near2) of p, relative to p,
  // nearest first (equal distances in gathering order, so the order never depends on threads).
  // Particles at p itself are left out: a twin cannot cover its twin's sphere. Only about the nearest
  // `sorted_first` are sorted now; extend() sorts and appends the rest. The clipping of an interior
  // particle rarely looks past its nearest few, so most lists are never extended (with rho twice the
  // spacing, 270 candidates of which the cell needs about 30).
  void start(const Vec<D>& p, double near2) {
    p_ = p;
    near2_ = near2;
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
    // The inner radius that would hold about sorted_first candidates were the block's particles spread
    // evenly (the 2 rho ball is this share of the 3^D block). Only those are collected now
    // (branch-free: they are accepted at random); extend() collects the rest from the same distances.
    constexpr double ball_share = D == 3 ? 4.0 * M_PI / 3.0 / 27.0 : M_PI / 9.0;
    const double share =
        static_cast<double>(sorted_first) / std::max(1.0, static_cast<double>(m) * ball_share);
    inner2_ = share < 1.0 ? near2 * (D == 3 ? std::cbrt(share * share) : share) : near2;
    const double inner2 = inner2_;
    std::size_t count = 0;
    for (std::size_t b = 0; b < m; ++b) {
      kept_[count] = static_cast<std::uint32_t>(b);
      count += d2[b] > 0.0 && d2[b] <= inner2;
    }
    list_.clear();
    append_sorted(kept_.data(), count, inner2);
    covered2_ = inner2 >= near2 ? std::numeric_limits<double>::infinity() : inner2;
  }

  // The list so far: every candidate with squared distance <= covered2() is in it.
  std::size_t size() const { return list_.size(); }
  const Neighbour<D>& operator[](std::size_t i) const { return list_[i]; }
  double covered2() const { return covered2_; }
  // Appends the remaining candidates, nearest first; false when nothing was left to append.
  bool extend() {
    if (covered2_ == std::numeric_limits<double>::infinity()) return false;
    const std::size_t m = d2_.size();
    const double* d2 = d2_.data();
    const double inner2 = inner2_, near2 = near2_;
    std::size_t count = 0;
    for (std::size_t b = 0; b < m; ++b) {
      kept_[count] = static_cast<std::uint32_t>(b);
      count += d2[b] > inner2 && d2[b] <= near2;
    }
    append_sorted(kept_.data(), count, near2_);
    covered2_ = std::numeric_limits<double>::infinity();
    return true;
  }

 private:
  static constexpr std::size_t sorted_first = 40;
  struct Key {
    double d2;
    std::uint32_t index;   // in gathering order
    std::uint32_t bucket;  // floor(d2 / bound2 * buckets)
  };
  static bool before(const Key& a, const Key& b) {
    return a.d2 < b.d2 || (a.d2 == b.d2 && a.index < b.index);
  }

  // Sorts the candidates (all with squared distance <= bound2) and appends them to the list. A
  // counting sort by distance bucket leaves an almost sorted list that a final insertion sort
  // finishes cheaply: far fewer mispredicted branches than a comparison sort. About one bucket per
  // candidate keeps the insertion sort linear (a fixed 32 buckets made it most of the time at 270
  // candidates).
  void append_sorted(const std::uint32_t* slots, std::size_t count, double bound2) {
    const std::size_t buckets = std::clamp<std::size_t>(std::bit_ceil(count), 32, 4096);
    start_.assign(buckets + 1, 0);
    keys_.resize(count);
    const double scale = static_cast<double>(buckets) / bound2;
    const double last = static_cast<double>(buckets - 1);
    for (std::size_t i = 0; i < count; ++i) {
      const std::uint32_t b = slots[i];
      const auto bucket = static_cast<std::uint32_t>(std::min(d2_[b] * scale, last));
      keys_[i] = {d2_[b], b, bucket};
      ++start_[bucket + 1];
    }
    for (std::size_t i = 0; i < buckets; ++i) start_[i + 1] += start_[i];
    sorted_.resize(count);
    for (std::size_t i = 0; i < count; ++i) sorted_[start_[keys_[i].bucket]++] = keys_[i];
    for (std::size_t i = 1; i < count; ++i) {
      const Key key = sorted_[i];
      std::size_t j = i;
      for (; j > 0 && before(key, sorted_[j - 1]); --j) sorted_[j] = sorted_[j - 1];
      sorted_[j] = key;
    }
    const std::size_t first = list_.size();
    list_.resize(first + count);
    for (std::size_t i = 0; i < count; ++i) {
      Neighbour<D>& nb = list_[first + i];
      for (int k = 0; k < D; ++k) nb.rel[k] = x_[k][sorted_[i].index] - p_[k];
      nb.d2 = sorted_[i].d2;
    }
  }

  std::array<std::vector<double>, D> x_;  // gathered positions, one array per axis
  std::vector<double> d2_;
  std::vector<std::uint32_t> kept_;
  Vec<D> p_{};
  double near2_ = 0.0, covered2_ = 0.0, inner2_ = 0.0;
  std::vector<Key> keys_, sorted_;
  std::vector<std::uint32_t> start_;
  std::vector<Neighbour<D>> list_;
};

}  // namespace brink::exact
