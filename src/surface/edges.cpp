#include "surface/edges.hpp"

#include <algorithm>
#include <memory>

namespace brink::surface {

EdgeTable edge_table(const SurfaceMesh& mesh) {
  // A counting sort by the lower vertex, then each vertex's few half-edges (about six) sorted by
  // (hi, corner): the order of one sort of all of them by (lo, hi, corner), in linear time (that sort
  // was a third of inspect_mesh on meshes of millions of triangles).
  const auto triangles = static_cast<std::uint32_t>(mesh.triangle_count());
  const std::uint32_t* x = mesh.triangles.data();
  std::size_t vertices = 0;  // the indices named, whether or not the mesh holds them
  for (const std::uint32_t v : mesh.triangles) vertices = std::max(vertices, std::size_t{v} + 1);
  // Per corner its half-edge's lower vertex, or kSkip in a degenerate triangle: computed once for
  // both passes. Written whole, so never zero-filled first.
  constexpr std::uint32_t kSkip = UINT32_MAX;
  const std::unique_ptr<std::uint32_t[]> lower(new std::uint32_t[mesh.triangles.size()]);
  std::vector<std::uint32_t> start(vertices + 1, 0);
  for (std::uint32_t t = 0; t < triangles; ++t) {
    const std::uint32_t a = x[3 * t], b = x[3 * t + 1], c = x[3 * t + 2];
    std::uint32_t* l = &lower[3 * std::size_t(t)];
    if (a == b || b == c || a == c) {
      l[0] = l[1] = l[2] = kSkip;
      continue;
    }
    l[0] = std::min(a, b), l[1] = std::min(b, c), l[2] = std::min(c, a);
    ++start[l[0] + 1], ++start[l[1] + 1], ++start[l[2] + 1];
  }
  for (std::size_t v = 1; v < start.size(); ++v) start[v] += start[v - 1];
  EdgeTable table;
  table.half_edges.resize(start.back());
  HalfEdge* half = table.half_edges.data();
  {
    std::vector<std::uint32_t> next(start.begin(), start.end() - 1);
    for (std::uint32_t c = 0; c < mesh.triangles.size(); ++c) {
      const std::uint32_t lo = lower[c];
      if (lo == kSkip) continue;
      // The other end: a + b - lo is the higher of the two (no overflow matters: unsigned wraps back).
      const std::uint32_t hi = x[c] + x[next_corner(c)] - lo;
      half[next[lo]++] = {lo, hi, c};
    }
  }
  std::size_t edges = 0;
  for (std::size_t v = 0; v + 1 < start.size(); ++v) {  // corners came in order: sort by hi, stably
    HalfEdge* first = half + start[v];
    HalfEdge* last = half + start[v + 1];
    for (HalfEdge* i = first + 1; i < last; ++i) {
      const HalfEdge e = *i;
      HalfEdge* j = i;
      for (; j > first && e.hi < (j - 1)->hi; --j) *j = *(j - 1);  // equal hi: corners stay in order
      *j = e;
    }
    for (HalfEdge* i = first; i < last; ++i) edges += i == first || i->hi != (i - 1)->hi;
  }
  table.edges.resize(edges);
  Edge* edge = table.edges.data();
  const auto n = static_cast<std::uint32_t>(table.half_edges.size());
  for (std::uint32_t i = 0; i < n;) {
    std::uint32_t j = i + 1;
    while (j < n && half[j].lo == half[i].lo && half[j].hi == half[i].hi) ++j;
    *edge++ = {i, j};
    i = j;
  }
  return table;
}

}  // namespace brink::surface
