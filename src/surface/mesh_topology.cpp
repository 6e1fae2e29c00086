// inspect_mesh(): the half-edge check of a triangle mesh (closed, manifold, components, volume), and
// its triangles' quality (triangle_quality.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "brink/error.hpp"
#include "brink/surface.hpp"
#include "surface/edges.hpp"
#include "surface/mesh_measures.hpp"
#include "surface/triangle_quality.hpp"
#include "surface/union_find.hpp"

namespace brink {

using surface::EdgeTable;
using surface::HalfEdge;
using surface::UnionFind;

namespace {

// The vertices whose corners form more than one fan (each counted once), by disjoint sets of the
// corners joined across the edges of two triangles: any mesh.
std::size_t vertices_of_several_fans(const SurfaceMesh& mesh, const EdgeTable& table) {
  UnionFind corners(mesh.triangles.size());
  auto corner_at = [&](const HalfEdge& e, std::uint32_t v) {
    return mesh.triangles[e.corner] == v ? e.corner : surface::next_corner(e.corner);
  };
  for (const surface::Edge& edge : table.edges) {
    if (edge.size() != 2) continue;
    const HalfEdge* h = &table.half_edges[edge.begin];
    // The two triangles are neighbours in the fans of both end vertices.
    for (const std::uint32_t v : {h[0].lo, h[0].hi}) corners.join(corner_at(h[0], v), corner_at(h[1], v));
  }
  // Each vertex keeps the first fan met, and is counted once when a corner of another fan turns up.
  constexpr std::uint32_t kNone = UINT32_MAX, kCounted = UINT32_MAX - 1;
  std::vector<std::uint32_t> fan(mesh.vertex_count(), kNone);
  std::size_t several = 0;
  for (std::uint32_t c = 0; c < mesh.triangles.size(); ++c) {
    if (surface::degenerate(mesh, c / 3)) continue;
    std::uint32_t& first = fan[mesh.triangles[c]];
    const std::uint32_t here = corners.find(c);
    if (first == kNone) {
      first = here;
    } else if (first != here && first != kCounted) {
      first = kCounted;
      ++several;
    }
  }
  return several;
}

// The same where every edge has two triangles that run it opposite ways (closed, consistently
// oriented): there each fan is a cycle, the corner after c round its vertex being the one after the
// opposite half-edge's start, so a walk from a vertex's first corner that meets fewer corners than the
// vertex has found more than one fan. No disjoint sets: about half the work on a reconstructed mesh.
std::size_t vertices_of_closed_fans(const SurfaceMesh& mesh, const EdgeTable& table) {
  const std::uint32_t* x = mesh.triangles.data();
  // Read only at the corners of triangles in the table, each of which it writes.
  const std::unique_ptr<std::uint32_t[]> opposite(new std::uint32_t[mesh.triangles.size()]);
  for (const surface::Edge& edge : table.edges) {
    const HalfEdge* h = &table.half_edges[edge.begin];
    opposite[h[0].corner] = h[1].corner, opposite[h[1].corner] = h[0].corner;
  }
  constexpr std::uint32_t kNone = UINT32_MAX;
  std::vector<std::uint32_t> first(mesh.vertex_count(), kNone), corners(mesh.vertex_count(), 0);
  for (std::uint32_t c = 0; c < mesh.triangles.size(); ++c) {
    if (surface::degenerate(mesh, c / 3)) continue;
    if (first[x[c]] == kNone) first[x[c]] = c;
    ++corners[x[c]];
  }
  std::size_t several = 0;
  for (std::size_t v = 0; v < first.size(); ++v) {
    if (first[v] == kNone) continue;
    std::uint32_t met = 0, c = first[v];
    do {
      c = surface::next_corner(opposite[c]);
      ++met;
    } while (c != first[v] && met <= corners[v]);
    several += met != corners[v];
  }
  return several;
}

}  // namespace

MeshTopology inspect_mesh(const SurfaceMesh& mesh, const InspectOptions& options) {
  const std::size_t nv = mesh.vertex_count();
  if (mesh.triangles.size() % 3 != 0)
    throw InputError(
        fmt::format("mesh: {} triangle indices are not a whole number of triangles", mesh.triangles.size()));
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
    if (mesh.triangles[i] >= nv)
      throw InputError(fmt::format("mesh: triangle {} names vertex {} of {}", i / 3, mesh.triangles[i], nv));

  MeshTopology top;
  const auto nt = static_cast<std::uint32_t>(mesh.triangle_count());
  top.triangles = nt;
  std::vector<std::uint8_t> used(nv, 0);
  for (std::uint32_t t = 0; t < nt; ++t) {
    if (surface::degenerate(mesh, t)) ++top.degenerate_triangles;
    for (int k = 0; k < 3; ++k) used[mesh.triangles[3 * t + k]] = 1;
  }
  top.vertices = static_cast<std::size_t>(std::count(used.begin(), used.end(), 1));

  const EdgeTable table = surface::edge_table(mesh);
  top.edges = table.edges.size();
  UnionFind triangles(nt);
  for (const surface::Edge& edge : table.edges) {
    const HalfEdge* h = &table.half_edges[edge.begin];
    for (std::uint32_t i = 1; i < edge.size(); ++i) triangles.join(h[0].corner / 3, h[i].corner / 3);
    if (edge.size() == 1)
      ++top.boundary_edges;
    else if (edge.size() > 2)
      ++top.non_manifold_edges;
    else if (surface::runs_up(mesh, h[0]) == surface::runs_up(mesh, h[1]))
      ++top.misoriented_edges;
  }
  top.non_manifold_vertices =
      top.boundary_edges == 0 && top.non_manifold_edges == 0 && top.misoriented_edges == 0
          ? vertices_of_closed_fans(mesh, table)
          : vertices_of_several_fans(mesh, table);

  std::vector<std::uint8_t> root(nt, 0);
  for (std::uint32_t t = 0; t < nt; ++t)
    if (!surface::degenerate(mesh, t)) root[triangles.find(t)] = 1;
  top.components = static_cast<std::size_t>(std::count(root.begin(), root.end(), 1));
  top.euler_characteristic = static_cast<long long>(top.vertices) - static_cast<long long>(top.edges) +
                             static_cast<long long>(nt - top.degenerate_triangles);
  top.volume = surface::signed_volume(mesh);
  top.area = surface::area(mesh);
  surface::measure_triangles(mesh, top);
  if (options.self_intersections) top.self_intersecting_pairs = surface::self_intersecting_pairs(mesh);
  return top;
}

}  // namespace brink
