// Implemented in src/surface/decimate.cpp (its bound in decimate_bound.*).
// Decimation of a closed surface mesh with a stated error bound (splashsurf offers decimation too):
// edge collapses, each one kept only when every input vertex stays within max_error of the result and
// the new triangles stay within max_error of the input, so a flat or gently curved surface keeps far
// fewer triangles.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "brink/surface.hpp"

namespace brink {

struct DecimateOptions {
  // Required, > 0 (data length unit): every vertex of the input mesh lies within this distance of the
  // decimated mesh (each removed vertex is tracked to a face of the mesh through every collapse), every
  // vertex of the result is an input vertex, every point of every new edge lies within this distance
  // of the input mesh (proven by the distance's Lipschitz cone), and so do test points inside each new
  // triangle, one median input edge apart, within 0.9 of it (between them it is measured, not proven).
  double max_error = 0.0;
  // In (0, 1]: stop once the triangle count is at most this fraction of the input's; 0: go on while
  // any collapse keeps the bound.
  double target_fraction = 0.0;
  // Degrees, 0 to 30: refuse a collapse that makes a triangle with an angle below this one, unless
  // the triangles it replaces already had a smaller one (so slivers may still be collapsed away).
  double min_angle_degrees = 5.0;
  // Also CGAL's Polyhedral_envelope_filter with max_error on each new triangle (exact predicates): then
  // every point of the result lies within max_error of the input, proven, at about 2 ms a collapse
  // (a minute for a 70,000-triangle mesh) instead of microseconds.
  bool exact_envelope = false;
};

struct DecimateStats {
  std::size_t triangles_before = 0, triangles_after = 0;
  std::size_t vertices_before = 0, vertices_after = 0;
  double volume_before = 0.0, volume_after = 0.0;        // signed enclosed volumes
  double min_angle_before = 0.0, min_angle_after = 0.0;  // degrees (inspect_mesh's)
  // For each vertex of the result, the input vertex it is (every kept vertex is an input vertex).
  std::vector<std::uint32_t> kept_vertices;
  std::size_t collapses = 0;
  // The largest distance from a removed input vertex to the face of the result it is tracked to (at
  // most max_error; an upper bound on its distance to the result).
  double input_vertex_error = 0.0;
  double seconds = 0.0;
};

// Half-edge collapses (CGAL's Surface_mesh_simplification): each edge collapses onto the one of its
// endpoints with the smaller sum of squared distances to the planes of the triangles around the edge,
// cheapest first, so every vertex of the result is an input vertex at its input position, and its
// normal and attributes are the input's, copied by index. A collapse is refused when it would take an
// input vertex (the removed one, or one that a removed face answered for) farther than max_error from
// every face around the kept vertex, when a new triangle's test points lie farther than max_error from
// the input triangles around them, when it turns a triangle's normal over
// (Bounded_normal_change_filter) or makes an angle below min_angle_degrees, and with exact_envelope
// when a new triangle leaves the envelope (Polyhedral_envelope_filter); edge_collapse itself keeps
// the link condition, so each component stays closed and manifold with its Euler characteristic.
// Deterministic; not threaded. Throws InputError for options out of range, a triangle naming a missing
// vertex, or a mesh that is not a closed, manifold, consistently oriented polygon mesh.
SurfaceMesh decimate_mesh(const SurfaceMesh& mesh, const DecimateOptions& options,
                          DecimateStats* stats = nullptr);

}  // namespace brink
