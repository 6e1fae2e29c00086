// The particles of the 3^D grid cells around one cell, in bins of half a cell edge.
// The cavity test (Eq. 3) asks, for every particle of the centre cell, for its neighbours within one
// cell edge; walking the 3^D cells visits (6/2)^D times the volume of that ball's bounding cube, the
// bins about 2.5 times less in 3D. Bins along axis 0 are contiguous, so a ball becomes a few rows.
// Each grid cell is split into its 2^D half cells once (HalfCells); a block is then assembled by
// copying whole half cells, since every bin of a block is one half cell of one grid cell.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "spatial/grid.hpp"

namespace brink {

// Every cell's particles grouped by half cell (axis 0 fastest), one array per axis, in slot order of
// the cells; with `keep_slots`, also each particle's grid slot.
template <int D>
class HalfCells {
 public:
  static constexpr std::size_t per_cell = std::size_t{1} << D;

  void build(const SparseGrid<D>& grid, int threads, bool keep_slots = false);
  // The half of `cell` (of edge `edge`) that holds the local position x: bit k set in the upper half
  // along axis k.
  static std::size_t half_of(const Vec<D>& x, const CellCoord<D>& cell, double edge) {
    std::size_t h = 0;
    for (int k = D - 1; k >= 0; --k) {
      // Clamped: a particle on the cell's upper face may round to the next half.
      const double t = (x[k] - static_cast<double>(cell[k]) * edge) * (2.0 / edge);
      h = 2 * h + (t >= 1.0 ? 1 : 0);
    }
    return h;
  }
  std::uint32_t begin(std::size_t cell, std::size_t half) const { return start_[cell * per_cell + half]; }
  std::uint32_t end(std::size_t cell, std::size_t half) const { return start_[cell * per_cell + half + 1]; }
  const double* axis(int k) const { return axis_[k].data(); }
  bool has_slots() const { return !slots_.empty(); }
  const std::uint32_t* slots() const { return slots_.data(); }

 private:
  std::array<std::vector<double>, D> axis_;
  std::vector<std::uint32_t> slots_;  // empty unless kept
  std::vector<std::uint32_t> start_;  // cells * per_cell + 1 entries
};

template <int D>
void HalfCells<D>::build(const SparseGrid<D>& grid, int threads, bool keep_slots) {
  const std::int64_t cells = static_cast<std::int64_t>(grid.cell_count());
  const double edge = grid.cell_size();
  for (auto& a : axis_) a.resize(grid.point_count());
  slots_.resize(keep_slots && grid.point_count() > 0 ? grid.point_count() : 0);
  start_.resize(grid.cell_count() * per_cell + 1);
  start_.back() = static_cast<std::uint32_t>(grid.point_count());
#pragma omp parallel num_threads(threads)
  {
    std::vector<std::uint8_t> half_of;
#pragma omp for schedule(dynamic, 256)
    for (std::int64_t c = 0; c < cells; ++c) {
      const auto& cell = grid.cell(static_cast<std::size_t>(c));
      const std::uint32_t first = grid.cell_begin(c), last = grid.cell_end(c);
      std::uint32_t count[per_cell + 1] = {};
      half_of.resize(last - first);
      for (std::uint32_t s = first; s < last; ++s) {
        const std::size_t h = HalfCells<D>::half_of(grid.local_point(s), cell, edge);
        half_of[s - first] = static_cast<std::uint8_t>(h);
        ++count[h + 1];
      }
      std::uint32_t* start = start_.data() + static_cast<std::size_t>(c) * per_cell;
      start[0] = first;
      for (std::size_t h = 1; h < per_cell; ++h) start[h] = start[h - 1] + count[h];
      std::uint32_t next[per_cell];
      std::copy(start, start + per_cell, next);
      for (std::uint32_t s = first; s < last; ++s) {
        const std::uint32_t slot = next[half_of[s - first]]++;
        for (int k = 0; k < D; ++k) axis_[k][slot] = grid.local_point(s)[k];
        if (keep_slots) slots_[slot] = s;
      }
    }
  }
}

template <int D>
class BinnedBlock {
 public:
  static constexpr int bins_per_axis = 6;  // 3 cells of 2 bins
  static constexpr std::size_t bins = bins_per_axis * bins_per_axis * (D == 3 ? bins_per_axis : 1);

