#include "surface/edges.hpp"

#include <algorithm>

namespace brink::surface {

EdgeTable edge_table(const SurfaceMesh& mesh) {
  // Sorted as (lo << 32 | hi, corner) pairs: one 64-bit compare decides almost every step.
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keys;
  const auto triangles = static_cast<std::uint32_t>(mesh.triangle_count());
  keys.reserve(3 * std::size_t(triangles));
  for (std::uint32_t t = 0; t < triangles; ++t) {
    if (degenerate(mesh, t)) continue;
    for (std::uint32_t c = 3 * t; c < 3 * t + 3; ++c) {
      const std::uint64_t a = mesh.triangles[c], b = mesh.triangles[next_corner(c)];
      keys.emplace_back(std::min(a, b) << 32 | std::max(a, b), c);
    }
  }
  std::sort(keys.begin(), keys.end());
  EdgeTable table;
  table.half_edges.resize(keys.size());
  const auto n = static_cast<std::uint32_t>(keys.size());
  for (std::uint32_t i = 0; i < n; ++i) {
    table.half_edges[i] = {static_cast<std::uint32_t>(keys[i].first >> 32),
                           static_cast<std::uint32_t>(keys[i].first & 0xffffffffu), keys[i].second};
    if (i == 0 || keys[i].first != keys[i - 1].first) table.edges.push_back({i, i});
    table.edges.back().end = i + 1;
  }
  return table;
}

}  // namespace brink::surface
