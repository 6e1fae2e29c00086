// inspect_mesh(): the half-edge check of a triangle mesh (closed, manifold, components, volume), and
// its triangles' quality (triangle_quality.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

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
  UnionFind corners(mesh.triangles.size()), triangles(nt);
  auto corner_at = [&](const HalfEdge& e, std::uint32_t v) {
    return mesh.triangles[e.corner] == v ? e.corner : surface::next_corner(e.corner);
  };
  for (const surface::Edge& edge : table.edges) {
    const HalfEdge* h = &table.half_edges[edge.begin];
    for (std::uint32_t i = 1; i < edge.size(); ++i) triangles.join(h[0].corner / 3, h[i].corner / 3);
    if (edge.size() == 1) {
      ++top.boundary_edges;
    } else if (edge.size() > 2) {
      ++top.non_manifold_edges;
    } else {
      if (surface::runs_up(mesh, h[0]) == surface::runs_up(mesh, h[1])) ++top.misoriented_edges;
      // The two triangles are neighbours in the fans of both end vertices.
      for (const std::uint32_t v : {h[0].lo, h[0].hi}) corners.join(corner_at(h[0], v), corner_at(h[1], v));
    }
  }

  // A vertex is manifold when its corners form one fan: each vertex keeps the first fan met, and is
  // counted once when a corner of another fan turns up (one pass, no sort of every corner).
  constexpr std::uint32_t kNone = UINT32_MAX, kCounted = UINT32_MAX - 1;
  std::vector<std::uint32_t> fan(nv, kNone);
  for (std::uint32_t c = 0; c < mesh.triangles.size(); ++c) {
    if (surface::degenerate(mesh, c / 3)) continue;
    std::uint32_t& first = fan[mesh.triangles[c]];
    const std::uint32_t here = corners.find(c);
    if (first == kNone) {
      first = here;
    } else if (first != here && first != kCounted) {
      first = kCounted;
      ++top.non_manifold_vertices;
    }
  }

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
