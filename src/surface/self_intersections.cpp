// CGAL's exact self-intersection test, behind triangle_quality.hpp so that only this file pulls in
// CGAL's mesh processing.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <iterator>
#include <utility>
#include <vector>

#include "surface/edges.hpp"
#include "surface/triangle_quality.hpp"

namespace brink::surface {

long long self_intersecting_pairs(const SurfaceMesh& mesh) {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
  namespace PMP = CGAL::Polygon_mesh_processing;
  std::vector<Kernel::Point_3> points;
  points.reserve(mesh.vertex_count());
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v)
    points.emplace_back(mesh.vertices[3 * v], mesh.vertices[3 * v + 1], mesh.vertices[3 * v + 2]);
  std::vector<std::array<std::size_t, 3>> faces;
  faces.reserve(mesh.triangle_count());
  for (std::uint32_t t = 0; t < mesh.triangle_count(); ++t)
    if (!degenerate(mesh, t))
      faces.push_back({mesh.triangles[3 * t], mesh.triangles[3 * t + 1], mesh.triangles[3 * t + 2]});
  if (faces.empty()) return 0;
  if (!PMP::is_polygon_soup_a_polygon_mesh(faces)) return -1;
  Mesh m;
  PMP::polygon_soup_to_polygon_mesh(points, faces, m);
  std::vector<std::pair<Mesh::Face_index, Mesh::Face_index>> pairs;
  PMP::self_intersections(m, std::back_inserter(pairs));
  long long count = 0;
  for (const auto& [a, b] : pairs) count += a != b;  // (f, f): a zero-area face, counted apart
  return count;
}

}  // namespace brink::surface
