// face_weighted_normals() and interpolate_attributes(): per-vertex data from the triangles and from
// the particles (brink/mesh_attributes.hpp).
#include "brink/mesh_attributes.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <set>

#include "brink/error.hpp"
#include "spatial/grid.hpp"
#include "spatial/point_copy.hpp"
#include "sph/particles.hpp"
#include "sph/sph_kernels.hpp"
#include "validation/checks.hpp"
#include "validation/team.hpp"

namespace brink {

std::vector<double> face_weighted_normals(const SurfaceMesh& mesh) {
  const std::size_t n = mesh.vertex_count();
  for (const std::uint32_t v : mesh.triangles)
    if (v >= n) throw InputError(fmt::format("mesh: a triangle names vertex {} of {}", v, n));
  std::vector<double> normals(3 * n, 0.0);
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const std::uint32_t* c = &mesh.triangles[3 * t];
    const double* a = &mesh.vertices[3 * std::size_t(c[0])];
    const double* b = &mesh.vertices[3 * std::size_t(c[1])];
    const double* d = &mesh.vertices[3 * std::size_t(c[2])];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
    // The cross product is twice the area times the unit normal: summing it weights by area.
    const double x[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j) normals[3 * std::size_t(c[k]) + j] += x[j];
  }
  for (std::size_t v = 0; v < n; ++v) {
    double* m = &normals[3 * v];
    const double length = std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
    for (int j = 0; j < 3; ++j) m[j] = length > 0.0 ? m[j] / length : 0.0;
  }
  return normals;
}

namespace {

void check_dimension(int dim) {
  if (dim != 3)
    throw InputError(
        fmt::format("attributes: interpolation onto a mesh needs 3D particles (got dimension {})", dim));
}

void check(const SurfaceMesh& mesh, const ValidatedPoints& particles,
           std::span<const ParticleAttribute> attributes, const AttributeInterpolation& o) {
  const Checks check{"attributes"};
  check_dimension(particles.dim());
  const std::size_t n = particles.size();
  if (n == 0 && !attributes.empty()) throw InputError("attributes: no particles to interpolate from");
  check.length("rho", o.rho);
  if (o.h != 0.0) check.length("h", o.h);
  check.threads(o.threads);
  std::set<std::string> names;
  for (const MeshAttribute& a : mesh.attributes) names.insert(a.name);
  for (const ParticleAttribute& a : attributes) {
    if (a.name.empty()) throw InputError("attributes: an attribute without a name");
    if (!names.insert(a.name).second)
      throw InputError(fmt::format("attributes: '{}' is named twice (or the mesh has it already)", a.name));
    if (a.components < 1)
      throw InputError(fmt::format("attributes: '{}' has {} components (at least 1)", a.name, a.components));
    if (a.values.size() != n * static_cast<std::size_t>(a.components))
      throw InputError(fmt::format("attributes: '{}' has {} values for {} particles x {} components", a.name,
                                   a.values.size(), n, a.components));
    for (std::size_t i = 0; i < a.values.size(); ++i)
      if (!std::isfinite(a.values[i]))
        throw InputError(fmt::format("attributes: '{}' of particle {} is not a finite number ({})", a.name,
                                     i / static_cast<std::size_t>(a.components), a.values[i]));
  }
}

}  // namespace

InterpolationStats interpolate_attributes(SurfaceMesh& mesh, std::span<const double> coordinates, int dim,
                                          std::span<const ParticleAttribute> attributes,
                                          const AttributeInterpolation& options) {
  check_dimension(dim);
  return interpolate_attributes(mesh, check_points(coordinates, dim, "attributes"), attributes, options);
}

InterpolationStats interpolate_attributes(SurfaceMesh& mesh, const ValidatedPoints& particles,
                                          std::span<const ParticleAttribute> attributes,
                                          const AttributeInterpolation& options) {
  const auto start = std::chrono::steady_clock::now();
  check(mesh, particles, attributes, options);
  const std::span<const double> coordinates = particles.coordinates();
  InterpolationStats stats;
  if (attributes.empty()) return stats;
  const int team = team_size(options.threads);
  const sph::CubicSpline<3> w(options.h > 0.0 ? options.h : options.rho);
  const double support = w.support();
  const Vec<3> lo = lower_corner<3>(coordinates, team);
  SparseGrid<3> grid;
  grid.build(coordinates, lo, support, team);

  const std::size_t vertices = mesh.vertex_count();
  std::vector<MeshAttribute> added;
  for (const ParticleAttribute& a : attributes)
    added.push_back({a.name, a.components, a.float32,
                     std::vector<double>(vertices * static_cast<std::size_t>(a.components), 0.0)});
  std::vector<std::uint8_t> unsupported(vertices, 0);
  sph::parallel_for(static_cast<std::uint32_t>(vertices), team, [&](std::uint32_t v) {
    const Vec<3> x = {mesh.vertices[3 * v] - lo[0], mesh.vertices[3 * v + 1] - lo[1],
                      mesh.vertices[3 * v + 2] - lo[2]};
    double total = 0.0;
    grid.for_each_within(x, support, [&](std::uint32_t s, double r2) {
      const double weight = w.value(r2);
      if (weight <= 0.0) return;
      total += weight;
      const std::size_t j = grid.input_index(s);
      for (std::size_t a = 0; a < attributes.size(); ++a) {
        const auto c = static_cast<std::size_t>(attributes[a].components);
        for (std::size_t k = 0; k < c; ++k)
          added[a].values[v * c + k] += weight * attributes[a].values[j * c + k];
      }
    });
    std::size_t nearest = 0;
    if (total > 0.0) {
      for (std::size_t a = 0; a < attributes.size(); ++a) {
        const auto c = static_cast<std::size_t>(attributes[a].components);
        for (std::size_t k = 0; k < c; ++k) added[a].values[v * c + k] /= total;
      }
      return;
    }
    // No particle within the support: the nearest one's values, found in two wider shells, else by
    // a scan of all particles (a walk of a box of cells would cost more).
    unsupported[v] = 1;
    double best = INFINITY;
    const auto closer = [&](std::uint32_t s, double r2) {
      if (r2 < best || (r2 == best && grid.input_index(s) < nearest))
        best = r2, nearest = grid.input_index(s);
    };
    for (double radius = 2.0 * support; radius <= 4.0 * support && !(best < INFINITY); radius *= 2.0)
      grid.for_each_within(x, radius, closer);
    if (best == INFINITY)
      for (std::uint32_t s = 0; s < grid.point_count(); ++s)
        closer(s, squared_distance<3>(grid.local_point(s), x));
    for (std::size_t a = 0; a < attributes.size(); ++a) {
      const auto c = static_cast<std::size_t>(attributes[a].components);
      for (std::size_t k = 0; k < c; ++k) added[a].values[v * c + k] = attributes[a].values[nearest * c + k];
    }
  });
  for (const std::uint8_t u : unsupported) stats.vertices_without_support += u;
  for (MeshAttribute& a : added) mesh.attributes.push_back(std::move(a));
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return stats;
}

}  // namespace brink
