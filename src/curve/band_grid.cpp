#include "curve/band_grid.hpp"

#include <algorithm>

namespace brink::curve {
namespace {

std::int64_t floor_div(std::int64_t a, std::int64_t b) {
  return a >= 0 ? a / b : -((-a + b - 1) / b);
}

}  // namespace

BandGrid::BandGrid(std::span<const Vec<2>> points, double radius, double cell) : cell_(cell) {
  for (const Vec<2>& p : points) {
    std::int64_t lo[2], hi[2];
    for (int k = 0; k < 2; ++k) {
      lo[k] = floor_div(static_cast<std::int64_t>(std::floor((p[k] - radius) / cell)), kTile);
      hi[k] = floor_div(static_cast<std::int64_t>(std::floor((p[k] + radius) / cell)) + 1, kTile);
    }
    for (std::int64_t i = lo[0]; i <= hi[0]; ++i)
      for (std::int64_t j = lo[1]; j <= hi[1]; ++j) keys_.push_back({i, j});
  }
  std::sort(keys_.begin(), keys_.end());
  keys_.erase(std::unique(keys_.begin(), keys_.end()), keys_.end());
  values_.assign(keys_.size() * kTile * kTile, std::numeric_limits<double>::quiet_NaN());
}

std::int64_t BandGrid::find_tile(const TileKey& key) const {
  const auto it = std::lower_bound(keys_.begin(), keys_.end(), key);
  return it != keys_.end() && *it == key ? it - keys_.begin() : -1;
}

double BandGrid::value_at(std::int64_t i, std::int64_t j) const {
  const std::int64_t ti = floor_div(i, kTile), tj = floor_div(j, kTile);
  const std::int64_t t = find_tile({ti, tj});
  if (t < 0) return std::numeric_limits<double>::quiet_NaN();
  return value(static_cast<std::size_t>(t), static_cast<int>(i - ti * kTile),
               static_cast<int>(j - tj * kTile));
}

}  // namespace brink::curve
