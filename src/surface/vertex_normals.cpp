// Vertex normals from the fields' gradients (surface/vertex_normals.hpp).
#include "surface/vertex_normals.hpp"

#include <cmath>

#include "brink/mesh_attributes.hpp"
#include "implicit/point_set_field.hpp"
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
  std::vector<Vec<3>> local, unit(normals.size() / 3);
  Vec<3> lo = copy_points<3>(points, team, local);
  for (int k = 0; k < 3; ++k) lo[k] -= 4.0 * h;  // the field's frame: coordinates >= 0 near the points
  for (auto& p : local) p = p - lo;
  for (std::size_t i = 0; i < unit.size(); ++i) unit[i] = {normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]};
  // The gradient of the very field the mesh was contoured from, by finite differences: the normal
  // of its zero set, which the fitted sphere's own gradient is not where the fit turns with x.
  const double step = 1e-3 * h;
  const auto run = [&](const auto& field) {
    sph::parallel_for(static_cast<std::uint32_t>(mesh.vertex_count()), team, [&](std::uint32_t v) {
      const Vec<3> x = vertex_at(mesh, v, lo);
      const auto near = field.local(x, x + Vec<3>{step, step, step});
      const double at = near(x);
      Vec<3> g;
      for (int k = 0; k < 3; ++k) {  // forward differences: their O(step) error is ~1e-3 h / R
        Vec<3> a = x;
        a[k] += step;
        g[k] = near(a) - at;
      }
      from_faces[v] = choose(out, v, g, std::abs(at) <= tolerance, faces);
    });
  };
  if (method == SurfaceMethod::apss)
    run(implicit::ApssField<3>(local, unit, h, offset, 3.0 * h, team));
  else
    run(implicit::ImlsField<3>(local, unit, h, offset, 3.0 * h, team));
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
