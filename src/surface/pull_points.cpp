#include "surface/pull_points.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "spatial/vec.hpp"
#include "surface/sheets.hpp"

namespace brink::surface {

constexpr double kCone = 0.5;  // cos 60 degrees: exposed()'s cone

PullPoints pull_points(std::span<const double> coordinates, std::span<const std::uint8_t> is_boundary,
                       std::span<const std::uint8_t> sheet,
                       const std::vector<std::vector<std::uint32_t>>& droplets, double clearance,
                       int threads) {
  PullPoints out;
  out.all = coordinates.first(3 * is_boundary.size());
  const std::size_t n = is_boundary.size();
  const int team = threads > 0 ? threads : omp_get_max_threads();
  std::vector<std::uint8_t> skip(n, 0);
  for (const std::vector<std::uint32_t>& d : droplets)
    for (const std::uint32_t i : d) skip[i] = 1;
  std::vector<Vec<3>> boundary;
  Vec<3> lo = {coordinates[0], coordinates[1], coordinates[2]};
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], coordinates[3 * i + k]);
  for (std::uint32_t i = 0; i < n; ++i) {
    if (!is_boundary[i]) continue;
    boundary.push_back(
        {coordinates[3 * i] - lo[0], coordinates[3 * i + 1] - lo[1], coordinates[3 * i + 2] - lo[2]});
    if (skip[i] || (!sheet.empty() && (sheet[i] == kSheet || sheet[i] == kSheetRim))) continue;
    out.surface.insert(out.surface.end(), &coordinates[3 * i], &coordinates[3 * i + 3]);
  }
  if (boundary.empty()) return out;
  SparseGrid<3> grid;
  grid.build(std::span<const Vec<3>>(boundary), Vec<3>{}, clearance, team);
  std::vector<std::uint8_t> lonely(n, 0);
#pragma omp parallel for schedule(dynamic, 1024) num_threads(team)
  for (std::size_t i = 0; i < n; ++i) {
    if (is_boundary[i]) continue;
    bool any = false;
    grid.for_each_within(
        {coordinates[3 * i] - lo[0], coordinates[3 * i + 1] - lo[1], coordinates[3 * i + 2] - lo[2]},
        clearance, [&](std::uint32_t, double) { any = true; });
    lonely[i] = !any;
  }
  for (std::uint32_t i = 0; i < n; ++i)
    if (!is_boundary[i])
      (lonely[i] ? out.near : out.inside)
          .insert(lonely[i] ? out.near.end() : out.inside.end(), &coordinates[3 * i],
                  &coordinates[3 * i + 3]);
  return out;
}

bool exposed(const SparseGrid<3>& grid, const Vec<3>& p, const Vec<3>& outward, double reach) {
  bool empty = true;
  grid.for_each_within(p, reach, [&](std::uint32_t s, double d2) {
    if (!empty || d2 == 0.0) return;
    const Vec<3>& q = grid.local_point(s);
    const Vec<3> d = {q[0] - p[0], q[1] - p[1], q[2] - p[2]};
    if (dot(d, outward) > kCone * std::sqrt(d2)) empty = false;
  });
  return empty;
}

}  // namespace brink::surface
