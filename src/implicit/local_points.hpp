// The points near one box of grid nodes, copied out of the sparse grid once, so that each of the box's
// nodes scans a short array instead of searching the grid (a search costs more than the few points
// it finds near a curve or a surface).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "spatial/grid.hpp"

namespace brink::implicit {

template <int D>
struct LocalPoints {
  std::vector<Vec<D>> points;
  std::vector<Vec<D>> normals;  // empty when gathered without normals

  // The grid's points within `radius` of the box [lo, hi], in the grid's slot order; with their entries
  // of `by_slot` when it is not empty.
  void gather(const SparseGrid<D>& grid, const std::vector<Vec<D>>& by_slot, const Vec<D>& lo,
              const Vec<D>& hi, double radius) {
    // The cells near the box itself, not those within its circumscribed ball: a block's box with the
    // fits' reach around it is about half of that ball.
    grid.for_each_near_box(lo, hi, radius, [&](std::uint32_t s) {
      const Vec<D>& p = grid.local_point(s);
      double gap2 = 0.0;
      for (int k = 0; k < D; ++k) {
        const double g = std::max({lo[k] - p[k], p[k] - hi[k], 0.0});
        gap2 += g * g;
      }
      if (gap2 > radius * radius) return;
      points.push_back(p);
      if (!by_slot.empty()) normals.push_back(by_slot[s]);
    });
  }
};

}  // namespace brink::implicit
