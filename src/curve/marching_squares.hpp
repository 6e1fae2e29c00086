// The zero level set of the values on a BandGrid as closed polylines (marching squares with linear
// interpolation along the cell edges).
#pragma once

#include <vector>

#include "curve/band_grid.hpp"

namespace brink::curve {

struct Loops {
  // Each loop once around, first point not repeated, the region where the value is negative on its
  // left: counter-clockwise around it, clockwise around a positive region inside it. Positions in the
  // grid's frame. Ordered by the lowest cell edge they cross.
  std::vector<std::vector<Vec<2>>> loops;
  std::size_t open = 0;  // chains that ran into a node without a value: not returned
};

// A node with value 0 counts as positive; a cell with a NaN corner holds no segment. A saddle cell
// is split by the sign of the mean of its four corners. Deterministic for any thread count.
Loops contour(const BandGrid& grid, int threads);

}  // namespace brink::curve
