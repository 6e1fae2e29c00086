// The points near one tile of the band grid, copied out of the sparse grid once, so that each of the
// tile's nodes scans a short array instead of searching the grid (a search costs more than the few
// points it finds along a curve).
#pragma once

#include <cmath>
#include <vector>

#include "spatial/grid.hpp"

namespace brink::curve {

struct LocalPoints {
  std::vector<Vec<2>> points;
  std::vector<Vec<2>> normals;  // empty when gathered without normals

  // The grid's points within `radius` of the box [lo, hi], in the grid's slot order; with their entries
  // of `by_slot` when it is not empty.
  void gather(const SparseGrid<2>& grid, const std::vector<Vec<2>>& by_slot, const Vec<2>& lo,
              const Vec<2>& hi, double radius) {
    const Vec<2> centre = 0.5 * (lo + hi);
    const double reach = radius + 0.5 * std::sqrt(squared_distance<2>(lo, hi));
    grid.for_each_within(centre, reach, [&](std::uint32_t s, double) {
      const Vec<2>& p = grid.local_point(s);
      const double gx = std::max({lo[0] - p[0], p[0] - hi[0], 0.0});
      const double gy = std::max({lo[1] - p[1], p[1] - hi[1], 0.0});
      if (gx * gx + gy * gy > radius * radius) return;
      points.push_back(p);
      if (!by_slot.empty()) normals.push_back(by_slot[s]);
    });
  }
};

}  // namespace brink::curve
