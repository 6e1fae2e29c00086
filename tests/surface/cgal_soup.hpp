// A SurfaceMesh as CGAL's polygon soup (points and index triples): what the tests hand to CGAL's
// polygon_soup_to_polygon_mesh, in whichever kernel's points the test uses.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "brink/surface.hpp"

namespace brink::test {

template <class Point>
struct Soup {
  std::vector<Point> points;
  std::vector<std::array<std::size_t, 3>> faces;
};

template <class Point>
Soup<Point> cgal_soup(const SurfaceMesh& m) {
  Soup<Point> soup;
  soup.points.reserve(m.vertex_count());
  for (std::size_t v = 0; v < m.vertex_count(); ++v)
    soup.points.emplace_back(m.vertices[3 * v], m.vertices[3 * v + 1], m.vertices[3 * v + 2]);
  soup.faces.reserve(m.triangle_count());
  for (std::size_t t = 0; t < m.triangle_count(); ++t)
    soup.faces.push_back({m.triangles[3 * t], m.triangles[3 * t + 1], m.triangles[3 * t + 2]});
  return soup;
}

}  // namespace brink::test
