// Neighbour lists for the exact test: the particles of the 3^D grid cells around one cell (edge 2 rho),
// gathered once and filtered per particle of that cell, nearest first.
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "exact/cell_reach.hpp"
#include "spatial/binned_block.hpp"
#include "spatial/grid.hpp"

namespace brink::exact {

template <int D>
class NeighbourBlock {
 public:
  // Collects the particles of grid cell `centre` and of the cells around it (`neighbours[i]` at
  // `offsets[i]`, -1 when empty). `halves` must keep slots.
  void gather(const SparseGrid<D>& grid, const HalfCells<D>& halves, std::int32_t centre,
              std::span<const std::int32_t> neighbours, std::span<const CellCoord<D>> offsets) {
    std::size_t m = grid.cell_end(centre) - grid.cell_begin(centre);
    for (const std::int32_t id : neighbours)
      if (id >= 0) m += grid.cell_end(id) - grid.cell_begin(id);
    // A crowded block is put in bins of edge rho and read in the few rows that a ball crosses; a
    // small one is copied cell by cell and read whole, since setting up about 20 rows (and the bins)
    // costs more than scanning a few hundred particles.
    by_rows_ = m > whole_scan_limit;
    if (by_rows_) {
      bins_.build(grid, halves, centre, neighbours, offsets);
      for (int k = 0; k < D; ++k) x_[k] = bins_.axis(k);
      slot_ = bins_.slots();
    } else {
      for (auto& a : copy_) a.clear();
      copy_slot_.clear();
      const auto copy_cell = [&](std::int32_t id) {
        if (id < 0) return;
        for (std::uint32_t s = grid.cell_begin(id); s < grid.cell_end(id); ++s) {
          for (int k = 0; k < D; ++k) copy_[k].push_back(grid.local_point(s)[k]);
          copy_slot_.push_back(s);
        }
      };
      copy_cell(centre);
      for (const std::int32_t id : neighbours) copy_cell(id);
      for (int k = 0; k < D; ++k) x_[k] = copy_[k].data();
      slot_ = copy_slot_.data();
    }
    count_ = m;
    at_.resize(m);
    (by_rows_ ? d2_ : all_d2_).resize(m);
  }

  // Starts the list of the gathered particles within distance sqrt(near2) of p, relative to p,
  // nearest first (equal distances in slot order, so the order never depends on threads or on how
  // the block was read). Particles at p itself are left out: a twin cannot cover its twin's sphere.
  // Twins among the candidates are listed once: their bisectors are one plane.
  // Only about the nearest `sorted_first` are collected now; extend() collects the rest. The clipping
  // of an interior particle rarely looks past its nearest few, so most lists are never extended
  // (with rho twice the spacing, 270 candidates of which the cell clips about 11).
  void start(const Vec<D>& p, double near2) {
    p_ = p;
    near2_ = near2;
    // The inner radius that would hold about sorted_first candidates were the block's particles spread
    // evenly (the 2 rho ball is this share of the 3^D block).
    constexpr double ball_share = D == 3 ? 4.0 * M_PI / 3.0 / 27.0 : M_PI / 9.0;
    const double share =
        static_cast<double>(sorted_first) / std::max(1.0, static_cast<double>(count_) * ball_share);
    inner2_ = share < 1.0 ? near2 * (D == 3 ? std::cbrt(share * share) : share) : near2;
    list_.clear();
    collect(0.0, inner2_);
    covered2_ = inner2_ >= near2 ? std::numeric_limits<double>::infinity() : inner2_;
  }

  // The list so far: every candidate with squared distance <= covered2() is in it.
  std::size_t size() const { return list_.size(); }
  const Neighbour<D>& operator[](std::size_t i) const { return list_[i]; }
  double covered2() const { return covered2_; }
  // Appends the remaining candidates, nearest first; false when nothing was left to append.
  bool extend() {
    if (covered2_ == std::numeric_limits<double>::infinity()) return false;
    collect(inner2_, near2_);
    covered2_ = std::numeric_limits<double>::infinity();
    return true;
  }

 private:
  // A scan beyond what most cells need costs more than the lists it spares from extending
  // (docs/performance.md, "Measured choices").
  static constexpr std::size_t sorted_first = 25;
  static constexpr std::size_t whole_scan_limit = 500;  // what bunny and lattice blocks hold, at most
  struct Key {
    double d2;
    std::uint32_t slot;  // grid slot: the tie-break
    std::uint32_t at;    // index in the block
  };
  static bool before(const Key& a, const Key& b) { return a.d2 < b.d2 || (a.d2 == b.d2 && a.slot < b.slot); }

