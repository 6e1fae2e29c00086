// Small triangle meshes with known topology for the mesh check and repair tests.
#pragma once

#include <cstdint>
#include <vector>

#include "brink/surface.hpp"

namespace brink::test {

// Appends the axis-aligned cube [x, x + 1] x [y, y + 1] x [z, z + 1], 12 triangles facing out; each
// square face split along one diagonal, or the other.
inline void add_cube(SurfaceMesh& m, double x, double y, double z, bool other_diagonal = false) {
  const auto base = static_cast<std::uint32_t>(m.vertex_count());
  for (int c = 0; c < 8; ++c)
    m.vertices.insert(m.vertices.end(), {x + (c & 1), y + ((c >> 1) & 1), z + ((c >> 2) & 1)});
  // Each face as a quad (a, b, c, d) counter-clockwise from outside.
  const std::uint32_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                     {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    const int s = other_diagonal ? 1 : 0;  // the corner the diagonal starts at
    m.triangles.insert(m.triangles.end(), {base + q[s], base + q[s + 1], base + q[s + 2]});
    m.triangles.insert(m.triangles.end(), {base + q[s], base + q[s + 2], base + q[(s + 3) % 4]});
  }
}

inline SurfaceMesh cube() {
  SurfaceMesh m;
  add_cube(m, 0, 0, 0);
  return m;
}

// Merges vertices at equal positions (exact), so that separately built pieces share them.
inline void weld(SurfaceMesh& m) {
  std::vector<std::uint32_t> index(m.vertex_count());
  SurfaceMesh out;
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    std::size_t found = out.vertex_count();
    for (std::size_t w = 0; w < out.vertex_count(); ++w)
      if (out.vertices[3 * w] == m.vertices[3 * v] && out.vertices[3 * w + 1] == m.vertices[3 * v + 1] &&
          out.vertices[3 * w + 2] == m.vertices[3 * v + 2])
        found = w;
    if (found == out.vertex_count())
      out.vertices.insert(out.vertices.end(), &m.vertices[3 * v], &m.vertices[3 * v + 3]);
    index[v] = static_cast<std::uint32_t>(found);
  }
  for (auto& v : m.triangles) v = index[v];
  m.vertices = out.vertices;
}

}  // namespace brink::test
