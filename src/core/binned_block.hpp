// The particles of the 3^D grid cells around one cell, re-bucketed into bins of half a cell edge.
// The cavity test (Eq. 3) asks, for every particle of the centre cell, for its neighbours within one
// cell edge; walking the 3^D cells visits (6/2)^D times the volume of that ball's bounding cube, the
// bins about 2.5 times less in 3D. Bins along axis 0 are contiguous, so a ball becomes a few rows.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "core/grid.hpp"

namespace brink {

template <int D>
class BinnedBlock {
 public:
  static constexpr int bins_per_axis = 6;  // 3 cells of 2 bins

  // Gathers the particles of cell `centre` and of the cells `neighbours` (its full neighbours).
  void build(const SparseGrid<D>& grid, std::int32_t centre, std::span<const std::int32_t> neighbours);

  // Coordinates of the gathered particles along axis k, in bin order, plus one padding slot.
  const double* axis(int k) const { return axis_[k].data(); }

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
    const double lo = origin_[k] + b * bin_size_, hi = lo + bin_size_;
    const double g = std::max(0.0, std::max(lo - x, x - hi) - margin_);
    return g * g;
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
  std::vector<std::uint32_t> bin_start_;
  std::vector<Vec<D>> gathered_;
  std::vector<std::uint16_t> bin_of_;
  std::vector<std::uint32_t> next_;
};

template <int D>
void BinnedBlock<D>::build(const SparseGrid<D>& grid, std::int32_t centre,
                           std::span<const std::int32_t> neighbours) {
  const CellCoord<D>& cell = grid.cell(static_cast<std::size_t>(centre));
  const double edge = grid.cell_size();
  bin_size_ = 0.5 * edge;
  inverse_bin_ = 1.0 / bin_size_;
  double magnitude = 0.0;
  for (int k = 0; k < D; ++k) {
    origin_[k] = static_cast<double>(cell[k] - 1) * edge;
    magnitude = std::max(magnitude, std::abs(origin_[k]) + 3.0 * edge);
  }
  margin_ = 1e-9 * bin_size_ + 64.0 * std::numeric_limits<double>::epsilon() * magnitude;

  gathered_.clear();
  const auto gather = [&](std::int32_t id) {
    if (id < 0) return;
    for (std::uint32_t s = grid.cell_begin(id); s < grid.cell_end(id); ++s)
      gathered_.push_back(grid.local_point(s));
  };
  gather(centre);
  for (const std::int32_t n : neighbours) gather(n);

  // Counting sort by bin.
  constexpr std::size_t bins = [] {
    std::size_t b = 1;
    for (int k = 0; k < D; ++k) b *= bins_per_axis;
    return b;
  }();
  bin_start_.assign(bins + 1, 0);
  bin_of_.resize(gathered_.size());
  for (std::size_t i = 0; i < gathered_.size(); ++i) {
    std::array<int, D> b;
    for (int k = 0; k < D; ++k) b[k] = bin(gathered_[i][k], k);
    bin_of_[i] = static_cast<std::uint16_t>(bin_index(b));
    ++bin_start_[bin_of_[i] + 1];
  }
  for (std::size_t b = 0; b < bins; ++b) bin_start_[b + 1] += bin_start_[b];
  // One slot of padding, so that loops reading two slots at a time may run one past a row's end.
  for (auto& a : axis_) {
    a.resize(gathered_.size() + 1);
    a.back() = 0.0;
  }
  next_.assign(bin_start_.begin(), bin_start_.end() - 1);
  for (std::size_t i = 0; i < gathered_.size(); ++i) {
    const std::uint32_t slot = next_[bin_of_[i]]++;
    for (int k = 0; k < D; ++k) axis_[k][slot] = gathered_[i][k];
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