  // Appends the gathered particles with lower2 < squared distance <= upper2, nearest first. The
  // filters are branch-free: candidates are accepted at random.
  void collect(double lower2, double upper2) {
    std::size_t count = 0;
    std::uint32_t* at = at_.data();
    double* d2 = d2_.data();
    const std::array<const double*, D> x = x_;
    const Vec<D> p = p_;
    if (by_rows_) {
      bins_.for_each_row(p, std::sqrt(upper2), [&](std::uint32_t begin, std::uint32_t end) {
        for (std::uint32_t b = begin; b < end; ++b) {
          double s = 0.0;
          for (int k = 0; k < D; ++k) s += (x[k][b] - p[k]) * (x[k][b] - p[k]);
          at[count] = b;
          d2[count] = s;
          count += s > lower2 && s <= upper2;
        }
      });
    } else {
      // All distances once, in a loop that vectorises; extend() filters them again.
      double* all = all_d2_.data();
      if (lower2 == 0.0)
        for (std::size_t b = 0; b < count_; ++b) {
          double s = 0.0;
          for (int k = 0; k < D; ++k) s += (x[k][b] - p[k]) * (x[k][b] - p[k]);
          all[b] = s;
        }
      for (std::size_t b = 0; b < count_; ++b) {
        at[count] = static_cast<std::uint32_t>(b);
        count += all[b] > lower2 && all[b] <= upper2;
      }
      append_sorted(count, upper2, [&](std::size_t i) { return all[at[i]]; });
      return;
    }
    append_sorted(count, upper2, [&](std::size_t i) { return d2[i]; });
  }

  // Sorts the `count` collected candidates (all with squared distance <= bound2) and appends them to
  // the list. A counting sort by distance bucket leaves an almost sorted list that a final insertion
  // sort finishes cheaply: far fewer mispredicted branches than a comparison sort. About one bucket per
  // candidate keeps the insertion sort linear (a fixed 32 buckets made it most of the time at 270
  // candidates).
  // `distance2(i)` is the squared distance of the i-th collected candidate.
  template <class Distance2>
  void append_sorted(std::size_t count, double bound2, Distance2 distance2) {
    const std::size_t buckets = std::clamp<std::size_t>(std::bit_ceil(count), 32, 4096);
    start_.assign(buckets + 1, 0);
    bucket_.resize(count);
    const double scale = static_cast<double>(buckets) / bound2;
    const double last = static_cast<double>(buckets - 1);
    for (std::size_t i = 0; i < count; ++i) {
      const auto bucket = static_cast<std::uint32_t>(std::min(distance2(i) * scale, last));
      bucket_[i] = bucket;
      ++start_[bucket + 1];
    }
    for (std::size_t i = 0; i < buckets; ++i) start_[i + 1] += start_[i];
    sorted_.resize(count);
    for (std::size_t i = 0; i < count; ++i)
      sorted_[start_[bucket_[i]]++] = {distance2(i), slot_[at_[i]], at_[i]};
    for (std::size_t i = 1; i < count; ++i) {
      const Key key = sorted_[i];
      std::size_t j = i;
      for (; j > 0 && before(key, sorted_[j - 1]); --j) sorted_[j] = sorted_[j - 1];
      sorted_[j] = key;
    }
    // Twins have consecutive grid slots and one distance, so they are next to each other here.
    const auto twins = [&](std::uint32_t a, std::uint32_t b) {
      for (int k = 0; k < D; ++k)
        if (x_[k][a] != x_[k][b]) return false;
      return true;
    };
    const std::size_t first = list_.size();
    list_.resize(first + count);
    std::size_t kept = first;
    for (std::size_t i = 0; i < count; ++i) {
      if (i > 0 && sorted_[i].d2 == sorted_[i - 1].d2 && twins(sorted_[i].at, sorted_[i - 1].at)) continue;
      Neighbour<D>& nb = list_[kept++];
      for (int k = 0; k < D; ++k) nb.rel[k] = x_[k][sorted_[i].at] - p_[k];
      nb.d2 = sorted_[i].d2;
    }
    list_.resize(kept);
  }

  BinnedBlock<D> bins_;                      // a crowded block
  std::array<std::vector<double>, D> copy_;  // or a small one, one array per axis
  std::vector<std::uint32_t> copy_slot_;
  std::array<const double*, D> x_{};  // the block in use: positions and grid slots
  const std::uint32_t* slot_ = nullptr;
  std::size_t count_ = 0;
  bool by_rows_ = false;
  std::vector<std::uint32_t> at_;  // collected candidates: block index
  std::vector<double> d2_;         // and squared distance, in a crowded block
  std::vector<double> all_d2_;     // a small block's distances, all of them, for extend()
  Vec<D> p_{};
  double near2_ = 0.0, covered2_ = 0.0, inner2_ = 0.0;
  std::vector<std::uint32_t> bucket_, start_;
  std::vector<Key> sorted_;
  std::vector<Neighbour<D>> list_;
};

}  // namespace brink::exact
