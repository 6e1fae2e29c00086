// Interleaved coordinates (x0 y0 [z0] x1 ...) copied into points, with their bounding box: the first
// step of every detector, shared by the threads.
#pragma once

#include <span>
#include <vector>

#include "core/vec.hpp"

namespace brink {

template <int D>
struct Box {
  Vec<D> lo, hi;  // both zero when there are no points
};

template <int D>
Box<D> copy_points(std::span<const double> coordinates, int threads, std::vector<Vec<D>>& points);

extern template Box<2> copy_points<2>(std::span<const double>, int, std::vector<Vec<2>>&);
extern template Box<3> copy_points<3>(std::span<const double>, int, std::vector<Vec<3>>&);

}  // namespace brink
