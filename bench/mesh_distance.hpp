// Distances between two triangle meshes both ways (CGAL's AABB tree, exact point-to-triangle), from the
// vertices and area-weighted random points of each: the accuracy figures of surface_bench.
#pragma once

#include <cstddef>
#include <string>

#include "brink/surface.hpp"

namespace bench {

struct DistanceStats {
  std::size_t samples = 0;
  double mean = 0.0, p95 = 0.0, max = 0.0;  // data length unit
};

// Distances from `samples` points of `from` (its vertices first, then random points on its triangles,
// fixed seed) to the surface of `to`.
DistanceStats distances(const brink::SurfaceMesh& from, const brink::SurfaceMesh& to, std::size_t samples);

// A triangle mesh from a Wavefront OBJ file (v and f lines; polygons fanned into triangles).
brink::SurfaceMesh read_obj(const std::string& path);

}  // namespace bench
