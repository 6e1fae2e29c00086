#include "surface/edges.hpp"

#include <algorithm>

namespace brink::surface {

EdgeTable edge_table(const SurfaceMesh& mesh) {
  // A counting sort by the lower vertex, then each vertex's few half-edges (about six) sorted by
  // (hi, corner): the order of one sort of all of them by (lo, hi, corner), in linear time (that sort
  // was a third of inspect_mesh on meshes of millions of triangles).
  const auto triangles = static_cast<std::uint32_t>(mesh.triangle_count());
  std::size_t vertices = 0;  // the indices named, whether or not the mesh holds them
  for (const std::uint32_t v : mesh.triangles) vertices = std::max(vertices, std::size_t{v} + 1);
  std::vector<std::uint32_t> start(vertices + 1, 0);
  auto half_edge = [&](std::uint32_t c) {
    const std::uint32_t a = mesh.triangles[c], b = mesh.triangles[next_corner(c)];
    return HalfEdge{std::min(a, b), std::max(a, b), c};
  };
  for (std::uint32_t t = 0; t < triangles; ++t)
    if (!degenerate(mesh, t))
      for (std::uint32_t c = 3 * t; c < 3 * t + 3; ++c) ++start[half_edge(c).lo + 1];
  for (std::size_t v = 1; v < start.size(); ++v) start[v] += start[v - 1];
  EdgeTable table;
  table.half_edges.resize(start.back());
  {
    std::vector<std::uint32_t> next(start.begin(), start.end() - 1);
    for (std::uint32_t t = 0; t < triangles; ++t)
      if (!degenerate(mesh, t))
        for (std::uint32_t c = 3 * t; c < 3 * t + 3; ++c) {
          const HalfEdge e = half_edge(c);
          table.half_edges[next[e.lo]++] = e;
        }
  }
  const auto before = [](const HalfEdge& a, const HalfEdge& b) {
    return a.hi < b.hi || (a.hi == b.hi && a.corner < b.corner);
  };
  for (std::size_t v = 0; v + 1 < start.size(); ++v) {  // corners came in order: sort by hi, stably
    HalfEdge* first = table.half_edges.data() + start[v];
    HalfEdge* last = table.half_edges.data() + start[v + 1];
    for (HalfEdge* i = first + 1; i < last; ++i)
      for (HalfEdge* j = i; j > first && before(*j, *(j - 1)); --j) std::swap(*j, *(j - 1));
  }
  const auto n = static_cast<std::uint32_t>(table.half_edges.size());
  for (std::uint32_t i = 0; i < n; ++i) {
    const HalfEdge& e = table.half_edges[i];
    if (i == 0 || e.lo != table.half_edges[i - 1].lo || e.hi != table.half_edges[i - 1].hi)
      table.edges.push_back({i, i});
    table.edges.back().end = i + 1;
  }
  return table;
}

}  // namespace brink::surface
