// The 3D band grid: blocks of 8 x 8 x 8 vertices (band/block_grid.hpp, the same grid as the 2D curves'
// tiles). What marching tetrahedra contours.
#pragma once

#include "band/block_grid.hpp"

namespace brink::surface {

using BlockField = band::BlockGrid<3, 8>;

}  // namespace brink::surface
