// A sparse uniform grid over the particles: only full cells are stored, so memory grows with the
// number of particles and not with the bounding box (a far droplet or a tiny rho costs nothing).
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <utility>
#include <vector>

#include "spatial/vec.hpp"

namespace brink {

template <int D>
using CellCoord = std::array<std::int64_t, D>;

// Allowance for rounding when positions are compared with cell or bin faces computed from an origin:
// 1e-9 of the edge plus 64 ulps of the coordinates' magnitude. Queries shrink their gaps by it, so a
// particle assigned to a cell by floor() is never missed.
inline double rounding_margin(double edge, double magnitude) {
  return 1e-9 * edge + 64.0 * std::numeric_limits<double>::epsilon() * magnitude;
}

// Squared distance from x to the interval [lo, lo + width], shrunk by `margin`.
inline double squared_gap(double x, double lo, double width, double margin) {
  const double g = std::max(0.0, std::max(lo - x, x - (lo + width)) - margin);
  return g * g;
}

// Steps `c` to the next cell of the box [lo, hi] in the grid's cell order, counting on the axes from
// `first` up (the axes below stay as they are); false once the box is done.
template <int D>
bool next_cell(CellCoord<D>& c, const CellCoord<D>& lo, const CellCoord<D>& hi, int first = 0) {
  int k = first;
  while (k < D && c[k] == hi[k]) {
    c[k] = lo[k];
    ++k;
  }
  if (k == D) return false;
  ++c[k];
  return true;
}

// The grid's cell order: lexicographic with the last axis slowest.
template <int D>
bool cell_before(const CellCoord<D>& a, const CellCoord<D>& b) {
  for (int k = D - 1; k >= 0; --k)
    if (a[k] != b[k]) return a[k] < b[k];
  return false;
}

// The cells of the box [lo - room, hi + room] packed into one 64-bit key each, so that keys compare
// like cell_before(); usable when fits().
template <int D>
class CellKeys {
 public:
  CellKeys() = default;  // an empty box: no bits
  CellKeys(const CellCoord<D>& lo, const CellCoord<D>& hi, std::int64_t room) {
    bits_ = 0;
    for (int k = 0; k < D; ++k) {
      base_[k] = lo[k] - room;
      shift_[k] = bits_;
      bits_ += static_cast<int>(std::bit_width(static_cast<std::uint64_t>(hi[k] - lo[k] + 2 * room)));
    }
  }
  bool fits() const { return bits_ <= 64; }
  int bits() const { return bits_; }
  std::uint64_t pack(const CellCoord<D>& c) const {
    std::uint64_t key = 0;
    for (int k = 0; k < D; ++k) key |= static_cast<std::uint64_t>(c[k] - base_[k]) << shift_[k];
    return key;
  }
  CellCoord<D> unpack(std::uint64_t key) const {
    CellCoord<D> c;
    for (int k = 0; k < D; ++k) {
      const int width = (k + 1 < D ? shift_[k + 1] : bits_) - shift_[k];
      c[k] = static_cast<std::int64_t>((key >> shift_[k]) & ((std::uint64_t{1} << width) - 1)) + base_[k];
    }
    return c;
  }

 private:
  CellCoord<D> base_{};
  int shift_[D] = {};
  int bits_ = 0;
};

// Map from cell coordinates to a dense index. When the full cells fill a good part of their bounding
// box (a fluid volume), the map is an array over that box: one load per lookup. Otherwise (droplets
// far apart, thin sheets) it is an open-addressing hash, so memory follows the number of cells.
template <int D>
class CellTable {
 public:
  void build(std::span<const CellCoord<D>> cells);
  // The same when the cells' bounds are known.
  void build(std::span<const CellCoord<D>> cells, const CellCoord<D>& lo, const CellCoord<D>& hi);
  // Index of the cell, or -1 when the cell holds no particle.
  std::int32_t find(const CellCoord<D>& cell) const {
    if (!box_.empty()) {
      std::uint64_t slot = 0;
      for (int k = 0; k < D; ++k) {
        const auto r = static_cast<std::uint64_t>(cell[k] - box_lo_[k]);
        if (r >= box_extent_[k]) return -1;  // also catches r < 0, wrapped around
        slot += r * box_stride_[k];
      }
      return box_[slot];
    }
    return find_hashed(cell);
  }
  // Whether find() is one load (the array over the box) rather than a hash probe.
  bool dense() const { return !box_.empty(); }

