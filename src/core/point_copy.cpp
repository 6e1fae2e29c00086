#include "core/point_copy.hpp"

#include <algorithm>
#include <cstdint>

namespace brink {

template <int D>
Box<D> copy_points(std::span<const double> coordinates, int threads, std::vector<Vec<D>>& points) {
  const std::size_t n = coordinates.size() / D;
  const auto count = static_cast<std::int64_t>(n);
  points.resize(n);
  Box<D> box{};
  if (n == 0) return box;
  for (int k = 0; k < D; ++k) box.lo[k] = box.hi[k] = coordinates[k];
#pragma omp parallel num_threads(threads)
  {
    Box<D> mine = box;
#pragma omp for schedule(static) nowait
    for (std::int64_t i = 0; i < count; ++i)
      for (int k = 0; k < D; ++k) {
        const double x = coordinates[static_cast<std::size_t>(i) * D + k];
        points[i][k] = x;
        mine.lo[k] = std::min(mine.lo[k], x);
        mine.hi[k] = std::max(mine.hi[k], x);
      }
#pragma omp critical
    for (int k = 0; k < D; ++k)
      box.lo[k] = std::min(box.lo[k], mine.lo[k]), box.hi[k] = std::max(box.hi[k], mine.hi[k]);
  }
  return box;
}

template Box<2> copy_points<2>(std::span<const double>, int, std::vector<Vec<2>>&);
template Box<3> copy_points<3>(std::span<const double>, int, std::vector<Vec<3>>&);

}  // namespace brink
