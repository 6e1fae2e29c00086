// Distances from points to a triangle mesh (CGAL's AABB tree, exact point-to-triangle), and between two
// meshes from the vertices and area-weighted random points of one: the accuracy figures of the
// surface tests and of surface_bench.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "brink/surface.hpp"

namespace brink::test {

struct DistanceStats {
  std::size_t samples = 0;
  double mean = 0.0, p95 = 0.0, max = 0.0;  // data length unit
};

// `samples` points of a mesh: its vertices first, then random points on its triangles (by area, fixed seed).
std::vector<std::array<double, 3>> sample_points(const brink::SurfaceMesh& mesh, std::size_t samples);

// Statistics of the distances from the points to the surface of `to`.
DistanceStats distances(const std::vector<std::array<double, 3>>& points, const brink::SurfaceMesh& to);

// Distances from `samples` points of `from` (its vertices first, then random points on its triangles,
// fixed seed) to the surface of `to`.
DistanceStats distances(const brink::SurfaceMesh& from, const brink::SurfaceMesh& to, std::size_t samples);

// A triangle mesh from a Wavefront OBJ file (v and f lines; polygons fanned into triangles).
brink::SurfaceMesh read_obj(const std::string& path);

}  // namespace brink::test
