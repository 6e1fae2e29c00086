// The passes over a finished mesh's vertices: the optional smoothing, then unit outward normals from
// the field the mesh was contoured from: the
// gradient of the band's fit (APSS sphere, IMLS planes) or of the colour field; the triangles'
// area-weighted normal where the vertex lies on no fit or the gradient disagrees with the triangles.
#pragma once

#include <span>
#include <vector>

#include "brink/surface.hpp"

namespace brink::surface {

struct VertexNormals {
  std::vector<double> normals;  // x y z per vertex
  std::size_t from_faces = 0;   // vertices that took the triangles' normal
};

// apss / imls: the band's field of the oriented `points` (interleaved x y z) and unit `normals`
// (Gaussian exp(-r^2 / h^2) cut at 3h, zero set `offset` outward), differentiated at each vertex; its
// gradient is the normal where the field is within `tolerance` of zero (the vertex lies on that
// field's zero set, not on a sheet's envelope) and points to the side the triangles face.
VertexNormals band_vertex_normals(const SurfaceMesh& mesh, std::span<const double> points,
                                  std::span<const double> normals, SurfaceMethod method, double h,
                                  double offset, double tolerance, int threads);

// Minus the gradient of the colour field sum_j W(x - x_j) (cubic spline of smoothing length h) of the
// particles (interleaved x y z).
VertexNormals colorfield_vertex_normals(const SurfaceMesh& mesh, std::span<const double> particles, double h,
                                        int threads);

// The triangles' area-weighted normals for every vertex (Screened Poisson's meshes).
VertexNormals face_vertex_normals(const SurfaceMesh& mesh);

// `iterations` of smooth_mesh() (none for 0), its volume changes recorded in `stats`.
void smooth(SurfaceMesh& mesh, int iterations, SurfaceStats& stats);

}  // namespace brink::surface
