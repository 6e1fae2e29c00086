// The per-particle test: does the Voronoi cell of a particle reach distance rho?
#pragma once

#include <cstddef>
#include <span>

#include "exact/plane_side.hpp"
#include "spatial/vec.hpp"

namespace brink::exact {

// A neighbour of the particle, in coordinates relative to it.
template <int D>
struct Neighbour {
  Vec<D> rel;
  double d2;  // squared distance, > 0
};

// True when the particle's Voronoi cell has a point at squared distance >= reach2 (reach2 <= rho^2),
// given its neighbours within 2 rho nearest first. `cell` is a CellPolygon or CellPolyhedron. `list`
// may hold only the nearest so far: size(), operator[], covered2() (every neighbour at squared
// distance <= covered2() is in it) and extend() (appends the rest, false when there is none).
//
// Why a box of half-width rho suffices: its faces are at distance >= rho, so if every vertex of
// cell-within-box is closer than rho the whole cell is (it is convex and contains the particle). And a
// vertex at distance >= rho that survives all neighbours within 2 rho proves a cell point at distance
// rho on the segment towards it, which no farther particle can claim.
template <int D, class Cell, class List>
bool cell_reaches(Cell& cell, List& list, double rho, double reach2) {
  // Whether neighbour i is in the list, extending it when a neighbour closer than sqrt(bound2) might
  // be missing.
  const auto have = [&](std::size_t i, double bound2) {
    while (i >= list.size())
      if (list.covered2() >= bound2 || !list.extend()) return false;
    return true;
  };
  cell.reset_box(rho);
  for (std::size_t i = 0; have(i, 4.0 * cell.max_squared_radius()); ++i) {
    const Neighbour<D>& nb = list[i];
    // Its bisector lies at distance |q| / 2; it cuts nothing once that passes every vertex, and the
    // neighbours after it are farther still.
    if (nb.d2 >= 4.0 * cell.max_squared_radius()) break;
    if (cell.clip(nb.rel, 0.5 * nb.d2)) {
      if (cell.max_squared_radius() < reach2) return false;
      continue;
    }
    // Early boundary exit, tried when a bisector missed (the cell has mostly taken shape): if no
    // remaining bisector cuts the farthest vertex, it stays in the final cell, exactly as the remaining
    // clips would have decided (same plane_side test). On the free surface this skips most clips.
    const Vec<D> far = cell.farthest_vertex();
    const double far4 = 4.0 * cell.max_squared_radius();
    bool survives = true;
    for (std::size_t j = i + 1; have(j, far4) && list[j].d2 < far4; ++j)
      if (plane_side<D>(list[j].rel, far, 0.5 * list[j].d2) > 0.0) {
        survives = false;
        break;
      }
    if (survives) return true;
  }
  return cell.max_squared_radius() >= reach2;
}

}  // namespace brink::exact