 private:
  static std::uint64_t hash(const CellCoord<D>& cell);
  std::int32_t find_hashed(const CellCoord<D>& cell) const;
  std::vector<CellCoord<D>> keys_;
  std::vector<std::int32_t> values_;
  std::uint64_t mask_ = 0;
  std::vector<std::int32_t> box_;
  CellCoord<D> box_lo_{};
  std::array<std::uint64_t, D> box_extent_{}, box_stride_{};
};

// Particles bucketed into cubic cells of edge `cell_size`. Cell (i, j, k) spans
// [origin + i*cell_size, origin + (i+1)*cell_size) on each axis. Particles are stored sorted by cell
// (and, inside a cell, by position, so exact duplicates are neighbours), in coordinates relative to
// the origin, which keeps precision for data far from zero.
template <int D>
class SparseGrid {
 public:
  // Buckets the points. `origin` is the lower corner of cell (0, ..., 0). Throws InputError when a
  // point lies more than 2^60 cells from the origin (rho far too small for the data's extent).
  // The work is shared by `threads` threads; the result does not depend on their number.
  void build(std::span<const Vec<D>> points, const Vec<D>& origin, double cell_size, int threads = 1);
  // The same for interleaved coordinates (x0 y0 [z0] x1 ...), read in place: no copy of the points.
  void build(std::span<const double> coordinates, const Vec<D>& origin, double cell_size, int threads = 1);
  // The same for `count` points that point(i) computes (a Vec<D>, the same each call), for callers
  // whose points are their input transformed: no copy of them is kept. Defined in grid_build.hpp.
  // Every build frees its sort buffers (16 bytes a point, twice while sorting) on return.
  template <class PointAt>
  void build_with(PointAt point, std::size_t count, const Vec<D>& origin, double cell_size, int threads);

  double cell_size() const { return cell_size_; }
  const Vec<D>& origin() const { return origin_; }
  std::size_t cell_count() const { return cells_.size(); }
  const CellCoord<D>& cell(std::size_t c) const { return cells_[c]; }
  const std::vector<CellCoord<D>>& cells() const { return cells_; }
  // The lowest and highest cell coordinate on each axis over the full cells (meaningless when empty).
  const CellCoord<D>& cells_lo() const { return cells_lo_; }
  const CellCoord<D>& cells_hi() const { return cells_hi_; }

  // Particles of cell c are sorted slots [cell_begin(c), cell_end(c)).
  std::uint32_t cell_begin(std::size_t c) const { return cell_start_[c]; }
  std::uint32_t cell_end(std::size_t c) const { return cell_start_[c + 1]; }

  // Position (relative to origin()) and input index of sorted slot s.
  const Vec<D>& local_point(std::uint32_t s) const { return local_points_[s]; }
  std::uint32_t input_index(std::uint32_t s) const { return input_index_[s]; }
  std::size_t point_count() const { return local_points_.size(); }

  std::int32_t find(const CellCoord<D>& cell) const { return table_.find(cell); }
  // Whether find() is one load (an array over the cells' box) rather than a hash probe: a caller with a
  // walk of its own for array tables takes for_each_run_within() on hashed ones (one probe a row).
  bool dense_table() const { return table_.dense(); }

  // Cell that contains a local position.
  CellCoord<D> cell_of_local(const Vec<D>& local) const;
  // Local centre of a cell.
  Vec<D> centre_of(const CellCoord<D>& cell) const;

  // Calls visit(slot, squared_distance) for every particle within `radius` (inclusive) of the local
  // position `centre`.
  template <class Visit>
  void for_each_within(const Vec<D>& centre, double radius, Visit&& visit) const;
  // Calls run(first, end) for runs of consecutive slots, in slot order, that hold every particle
  // within `radius` of `centre` and some beyond it: the slots for_each_within() tests, in its order,
  // for a caller that tests them itself (without a branch, several at a time).
  template <class Run>
  void for_each_run_within(const Vec<D>& centre, double radius, Run&& run) const;
  // Calls visit(slot) for every particle of the cells within `radius` of the box [lo, hi] (local
  // positions), in slot order: every particle within `radius` of the box and some beyond it, which the
  // caller sorts out.
  template <class Visit>
  void for_each_near_box(const Vec<D>& lo, const Vec<D>& hi, double radius, Visit&& visit) const;

