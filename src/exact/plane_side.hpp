// Which side of a clipping plane a point is on. One definition shared by the clippers and the early
// boundary test in cell_reach.hpp, so both always decide a vertex the same way.
#pragma once

#include "spatial/vec.hpp"

namespace brink::exact {

// dot(normal, x) - offset: > 0 means x is cut away, <= 0 means it stays.
template <int D>
inline double plane_side(const Vec<D>& normal, const Vec<D>& x, double offset) {
  double s = normal[0] * x[0];
  for (int k = 1; k < D; ++k) s += normal[k] * x[k];
  return s - offset;
}

}  // namespace brink::exact
