#include "curve/empty_loops.hpp"

#include <algorithm>

#include "spatial/grid.hpp"
#include "validation/interrupt.hpp"

namespace brink::curve {
namespace {

// Crossing number: a ray from p towards +x crosses the loop an odd number of times when p is inside.
bool inside(const std::vector<Vec<2>>& loop, const Vec<2>& p) {
  bool in = false;
  for (std::size_t k = 0, n = loop.size(), j = n - 1; k < n; j = k++) {
    const Vec<2>& a = loop[k];
    const Vec<2>& b = loop[j];
    if ((a[1] > p[1]) != (b[1] > p[1]) && p[0] < a[0] + (p[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1]))
      in = !in;
  }
  return in;
}

}  // namespace

std::vector<char> empty_outer_loops(const std::vector<std::vector<Vec<2>>>& loops,
                                    const std::vector<double>& areas, const std::vector<Vec<2>>& particles,
                                    double cell, int threads) {
  SparseGrid<2> grid;
  grid.build(particles, Vec<2>{0.0, 0.0}, cell, threads);
  std::vector<char> empty(loops.size(), 0);
  const auto n = static_cast<std::int64_t>(loops.size());
  InterruptCheck stop;  // Ctrl-C from Python
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
  for (std::int64_t l = 0; l < n; ++l) {
    if (!(areas[l] > 0.0) || stop.requested()) continue;
    const auto& loop = loops[l];
    Vec<2> lo = loop[0], hi = loop[0];
    for (const auto& q : loop)
      for (int k = 0; k < 2; ++k) lo[k] = std::min(lo[k], q[k]), hi[k] = std::max(hi[k], q[k]);
    // Every particle of the box lies within its half diagonal of its centre.
    const Vec<2> centre = 0.5 * (lo + hi);
    const double radius = 0.5 * std::sqrt(squared_distance<2>(lo, hi));
    bool found = false;
    grid.for_each_within(centre, radius, [&](std::uint32_t s, double) {
      if (!found) found = inside(loop, grid.local_point(s));
    });
    empty[l] = !found;
  }
  stop.throw_if_requested("curves");
  return empty;
}

}  // namespace brink::curve