  // Gathers the particles of cell `centre` and of its neighbours: `neighbours[i]` is the cell at
  // `offsets[i]` from it, -1 when empty.
  void build(const SparseGrid<D>& grid, const HalfCells<D>& halves, std::int32_t centre,
             std::span<const std::int32_t> neighbours, std::span<const CellCoord<D>> offsets);

  // Coordinates of the gathered particles along axis k, in bin order, plus one padding slot.
  const double* axis(int k) const { return axis_[k].data(); }
  // Their grid slots, when the half cells kept them.
  const std::uint32_t* slots() const { return slots_.data(); }
  std::uint32_t size() const { return bin_start_.back(); }

  // The index range of the bin that holds x (a cheap first look before a full ball query).
  std::pair<std::uint32_t, std::uint32_t> bin_around(const Vec<D>& x) const {
    std::array<int, D> b;
    for (int k = 0; k < D; ++k) b[k] = bin(x[k], k);
    const std::size_t i = bin_index(b);
    return {bin_start_[i], bin_start_[i + 1]};
  }

  // Whether some gathered particle lies closer than `radius` to x (computed squared distances): x's
  // own bin first, where such a particle usually is, then the rows within reach.
  bool any_closer_than(const Vec<D>& x, double radius) const {
    const double r2 = radius * radius;
    bool found = false;
    const auto scan = [&](std::uint32_t begin, std::uint32_t end) {
      for (std::uint32_t j = begin; j < end && !found; ++j) {
        double d2 = 0.0;
        for (int k = 0; k < D; ++k) d2 += (axis_[k][j] - x[k]) * (axis_[k][j] - x[k]);
        found = d2 < r2;
      }
    };
    const auto [first, last] = bin_around(x);
    scan(first, last);
    if (!found) for_each_row(x, radius, scan);
    return found;
  }

  // Calls row(begin, end) for index ranges that together hold every gathered particle whose computed
  // distance to `centre` is at most `radius` (they may hold others: callers test each one).
  template <class Row>
  void for_each_row(const Vec<D>& centre, double radius, Row&& row) const;

 private:
  int bin(double x, int k) const {
    // Clamped first, so truncation is the floor (std::floor is a library call without SSE4.1).
    const double b = std::clamp((x - origin_[k]) * inverse_bin_, 0.0, double{bins_per_axis - 1});
    return static_cast<int>(b);
  }
  // Squared distance from x to bin b of axis k, shrunk by the margin.
  double gap2(double x, int b, int k) const {
    return squared_gap(x, origin_[k] + b * bin_size_, bin_size_, margin_);
  }
  std::size_t bin_index(const std::array<int, D>& b) const {
    std::size_t i = 0;
    for (int k = D - 1; k >= 0; --k) i = i * bins_per_axis + static_cast<std::size_t>(b[k]);
    return i;
  }

