// The walk the curve writers of VTK and VTK XML share: each curve with the index of its first point
// among all the curves' points (the points are written curve after curve).
#pragma once

#include <cstddef>

#include "brink/curve.hpp"

namespace brink::io {

// Every point once, each curve closed by repeating its first point's id.
template <class Emit>
inline void for_each_closed_line(const CurveSet& set, Emit&& emit) {
  std::size_t first = 0;
  for (const Curve& c : set.curves) {
    emit(c, first);
    first += c.points.size();
  }
}

}  // namespace brink::io
