#include "curve/band_grid.hpp"

#include <algorithm>
#include <limits>
#include <vector>

namespace brink::curve {
namespace {

std::int64_t floor_div(std::int64_t a, std::int64_t b) {
  return a >= 0 ? a / b : -((-a + b - 1) / b);
}

}  // namespace

BandGrid band_grid(std::span<const Vec<2>> points, double radius, double cell) {
  std::vector<CellCoord<2>> tiles;
  for (const Vec<2>& p : points) {
    std::int64_t lo[2], hi[2];
    for (int k = 0; k < 2; ++k) {
      lo[k] = floor_div(static_cast<std::int64_t>(std::floor((p[k] - radius) / cell)), kTile);
      hi[k] = floor_div(static_cast<std::int64_t>(std::floor((p[k] + radius) / cell)) + 1, kTile);
    }
    for (std::int64_t j = lo[1]; j <= hi[1]; ++j)
      for (std::int64_t i = lo[0]; i <= hi[0]; ++i) tiles.push_back({i, j});
  }
  std::sort(tiles.begin(), tiles.end(), cell_before<2>);
  tiles.erase(std::unique(tiles.begin(), tiles.end()), tiles.end());
  return BandGrid(Vec<2>{0.0, 0.0}, cell, std::move(tiles), std::numeric_limits<double>::quiet_NaN());
}

}  // namespace brink::curve