 private:
  static constexpr std::int64_t kLayers = 16;  // boxes of cells wider than this are walked unpruned
  // Calls run(first, end) for the slots of the cells c of the box [lo, hi] with
  // sum_k gap2[k][c[k] - lo[k]] <= r2 (each gap2[k] falling then rising along its axis), in slot order:
  // the full cells of a row (the same coordinates but on axis 0) hold consecutive slots, so with a hashed
  // table a row costs one lookup of the row instead of one per cell.
  template <class Run>
  void for_each_run(const CellCoord<D>& lo, const CellCoord<D>& hi, const double (*gap2)[kLayers], double r2,
                    Run&& run) const;
  // Calls run(first, end) for every full cell of the box [lo, hi], one lookup per cell: boxes too wide
  // for the gaps' layers.
  template <class Run>
  void for_each_cell_of_box(const CellCoord<D>& lo, const CellCoord<D>& hi, Run&& run) const {
    CellCoord<D> c = lo;
    while (true) {
      const std::int32_t id = table_.find(c);
      if (id >= 0) run(cell_start_[id], cell_start_[id + 1]);
      if (!next_cell<D>(c, lo, hi)) return;
    }
  }
  // Rows of full cells, built when the cell table is hashed: row coordinates (axes 1 to D - 1) -> row,
  // and the first cell of each row (then the cell count).
  CellTable<(D > 1 ? D - 1 : 1)> rows_;
  std::vector<std::uint32_t> row_first_;
  void build_rows();

