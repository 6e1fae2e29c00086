// The grid nodes near the boundary particles, where the implicit function is evaluated: square tiles
// of nodes (the band's block grid, band/block_grid.hpp, which the 3D surfaces use with cubic blocks),
// stored only where some particle's band reaches, so memory follows the curve's length and not the
// data's extent (a far droplet costs nothing).
#pragma once

#include <span>

#include "band/block_grid.hpp"
#include "spatial/vec.hpp"

namespace brink::curve {

inline constexpr int kTile = 16;  // nodes per tile side

// Node (i, j) lies at (i, j) * cell in the points' frame; NaN where not evaluated.
using BandGrid = band::BlockGrid<2, kTile>;

// The grid whose tiles cover every node of every cell within `radius` of a point (points with
// coordinates >= 0 keep the indices non-negative), its values NaN until filled.
BandGrid band_grid(std::span<const Vec<2>> points, double radius, double cell);

}  // namespace brink::curve