  Vec<D> origin_{};
  double bin_size_ = 1.0, inverse_bin_ = 1.0;
  double margin_ = 0.0;  // covers rounding in the bin arithmetic, so no particle in reach is missed
  std::array<std::vector<double>, D> axis_;
  std::vector<std::uint32_t> slots_;
  std::vector<std::uint32_t> bin_start_;
  std::array<std::int32_t, bins> source_cell_{};  // per bin: the grid cell whose half cell fills it, or -1
  std::array<std::uint8_t, bins> source_half_{};
};

template <int D>
void BinnedBlock<D>::build(const SparseGrid<D>& grid, const HalfCells<D>& halves, std::int32_t centre,
                           std::span<const std::int32_t> neighbours, std::span<const CellCoord<D>> offsets) {
  const CellCoord<D>& cell = grid.cell(static_cast<std::size_t>(centre));
  const double edge = grid.cell_size();
  bin_size_ = 0.5 * edge;
  inverse_bin_ = 1.0 / bin_size_;
  double magnitude = 0.0;
  for (int k = 0; k < D; ++k) {
    origin_[k] = static_cast<double>(cell[k] - 1) * edge;
    magnitude = std::max(magnitude, std::abs(origin_[k]) + 3.0 * edge);
  }
  margin_ = rounding_margin(bin_size_, magnitude);

  // Which half cell fills each bin: bin b_k = 2 (o_k + 1) + h_k for half h of the cell at offset o.
  source_cell_.fill(-1);
  const auto place = [&](std::int32_t id, const CellCoord<D>& o) {
    if (id < 0) return;
    for (std::size_t h = 0; h < HalfCells<D>::per_cell; ++h) {
      std::array<int, D> b;
      for (int k = 0; k < D; ++k) b[k] = 2 * static_cast<int>(o[k] + 1) + static_cast<int>((h >> k) & 1);
      const std::size_t i = bin_index(b);
      source_cell_[i] = id;
      source_half_[i] = static_cast<std::uint8_t>(h);
    }
  };
  place(centre, CellCoord<D>{});
  for (std::size_t i = 0; i < offsets.size(); ++i) place(neighbours[i], offsets[i]);
  bin_start_.resize(bins + 1);
  bin_start_[0] = 0;
  for (std::size_t i = 0; i < bins; ++i) {
    const std::int32_t c = source_cell_[i];
    bin_start_[i + 1] =
        bin_start_[i] + (c < 0 ? 0 : halves.end(c, source_half_[i]) - halves.begin(c, source_half_[i]));
  }
  // One slot of padding, so that loops reading two slots at a time may run one past a row's end.
  for (auto& a : axis_) {
    a.resize(bin_start_[bins] + 1);
    a.back() = 0.0;
  }
  slots_.resize(halves.has_slots() ? bin_start_[bins] : 0);
  for (std::size_t i = 0; i < bins; ++i) {
    const std::int32_t c = source_cell_[i];
    if (c < 0) continue;
    const std::uint32_t from = halves.begin(c, source_half_[i]), to = halves.end(c, source_half_[i]);
    // One loop over the bin's particles rather than a copy per axis: a bin holds a few particles,
    // and a library call per bin and axis cost more than the copying.
    std::array<double*, D> into;
    std::array<const double*, D> source;
    for (int k = 0; k < D; ++k) into[k] = axis_[k].data() + bin_start_[i], source[k] = halves.axis(k) + from;
    for (std::uint32_t j = 0; j < to - from; ++j)
      for (int k = 0; k < D; ++k) into[k][j] = source[k][j];
    if (halves.has_slots())
      std::copy(halves.slots() + from, halves.slots() + to, slots_.begin() + bin_start_[i]);
  }
}

template <int D>
template <class Row>
void BinnedBlock<D>::for_each_row(const Vec<D>& centre, double radius, Row&& row) const {
  const double reach = radius + margin_;
  const double reach2 = reach * reach;
  std::array<int, D> lo, hi;
  for (int k = 0; k < D; ++k) {
    lo[k] = bin(centre[k] - reach, k);
    hi[k] = bin(centre[k] + reach, k);
  }
  // Squared gaps from the centre to each bin in reach, per axis (0 for the centre's own bin).
  double gap[D][bins_per_axis];
  for (int k = 0; k < D; ++k)
    for (int i = lo[k]; i <= hi[k]; ++i) gap[k][i] = gap2(centre[k], i, k);
  // A row: the bins along axis 0 at fixed bins of the other axes, trimmed at both ends to those the
  // ball reaches (a contiguous run, since the gaps grow away from the centre's bin).
  const auto emit = [&](std::array<int, D> b, double across2) {
    const double left = reach2 - across2;
    if (left < 0.0) return;
    int first = lo[0], last = hi[0];
    while (gap[0][first] > left) ++first;
    while (gap[0][last] > left) --last;
    b[0] = first;
    const std::uint32_t begin = bin_start_[bin_index(b)];
    b[0] = last;
    const std::uint32_t end = bin_start_[bin_index(b) + 1];
    if (begin < end) row(begin, end);
  };
  std::array<int, D> b{};
  if constexpr (D == 2) {
    for (b[1] = lo[1]; b[1] <= hi[1]; ++b[1]) emit(b, gap[1][b[1]]);
  } else {
    for (b[2] = lo[2]; b[2] <= hi[2]; ++b[2])
      for (b[1] = lo[1]; b[1] <= hi[1]; ++b[1]) emit(b, gap[2][b[2]] + gap[1][b[1]]);
  }
}

}  // namespace brink
