#include "spatial/point_copy.hpp"

#include <algorithm>
#include <cstdint>

namespace brink {

namespace {

// The smallest coordinate on each axis, in one pass over the data that also hands every coordinate
// to `visit(i, k, x)` (particle i, axis k). Each thread starts its running minimum from `first`,
// which no thread writes, rather than from `lo`, which the others update in the critical section.
template <int D, typename Visit>
Vec<D> lower_corner_visiting(std::span<const double> coordinates, int threads, Visit visit) {
  const auto count = static_cast<std::int64_t>(coordinates.size() / D);
  Vec<D> lo{};
  if (count == 0) return lo;
  for (int k = 0; k < D; ++k) lo[k] = coordinates[k];
  const Vec<D> first = lo;
#pragma omp parallel num_threads(threads)
  {
    Vec<D> mine = first;
#pragma omp for schedule(static) nowait
    for (std::int64_t i = 0; i < count; ++i)
      for (int k = 0; k < D; ++k) {
        const double x = coordinates[static_cast<std::size_t>(i) * D + k];
        visit(i, k, x);
        mine[k] = std::min(mine[k], x);
      }
#pragma omp critical
    for (int k = 0; k < D; ++k) lo[k] = std::min(lo[k], mine[k]);
  }
  return lo;
}

}  // namespace

template <int D>
Vec<D> copy_points(std::span<const double> coordinates, int threads, std::vector<Vec<D>>& points) {
  points.resize(coordinates.size() / D);
  return lower_corner_visiting<D>(coordinates, threads,
                                  [&](std::int64_t i, int k, double x) { points[i][k] = x; });
}

template <int D>
Vec<D> lower_corner(std::span<const double> coordinates, int threads) {
  return lower_corner_visiting<D>(coordinates, threads, [](std::int64_t, int, double) {});
}

template Vec<2> lower_corner<2>(std::span<const double>, int);
template Vec<3> lower_corner<3>(std::span<const double>, int);
template Vec<2> copy_points<2>(std::span<const double>, int, std::vector<Vec<2>>&);
template Vec<3> copy_points<3>(std::span<const double>, int, std::vector<Vec<3>>&);

}  // namespace brink
