// The edges of a triangle mesh, found by sorting its half-edges: the shared vocabulary of the
// topology check and the repairs.
#pragma once

#include <cstdint>
#include <vector>

#include "brink/surface.hpp"

namespace brink::surface {

// Corner c = 3 t + k of triangle t: vertex triangles[c]. Its half-edge runs from that vertex to the
// next corner's.
inline std::uint32_t next_corner(std::uint32_t c) {
  return c % 3 == 2 ? c - 2 : c + 1;
}
inline std::uint32_t prev_corner(std::uint32_t c) {
  return c % 3 == 0 ? c + 2 : c - 1;
}

struct HalfEdge {
  std::uint32_t lo, hi;  // the edge's vertices, lo < hi
  std::uint32_t corner;  // where the half-edge starts
};

// An edge and its half-edges: entries [begin, end) of EdgeTable::half_edges.
struct Edge {
  std::uint32_t begin, end;
  std::uint32_t size() const { return end - begin; }
};

struct EdgeTable {
  std::vector<HalfEdge> half_edges;  // sorted by (lo, hi, corner); degenerate triangles left out
  std::vector<Edge> edges;
};

// Groups the half-edges of every triangle without a repeated vertex.
EdgeTable edge_table(const SurfaceMesh& mesh);

// Whether the half-edge runs from lo to hi.
inline bool runs_up(const SurfaceMesh& mesh, const HalfEdge& e) {
  return mesh.triangles[e.corner] == e.lo;
}

inline bool degenerate(const SurfaceMesh& mesh, std::uint32_t t) {
  const std::uint32_t* v = &mesh.triangles[3 * std::size_t(t)];
  return v[0] == v[1] || v[1] == v[2] || v[0] == v[2];
}

}  // namespace brink::surface
