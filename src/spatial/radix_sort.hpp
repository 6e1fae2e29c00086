// A stable LSD radix sort of (key, index) pairs, shared by the grid (cells of points) and the
// contouring (edges of triangle corners).
#pragma once

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "spatial/huge_pages.hpp"

namespace brink {

// Sorts (key, index) pairs by key over the `bits` low bits of the key, 11 bits a pass. Stable: when
// the input is in index order, equal keys stay in index order, the same order as sorting by
// (key, index).
inline void radix_sort_by_key(std::vector<std::pair<std::uint64_t, std::uint32_t>>& items,
                              std::vector<std::pair<std::uint64_t, std::uint32_t>>& scratch, int bits) {
  constexpr int digit = 11;
  constexpr std::size_t buckets = std::size_t{1} << digit;
  scratch.reserve(items.size());
  advise_huge_pages(scratch.data(), items.size() * sizeof(items[0]));
  scratch.resize(items.size());
  std::vector<std::uint32_t> count(buckets);
  for (int shift = 0; shift < bits; shift += digit) {
    std::fill(count.begin(), count.end(), 0);
    for (const auto& item : items) ++count[(item.first >> shift) & (buckets - 1)];
    std::uint32_t sum = 0;
    for (auto& c : count) {
      const std::uint32_t here = c;
      c = sum;
      sum += here;
    }
    for (const auto& item : items) scratch[count[(item.first >> shift) & (buckets - 1)]++] = item;
    items.swap(scratch);
  }
}

// Sorts keys over their `bits` low bits, 11 bits a pass (the keys alone: nothing to keep stable).
inline void radix_sort_keys(std::vector<std::uint64_t>& keys, int bits) {
  constexpr int digit = 11;
  constexpr std::size_t buckets = std::size_t{1} << digit;
  std::vector<std::uint64_t> scratch(keys.size());
  std::vector<std::uint32_t> count(buckets);
  for (int shift = 0; shift < bits; shift += digit) {
    std::fill(count.begin(), count.end(), 0);
    for (const std::uint64_t key : keys) ++count[(key >> shift) & (buckets - 1)];
    std::uint32_t sum = 0;
    for (auto& c : count) {
      const std::uint32_t here = c;
      c = sum;
      sum += here;
    }
    for (const std::uint64_t key : keys) scratch[count[(key >> shift) & (buckets - 1)]++] = key;
    keys.swap(scratch);
  }
}

}  // namespace brink
