// Vertex normals from the fields' gradients (surface/vertex_normals.hpp).
#include "surface/vertex_normals.hpp"

#include <cmath>

#include "brink/mesh_attributes.hpp"
#include "implicit/fits.hpp"
#include "sph/particles.hpp"
#include "sph/sph_kernels.hpp"
#include "spatial/grid.hpp"
#include "spatial/point_copy.hpp"
#include "validation/team.hpp"

namespace brink::surface {
namespace {

// The exact gradient of the IMLS field f = sum w d / sum w, d = (x - q) . n, w = exp(-|x - q|^2 / h^2):
// grad f = (sum w n + sum d grad w) / sum w - f sum grad w / sum w, grad w = 2 w (q - x) / h^2.
struct ImlsGradient {
  double sw = 0.0, swd = 0.0;
  Vec<3> swn{}, swpd{}, swp{};
  void add(double w, const Vec<3>& p, const Vec<3>& n) {
    const double d = -(p[0] * n[0] + p[1] * n[1] + p[2] * n[2]);
    sw += w, swd += w * d;
    swn = swn + w * n, swpd = swpd + (w * d) * p, swp = swp + w * p;
  }
  double distance() const { return sw > 0.0 ? swd / sw : NAN; }
  Vec<3> gradient(double inv_h2) const {
    const double f = swd / sw;
    return (1.0 / sw) * (swn + (2.0 * inv_h2) * swpd) - (2.0 * inv_h2 * f / sw) * swp;
  }
};

double dot(const Vec<3>& a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Keeps `g` (normalised) at vertex v when it is finite, non-zero and faces the triangles' side;
// otherwise the faces' normal.
// Returns whether it took the faces' normal.
bool choose(VertexNormals& out, std::size_t v, const Vec<3>& g, bool usable, const std::vector<double>& faces) {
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

VertexNormals face_vertex_normals(const SurfaceMesh& mesh) {
  VertexNormals out;
  out.normals = face_weighted_normals(mesh);
  out.from_faces = mesh.vertex_count();
  return out;
}

VertexNormals band_vertex_normals(const SurfaceMesh& mesh, std::span<const double> points,
                                  std::span<const double> normals, SurfaceMethod method, double h, double offset,
                                  double tolerance, int threads) {
  const std::vector<double> faces = face_weighted_normals(mesh);
  VertexNormals out;
  out.normals.assign(faces.size(), 0.0);
  std::vector<std::uint8_t> from_faces(mesh.vertex_count(), 0);
  const int team = team_size(threads);
  std::vector<Vec<3>> local;
  const Vec<3> lo = copy_points<3>(points, team, local);
  const double radius = 3.0 * h, inv_h2 = 1.0 / (h * h);
  SparseGrid<3> grid;
  grid.build(local, lo, radius, team);
  const auto normal_of = [&](std::uint32_t s) {
    const double* n = &normals[3 * std::size_t(grid.input_index(s))];
    return Vec<3>{n[0], n[1], n[2]};
  };
  sph::parallel_for(static_cast<std::uint32_t>(mesh.vertex_count()), team, [&](std::uint32_t v) {
    const Vec<3> x = vertex_at(mesh, v, lo);
    double distance = NAN;
    Vec<3> g{};
    if (method == SurfaceMethod::apss) {
      implicit::ApssFit<3> fit;
      grid.for_each_within(x, radius, [&](std::uint32_t s, double r2) {
        fit.add(std::exp(-r2 * inv_h2), grid.local_point(s) - x, normal_of(s), r2);
      });
      distance = fit.distance();
      g = fit.gradient();
    } else {
      ImlsGradient fit;
      grid.for_each_within(x, radius, [&](std::uint32_t s, double r2) {
        fit.add(std::exp(-r2 * inv_h2), grid.local_point(s) - x, normal_of(s));
      });
      distance = fit.distance();
      if (fit.sw > 0.0) g = fit.gradient(inv_h2);
    }
    from_faces[v] = choose(out, v, g, std::abs(distance - offset) <= tolerance, faces);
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
  std::vector<Vec<3>> local;
  const Vec<3> lo = copy_points<3>(particles, team, local);
  SparseGrid<3> grid;
  grid.build(local, lo, w.support(), team);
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
