#include "spatial/grid.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>

#include "brink/error.hpp"
#include "spatial/grid_build.hpp"
#include "spatial/radix_sort.hpp"

namespace brink {
namespace grid_detail {

void radix_sort_by_key(std::vector<KeyedIndex>& items, int bits) {
  std::vector<KeyedIndex> scratch;
  brink::radix_sort_by_key(items, scratch, bits);
}

}  // namespace grid_detail

template <int D>
std::uint64_t CellTable<D>::hash(const CellCoord<D>& cell) {
  // Multiplicative mixing of each coordinate; the final shift folds high bits down for the mask.
  std::uint64_t h = 0x9e3779b97f4a7c15ULL;
  for (int k = 0; k < D; ++k) {
    h ^= static_cast<std::uint64_t>(cell[k]) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    h *= 0xff51afd7ed558ccdULL;
  }
  return h ^ (h >> 29);
}

template <int D>
void CellTable<D>::build(std::span<const CellCoord<D>> cells) {
  CellCoord<D> lo{}, hi{};
  if (!cells.empty()) lo = hi = cells[0];
  for (const auto& c : cells)
    for (int k = 0; k < D; ++k) lo[k] = std::min(lo[k], c[k]), hi[k] = std::max(hi[k], c[k]);
  build(cells, lo, hi);
}

template <int D>
void CellTable<D>::build(std::span<const CellCoord<D>> cells, const CellCoord<D>& lo,
                         const CellCoord<D>& hi) {
  box_.clear();
  keys_.clear();
  values_.clear();
  if (cells.empty()) return;
  // Extents in double first: they may overflow 64 bits.
  double volume = 1.0;
  for (int k = 0; k < D; ++k) volume *= static_cast<double>(hi[k]) - static_cast<double>(lo[k]) + 1.0;
  // A box of up to 8 slots per full cell costs at most as much as the hash's 2 keys and 2 values.
  if (volume <= 8.0 * static_cast<double>(cells.size()) + 64.0) {
    std::uint64_t stride = 1;
    for (int k = 0; k < D; ++k) {
      box_lo_[k] = lo[k];
      box_extent_[k] = static_cast<std::uint64_t>(hi[k] - lo[k]) + 1;
      box_stride_[k] = stride;
      stride *= box_extent_[k];
    }
    box_.assign(stride, -1);
    for (std::size_t i = 0; i < cells.size(); ++i) {
      std::uint64_t slot = 0;
      for (int k = 0; k < D; ++k) slot += static_cast<std::uint64_t>(cells[i][k] - lo[k]) * box_stride_[k];
      box_[slot] = static_cast<std::int32_t>(i);
    }
    return;
  }
  std::uint64_t capacity = 16;
  while (capacity < 2 * cells.size()) capacity *= 2;
  mask_ = capacity - 1;
  keys_.assign(capacity, CellCoord<D>{});
  values_.assign(capacity, -1);
  for (std::size_t i = 0; i < cells.size(); ++i) {
    std::uint64_t slot = hash(cells[i]) & mask_;
    while (values_[slot] >= 0) slot = (slot + 1) & mask_;
    keys_[slot] = cells[i];
    values_[slot] = static_cast<std::int32_t>(i);
  }
}

template <int D>
std::int32_t CellTable<D>::find_hashed(const CellCoord<D>& cell) const {
  if (values_.empty()) return -1;
  std::uint64_t slot = hash(cell) & mask_;
  while (true) {
    const std::int32_t v = values_[slot];
    if (v < 0) return -1;
    bool equal = true;  // element-wise: std::array's operator== becomes a memcmp call here
    for (int k = 0; k < D; ++k) equal &= keys_[slot][k] == cell[k];
    if (equal) return v;
    slot = (slot + 1) & mask_;
  }
}

template <int D>
CellCoord<D> SparseGrid<D>::cell_of_local(const Vec<D>& local) const {
  CellCoord<D> c;
  for (int k = 0; k < D; ++k) c[k] = static_cast<std::int64_t>(std::floor(local[k] / cell_size_));
  return c;
}

template <int D>
Vec<D> SparseGrid<D>::centre_of(const CellCoord<D>& cell) const {
  Vec<D> x;
  for (int k = 0; k < D; ++k) x[k] = (static_cast<double>(cell[k]) + 0.5) * cell_size_;
  return x;
}

template <int D>
void SparseGrid<D>::build(std::span<const Vec<D>> points, const Vec<D>& origin, double cell_size,
                          int threads) {
  build_with([points](std::size_t i) { return points[i]; }, points.size(), origin, cell_size, threads);
}

template <int D>
void SparseGrid<D>::build(std::span<const double> coordinates, const Vec<D>& origin, double cell_size,
                          int threads) {
  const auto point = [coordinates](std::size_t i) {
    Vec<D> p;
    for (int k = 0; k < D; ++k) p[k] = coordinates[i * D + k];
    return p;
  };
  build_with(point, coordinates.size() / D, origin, cell_size, threads);
}

template <int D>
void SparseGrid<D>::build_rows() {
  rows_ = {};
  row_first_.clear();
  if (table_.dense() || cells_.empty()) return;  // a lookup per cell is one load already
  constexpr int R = D > 1 ? D - 1 : 1;
  std::vector<CellCoord<R>> rows;
  auto row_of = [](const CellCoord<D>& c) {
    CellCoord<R> r{};
    for (int k = 1; k < D; ++k) r[k - 1] = c[k];
    return r;
  };
  for (std::uint32_t i = 0; i < cells_.size(); ++i)
    if (i == 0 || row_of(cells_[i]) != row_of(cells_[i - 1])) {
      rows.push_back(row_of(cells_[i]));
      row_first_.push_back(i);
    }
  row_first_.push_back(static_cast<std::uint32_t>(cells_.size()));
  rows_.build(rows);
}

template class CellTable<1>;
template class CellTable<2>;
template class CellTable<3>;
template class SparseGrid<2>;
template class SparseGrid<3>;

}  // namespace brink