  Vec<D> origin_{};
  double cell_size_ = 1.0;
  std::vector<Vec<D>> local_points_;
  std::vector<std::uint32_t> input_index_;
  std::vector<CellCoord<D>> cells_;
  CellCoord<D> cells_lo_{}, cells_hi_{};
  std::vector<std::uint32_t> cell_start_;
  CellTable<D> table_;
};

template <int D>
template <class Run>
void SparseGrid<D>::for_each_run(const CellCoord<D>& lo, const CellCoord<D>& hi,
                                 const double (*gap2)[kLayers], double r2, Run&& run) const {
  CellCoord<D> c = lo;
  if (!table_.dense() && !row_first_.empty()) {
    constexpr int R = D > 1 ? D - 1 : 1;
    while (true) {
      double across = 0.0;  // the gap on the row's other axes
      for (int k = 1; k < D; ++k) across += gap2[k][c[k] - lo[k]];
      // The cells within reach form one run on axis 0 (the gaps fall, then rise); the same cells as a
      // walk cell by cell would read.
      std::int64_t a = lo[0], b = hi[0];
      while (a <= b && gap2[0][a - lo[0]] + across > r2) ++a;
      while (b >= a && gap2[0][b - lo[0]] + across > r2) --b;
      CellCoord<R> key{};
      for (int k = 1; k < D; ++k) key[k - 1] = c[k];
      const std::int32_t row = a <= b ? rows_.find(key) : -1;
      if (row >= 0) {
        std::uint32_t first = row_first_[row], end = row_first_[row + 1];
        if (end - first > 8)  // a long row: by bisection
          first = static_cast<std::uint32_t>(
              std::partition_point(cells_.begin() + first, cells_.begin() + end,
                                   [&](const CellCoord<D>& x) { return x[0] < a; }) -
              cells_.begin());
        else
          while (first < end && cells_[first][0] < a) ++first;
        std::uint32_t last = first;
        while (last < end && cells_[last][0] <= b) ++last;
        if (last > first) run(cell_start_[first], cell_start_[last]);
      }
      if (!next_cell<D>(c, lo, hi, 1)) return;
    }
  }
  // An array table: each row's cells within reach trimmed from its ends (the same sums, in the same
  // order, as a test of each cell), and their slots handed over as one run from its first full cell
  // to its last: the full cells of a row are consecutive in the cell order. One run a row instead of
  // one a cell: the 113K bunny's cells hold 2 particles on average.
  auto gaps = [&](const CellCoord<D>& x) {
    double g = 0.0;
    for (int k = 0; k < D; ++k) g += gap2[k][x[k] - lo[k]];
    return g;
  };
  while (true) {
    CellCoord<D> a = c, b = c;
    b[0] = hi[0];
    while (a[0] <= b[0] && gaps(a) > r2) ++a[0];
    while (b[0] >= a[0] && gaps(b) > r2) --b[0];
    std::int32_t first = -1, last = -1;
    for (; a[0] <= b[0] && first < 0; ++a[0]) first = table_.find(a);
    for (; b[0] >= a[0] && last < 0; --b[0]) last = table_.find(b);
    if (first >= 0) run(cell_start_[first], cell_start_[(last >= 0 ? last : first) + 1]);
    if (!next_cell<D>(c, lo, hi, 1)) return;
  }
}

template <int D>
template <class Visit>
void SparseGrid<D>::for_each_within(const Vec<D>& centre, double radius, Visit&& visit) const {
  const double r2 = radius * radius;
  for_each_run_within(centre, radius, [&](std::uint32_t first, std::uint32_t end) {
    for (std::uint32_t s = first; s < end; ++s) {
      const double d2 = squared_distance<D>(local_points_[s], centre);
      if (d2 <= r2) visit(s, d2);
    }
  });
}

template <int D>
template <class Run>
void SparseGrid<D>::for_each_run_within(const Vec<D>& centre, double radius, Run&& run) const {
  // Walk the full cells of the axis-aligned box centre +- radius.
  CellCoord<D> lo, hi;
  for (int k = 0; k < D; ++k) {
    lo[k] = static_cast<std::int64_t>(std::floor((centre[k] - radius) / cell_size_));
    hi[k] = static_cast<std::int64_t>(std::floor((centre[k] + radius) / cell_size_));
  }
  bool prune = true;
  for (int k = 0; k < D; ++k) prune = prune && hi[k] - lo[k] < kLayers;
  if (!prune) return for_each_cell_of_box(lo, hi, run);
  // Squared gap from the centre to each cell layer of the box, per axis, so that cells beyond the
  // radius (the box's corners, a third of it in 3D) are skipped without a lookup. The gaps are shrunk
  // by a margin for the rounding of cell membership.
  double gap2[D][kLayers];
  for (int k = 0; k < D; ++k) {
    const double margin = rounding_margin(cell_size_, std::abs(centre[k]) + radius);
    for (std::int64_t i = lo[k]; i <= hi[k]; ++i)
      gap2[k][i - lo[k]] = squared_gap(centre[k], static_cast<double>(i) * cell_size_, cell_size_, margin);
  }
  for_each_run(lo, hi, gap2, radius * radius, run);
}

template <int D>
template <class Visit>
void SparseGrid<D>::for_each_near_box(const Vec<D>& box_lo, const Vec<D>& box_hi, double radius,
                                      Visit&& visit) const {
  CellCoord<D> lo, hi;
  bool prune = true;
  for (int k = 0; k < D; ++k) {
    lo[k] = static_cast<std::int64_t>(std::floor((box_lo[k] - radius) / cell_size_));
    hi[k] = static_cast<std::int64_t>(std::floor((box_hi[k] + radius) / cell_size_));
    prune = prune && hi[k] - lo[k] < kLayers;
  }
  auto visit_run = [&](std::uint32_t first, std::uint32_t end) {
    for (std::uint32_t s = first; s < end; ++s) visit(s);
  };
  if (!prune) return for_each_cell_of_box(lo, hi, visit_run);
  // The squared gap between each cell layer and the box's extent on that axis, shrunk by the margin.
  double gap2[D][kLayers];
  for (int k = 0; k < D; ++k) {
    const double margin =
        rounding_margin(cell_size_, std::max(std::abs(box_lo[k]), std::abs(box_hi[k])) + radius);
    for (std::int64_t i = lo[k]; i <= hi[k]; ++i) {
      const double face = static_cast<double>(i) * cell_size_;
      const double g = std::max(0.0, std::max(face - box_hi[k], box_lo[k] - (face + cell_size_)) - margin);
      gap2[k][i - lo[k]] = g * g;
    }
  }
  for_each_run(lo, hi, gap2, radius * radius, visit_run);
}

extern template class SparseGrid<2>;
extern template class SparseGrid<3>;
extern template class CellTable<1>;
extern template class CellTable<2>;
extern template class CellTable<3>;

}  // namespace brink
