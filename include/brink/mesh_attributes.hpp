// Implemented in src/surface/ (mesh_attributes.cpp, vertex_normals.cpp).
// Per-vertex data on a surface mesh beyond its positions: normals from its triangles, and particle
// attributes (velocity, pressure, ...) interpolated onto its vertices, as splashsurf's
// --interpolate-attributes does. The writers of brink/mesh_io.hpp carry both.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "brink/points.hpp"
#include "brink/surface.hpp"

namespace brink {

// The area-weighted normal of the triangles around each vertex (the cross products summed, then
// normalised): x y z per vertex, unit, outward for a mesh oriented as SurfaceMesh says; (0, 0, 0) for a
// vertex on no triangle of non-zero area. Throws InputError when a triangle names a missing vertex.
std::vector<double> face_weighted_normals(const SurfaceMesh& mesh);

// One per-particle attribute to interpolate: `components` values per particle, particle-major.
struct ParticleAttribute {
  std::string name;
  int components = 1;
  bool float32 = false;  // write the interpolated values as float32 (else float64)
  std::span<const double> values;
};

struct AttributeInterpolation {
  double rho = 0.0;  // required, > 0: the particles' sampling radius (data length unit)
  double h = 0.0;    // cubic-spline smoothing length (support 2h), data length unit; 0: rho
  int threads = 0;   // 0: OpenMP's default
};

// What interpolate_attributes() did.
struct InterpolationStats {
  // Vertices with no particle within the support 2h, which take their nearest particle's values.
  std::size_t vertices_without_support = 0;
  double seconds = 0.0;
};

// Adds one MeshAttribute per `attributes` entry to mesh.attributes (same name, components and
// float32), each vertex x getting the Shepard-normalised SPH sum over all particles j within 2h:
// A(x) = sum_j W(|x - x_j|, h) A_j / sum_j W(|x - x_j|, h), W the cubic spline (M4). Constants are
// reproduced exactly; a field linear in x gives its value at the kernel-weighted mean position of the
// neighbours, which near a free surface lies inside the fluid (about 0.3 to 0.5 h below a vertex), not
// at x. `coordinates`: dim = 3 values per particle, the particles the attributes belong to. Throws
// InputError for dim other than 3, bad coordinates, an empty or repeated name (also against
// mesh.attributes), components < 1, a value count other than particles x components, a non-finite
// value, no particles, or rho / h out of range.
InterpolationStats interpolate_attributes(SurfaceMesh& mesh, std::span<const double> coordinates, int dim,
                                          std::span<const ParticleAttribute> attributes,
                                          const AttributeInterpolation& options);

// The same for positions checked once by check_points() (brink/points.hpp): not checked again.
InterpolationStats interpolate_attributes(SurfaceMesh& mesh, const ValidatedPoints& particles,
                                          std::span<const ParticleAttribute> attributes,
                                          const AttributeInterpolation& options);

}  // namespace brink
