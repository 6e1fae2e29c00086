#include "surface/edges.hpp"

#include <algorithm>

namespace brink::surface {

EdgeTable edge_table(const SurfaceMesh& mesh) {
  EdgeTable table;
  const auto triangles = static_cast<std::uint32_t>(mesh.triangle_count());
  table.half_edges.reserve(3 * std::size_t(triangles));
  for (std::uint32_t t = 0; t < triangles; ++t) {
    if (degenerate(mesh, t)) continue;
    for (std::uint32_t c = 3 * t; c < 3 * t + 3; ++c) {
      const std::uint32_t a = mesh.triangles[c], b = mesh.triangles[next_corner(c)];
      table.half_edges.push_back({std::min(a, b), std::max(a, b), c});
    }
  }
  std::sort(table.half_edges.begin(), table.half_edges.end(), [](const HalfEdge& x, const HalfEdge& y) {
    if (x.lo != y.lo) return x.lo < y.lo;
    if (x.hi != y.hi) return x.hi < y.hi;
    return x.corner < y.corner;
  });
  const auto n = static_cast<std::uint32_t>(table.half_edges.size());
  for (std::uint32_t i = 0; i < n;) {
    std::uint32_t j = i + 1;
    while (j < n && table.half_edges[j].lo == table.half_edges[i].lo &&
           table.half_edges[j].hi == table.half_edges[i].hi)
      ++j;
    table.edges.push_back({i, j});
    i = j;
  }
  return table;
}

}  // namespace brink::surface
