// SparseGrid::build_with(), for the callers whose points are computed from their input as they are
// read (see grid.hpp); grid.cpp instantiates it for the two build() overloads.
#pragma once

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <utility>
#include <vector>

#include "brink/error.hpp"
#include "spatial/grid.hpp"
#include "spatial/huge_pages.hpp"

namespace brink {

namespace grid_detail {

using KeyedIndex = std::pair<std::uint64_t, std::uint32_t>;

// Sorts (key, index) pairs by key with a stable LSD radix sort over the `bits` low bits of the key,
// 11 bits a pass. The input is in index order, so equal keys stay in index order: the same order as
// sorting by (key, index). Its second buffer is freed on return.
void radix_sort_by_key(std::vector<KeyedIndex>& items, int bits);

}  // namespace grid_detail

// Each point's cell is computed where it is needed (twice or three times a point) instead of being
// kept: an array of cells would cost 8 D bytes a point.
template <int D>
template <class PointAt>
void SparseGrid<D>::build_with(PointAt point, std::size_t count, const Vec<D>& origin, double cell_size,
                               int threads) {
  origin_ = origin;
  cell_size_ = cell_size;
  const std::int64_t n = static_cast<std::int64_t>(count);
  const auto cell_of = [&](std::size_t i) { return cell_of_local(point(i) - origin); };
  CellCoord<D> empty_lo, empty_hi;
  empty_lo.fill(std::numeric_limits<std::int64_t>::max());
  empty_hi.fill(std::numeric_limits<std::int64_t>::min());
  CellCoord<D> lo = empty_lo, hi = empty_hi;
  std::int64_t bad = n;  // first point too far from the origin
#pragma omp parallel num_threads(threads)
  {
    // From the constants, not from `lo`/`hi`, which a faster thread may already be updating.
    CellCoord<D> my_lo = empty_lo, my_hi = empty_hi;
    std::int64_t my_bad = n;
#pragma omp for schedule(static) nowait
    for (std::int64_t i = 0; i < n; ++i) {
      const Vec<D> local = point(static_cast<std::size_t>(i)) - origin;
      bool fits = true;
      // Cell coordinates must fit in 64-bit integers (with room for neighbour offsets).
      for (int k = 0; k < D; ++k) fits = fits && std::abs(local[k]) / cell_size <= 0x1p60;
      if (!fits) {
        my_bad = std::min(my_bad, i);
        continue;
      }
      const CellCoord<D> c = cell_of_local(local);
      for (int k = 0; k < D; ++k) {
        my_lo[k] = std::min(my_lo[k], c[k]);
        my_hi[k] = std::max(my_hi[k], c[k]);
      }
    }
#pragma omp critical
    {
      bad = std::min(bad, my_bad);
      for (int k = 0; k < D; ++k) lo[k] = std::min(lo[k], my_lo[k]), hi[k] = std::max(hi[k], my_hi[k]);
    }
  }
  if (bad < n) {
    const Vec<D> far = point(static_cast<std::size_t>(bad));
    double extent = 0.0;
    for (int k = 0; k < D; ++k) extent = std::max(extent, std::abs(far[k] - origin[k]));
    throw InputError(
        fmt::format("rho is too small for the data: a coordinate extent of {} spans more than "
                    "2^60 grid cells of edge {}",
                    extent, cell_size));
  }
  cells_lo_ = lo;
  cells_hi_ = hi;
  // Cells in the grid's order (last axis slowest) keep neighbouring cells close in memory. When the
  // cell coordinates fit in 64 bits they are packed into one key and radix sorted.
  CellKeys<D> keys;
  if (n > 0) keys = CellKeys<D>(lo, hi, 0);
  const bool packed = keys.fits();
  std::vector<grid_detail::KeyedIndex> order;
  order.reserve(count);
  advise_huge_pages(order.data(), count * sizeof(grid_detail::KeyedIndex));
  order.resize(count);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    const auto at = static_cast<std::size_t>(i);
    order[at] = {packed ? keys.pack(cell_of(at)) : 0, static_cast<std::uint32_t>(i)};
  }
  if (packed)
    grid_detail::radix_sort_by_key(order, keys.bits());
  else
    std::sort(order.begin(), order.end(),
              [&](const grid_detail::KeyedIndex& a, const grid_detail::KeyedIndex& b) {
                const CellCoord<D> ca = cell_of(a.second), cb = cell_of(b.second);
                return cell_before<D>(ca, cb) || (ca == cb && a.second < b.second);
              });

  cells_.clear();
  cell_start_.clear();
  // A new cell starts where the packed key changes: the keys are read in order, where the cells
  // themselves would be fetched at random (this loop is serial, and was 3% of a lattice frame).
  CellCoord<D> previous{};
  for (std::int64_t s = 0; s < n; ++s) {
    const std::uint32_t i = order[s].second;
    bool starts = s == 0 || (packed && order[s].first != order[s - 1].first);
    if (!packed) {
      const CellCoord<D> c = cell_of(i);
      starts = starts || c != previous;
      previous = c;
    }
    if (starts) {
      cells_.push_back(cell_of(i));
      cell_start_.push_back(static_cast<std::uint32_t>(s));
    }
  }
  cell_start_.push_back(static_cast<std::uint32_t>(n));
  // Inside a cell, order by position (then input index), so exact duplicates are next to each other.
  // Each cell's points are gathered once and sorted where they lie, then copied to their slots.
  local_points_.reserve(count);
  advise_huge_pages(local_points_.data(), count * sizeof(Vec<D>));
  local_points_.resize(count);
  input_index_.resize(count);
  const std::int64_t cell_count = static_cast<std::int64_t>(cells_.size());
#pragma omp parallel num_threads(threads)
  {
    std::vector<std::pair<Vec<D>, std::uint32_t>> here;
#pragma omp for schedule(dynamic, 256)
    for (std::int64_t c = 0; c < cell_count; ++c) {
      here.clear();
      for (std::uint32_t s = cell_start_[c]; s < cell_start_[c + 1]; ++s)
        here.emplace_back(point(order[s].second), order[s].second);
      std::sort(here.begin(), here.end());  // by position, then by input index
      for (std::uint32_t s = cell_start_[c], j = 0; s < cell_start_[c + 1]; ++s, ++j) {
        input_index_[s] = here[j].second;
        local_points_[s] = here[j].first - origin;
      }
    }
  }
  table_.build(cells_, lo, hi);
  build_rows();
}

}  // namespace brink
