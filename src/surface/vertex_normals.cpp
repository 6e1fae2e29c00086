// Vertex normals from the fields' gradients (surface/vertex_normals.hpp).
#include "surface/vertex_normals.hpp"

#include <array>
#include <cmath>

#include "brink/mesh_attributes.hpp"
#include "brink/mesh_smoothing.hpp"
#include "implicit/fits.hpp"
#include "spatial/grid.hpp"
#include "spatial/point_copy.hpp"
#include "sph/particles.hpp"
#include "sph/sph_kernels.hpp"
#include "surface/fit_steps.hpp"
#include "validation/team.hpp"

namespace brink::surface {
namespace {

double dot(const Vec<3>& a, const double* b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// Keeps `g` (normalised) at vertex v when it is finite, non-zero and faces the triangles' side;
// otherwise the faces' normal.
// Returns whether it took the faces' normal.
bool choose(VertexNormals& out, std::size_t v, const Vec<3>& g, bool usable,
            const std::vector<double>& faces) {
  const double length = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
  double* n = &out.normals[3 * v];
  const double* f = &faces[3 * v];
  if (usable && std::isfinite(length) && length > 0.0 && dot(g, f) > 0.0) {
    for (int k = 0; k < 3; ++k) n[k] = g[k] / length;
    return false;
  }
  for (int k = 0; k < 3; ++k) n[k] = f[k];
  return true;
}

std::size_t count(const std::vector<std::uint8_t>& flags) {
  std::size_t n = 0;
  for (const std::uint8_t f : flags) n += f;
  return n;
}

Vec<3> vertex_at(const SurfaceMesh& mesh, std::size_t v, const Vec<3>& lo) {
  return {mesh.vertices[3 * v] - lo[0], mesh.vertices[3 * v + 1] - lo[1], mesh.vertices[3 * v + 2] - lo[2]};
}

}  // namespace

void smooth(SurfaceMesh& mesh, int iterations, SurfaceStats& stats) {
  if (iterations == 0) return;
  const SmoothingStats s = smooth_mesh(mesh, iterations);
  const double before = std::abs(s.volume_before) > 0.0 ? std::abs(s.volume_before) : 1.0;
  stats.taubin_volume_change = (s.volume_taubin - s.volume_before) / before;
  stats.smoothed_volume_change = (s.volume_after - s.volume_before) / before;
  stats.smoothing_largest_move = s.largest_move;
}

VertexNormals face_vertex_normals(const SurfaceMesh& mesh) {
  VertexNormals out;
  out.normals = face_weighted_normals(mesh);
  out.from_faces = mesh.vertex_count();
  return out;
}

VertexNormals band_vertex_normals(const SurfaceMesh& mesh, std::span<const double> points,
                                  std::span<const double> normals, SurfaceMethod method, double h,
                                  double offset, double tolerance, int threads) {
  const std::vector<double> faces = face_weighted_normals(mesh);
  VertexNormals out;
  out.normals.assign(faces.size(), 0.0);
  std::vector<std::uint8_t> from_faces(mesh.vertex_count(), 0);
  const int team = team_size(threads);
  const Vec<3> lo = lower_corner<3>(points, team);
  SparseGrid<3> grid;
  grid.build(points, lo, 3.0 * h, team);  // 3^3 cells a search: ~15 points within 3h, lookups cost more
  // The gradient of the very field the mesh was contoured from, by forward differences (their
  // O(step) error is ~1e-3 h / R): the normal of its zero set, which the fitted sphere's own gradient
  // is not where the fit turns with x.
  const double step = 1e-3 * h, band = 3.0 * h;
  sph::parallel_for(static_cast<std::uint32_t>(mesh.vertex_count()), team, [&](std::uint32_t v) {
    const Vec<3> x = vertex_at(mesh, v, lo);
    const std::array<double, 4> f =
        method == SurfaceMethod::apss
            ? field_and_steps<implicit::ApssFit<3>>(grid, normals, x, h, band, step)
            : field_and_steps<implicit::ImlsFit<3>>(grid, normals, x, h, band, step);
    const Vec<3> g = {f[1] - f[0], f[2] - f[0], f[3] - f[0]};
    from_faces[v] = choose(out, v, g, std::abs(f[0] - offset) <= tolerance, faces);
  });
  out.from_faces = count(from_faces);
  return out;
}

VertexNormals colorfield_vertex_normals(const SurfaceMesh& mesh, std::span<const double> particles, double h,
                                        int threads) {
  const std::vector<double> faces = face_weighted_normals(mesh);
  VertexNormals out;
  out.normals.assign(faces.size(), 0.0);
  std::vector<std::uint8_t> from_faces(mesh.vertex_count(), 0);
  const int team = team_size(threads);
  const sph::CubicSpline<3> w(h);
  const Vec<3> lo = lower_corner<3>(particles, team);
  SparseGrid<3> grid;
  grid.build(particles, lo, w.support(), team);
  sph::parallel_for(static_cast<std::uint32_t>(mesh.vertex_count()), team, [&](std::uint32_t v) {
    const Vec<3> x = vertex_at(mesh, v, lo);
    Vec<3> g{};  // minus the gradient: the field falls outward
    grid.for_each_within(x, w.support(), [&](std::uint32_t s, double r2) {
      g = g - w.grad_factor(r2) * (x - grid.local_point(s));
    });
    from_faces[v] = choose(out, v, g, true, faces);
  });
  out.from_faces = count(from_faces);
  return out;
}

}  // namespace brink::surface
