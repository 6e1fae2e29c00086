// reconstruct_surface(): checked input -> oriented boundary points -> Screened Poisson -> cleanup.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "brink/error.hpp"
#include "brink/surface.hpp"
#include "methods/particles.hpp"
#include "methods/small_matrix.hpp"
#include "surface/component_support.hpp"
#include "surface/mesh_measures.hpp"
#include "surface/mesh_repair.hpp"
#include "surface/poisson.hpp"
#include "validation/checks.hpp"

namespace brink {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void check(std::span<const double> coordinates, int dim, std::span<const std::uint8_t> is_boundary,
           std::span<const double> normals, const SurfaceOptions& o) {
  const Checks check{"surface"};
  if (dim != 3)
    throw InputError(fmt::format("surface: a surface mesh needs 3D particles (got dimension {})", dim));
  check.positions(coordinates, dim);
  const std::size_t n = coordinates.size() / 3;
  if (is_boundary.size() != n)
    throw InputError(fmt::format("surface: {} boundary flags for {} particles", is_boundary.size(), n));
  if (normals.size() != 3 * n)
    throw InputError(
        fmt::format("surface: {} normal components for {} particles (3 each)", normals.size(), n));
  check.positive("rho", o.rho);
  if (o.depth < 0 || o.depth > 14)
    throw InputError(fmt::format("surface: depth must be 0 (automatic) or 1 to 14 (got {})", o.depth));
  check.positive("cell_size", o.cell_size);
  check.threads(o.threads);
}

// The boundary particles with a normal, as two interleaved arrays.
struct OrientedPoints {
  std::vector<double> points, normals;
  std::size_t size() const { return points.size() / 3; }
};

OrientedPoints oriented_points(std::span<const double> coordinates, std::span<const std::uint8_t> is_boundary,
                               std::span<const double> normals) {
  OrientedPoints o;
  for (std::size_t i = 0; i < is_boundary.size(); ++i) {
    const double* n = &normals[3 * i];
    if (!is_boundary[i] || (n[0] == 0.0 && n[1] == 0.0 && n[2] == 0.0)) continue;
    o.points.insert(o.points.end(), &coordinates[3 * i], &coordinates[3 * i + 3]);
    o.normals.insert(o.normals.end(), n, n + 3);
  }
  return o;
}

// Throws when the points span no volume: all on one plane or line (thinner than 1e-3 rho).
void check_spread(const OrientedPoints& o, double rho) {
  double mean[3] = {};
  for (std::size_t i = 0; i < o.size(); ++i)
    for (int k = 0; k < 3; ++k) mean[k] += o.points[3 * i + k] / static_cast<double>(o.size());
  methods::Matrix<3> c{};
  for (std::size_t i = 0; i < o.size(); ++i)
    for (int a = 0; a < 3; ++a)
      for (int b = a; b < 3; ++b)
        c[a][b] +=
            (o.points[3 * i + a] - mean[a]) * (o.points[3 * i + b] - mean[b]) / static_cast<double>(o.size());
  const double thickness = std::sqrt(std::max(0.0, methods::smallest_eigenvalue<3>(c)));
  if (thickness < 1e-3 * rho)
    throw InputError(
        fmt::format("surface: the {} boundary particles lie on one plane or line (spread {:.3g} across it, "
                    "rho {:.6g}): they "
                    "bound no volume",
                    o.size(), thickness, rho));
}

// The smallest depth whose finest cell (1.1 times the points' bounding cube over 2^depth) is at most
// `cell`, within 4 to 12.
int automatic_depth(const OrientedPoints& o, double cell) {
  double lo[3], hi[3];
  for (int k = 0; k < 3; ++k) lo[k] = hi[k] = o.points[k];
  for (std::size_t i = 0; i < o.size(); ++i)
    for (int k = 0; k < 3; ++k)
      lo[k] = std::min(lo[k], o.points[3 * i + k]), hi[k] = std::max(hi[k], o.points[3 * i + k]);
  const double side = 1.1 * std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  return std::clamp(static_cast<int>(std::ceil(std::log2(side / cell))), 4, 12);
}

}  // namespace

SurfaceMesh reconstruct_surface(std::span<const double> coordinates, int dim,
                                std::span<const std::uint8_t> is_boundary, std::span<const double> normals,
                                const SurfaceOptions& options, SurfaceStats* stats) {
  SurfaceStats local;
  SurfaceStats& s = stats ? *stats : local;
  s = {};
  check(coordinates, dim, is_boundary, normals, options);
  const std::size_t n = is_boundary.size(), boundary = std::count(is_boundary.begin(), is_boundary.end(), 1);
  if (boundary == n && n > 0)
    throw InputError(
        fmt::format("surface: all {} particles are boundary particles: at rho = {:.6g} they do not "
                    "sample a volume (is rho smaller than the particle spacing?)",
                    n, options.rho));
  const OrientedPoints oriented = oriented_points(coordinates, is_boundary, normals);
  constexpr std::size_t minimum = 8;
  if (oriented.size() < minimum)
    throw InputError(
        fmt::format("surface: too few boundary particles with a normal for a surface: {} of {} (at least {})",
                    oriented.size(), boundary, minimum));
  check_spread(oriented, options.rho);
  s.input_points = oriented.size();

  auto start = std::chrono::steady_clock::now();
  surface::PoissonSettings poisson;
  poisson.depth =
      options.depth > 0 ? options.depth : automatic_depth(oriented, options.cell_size * options.rho);
  poisson.threads = options.threads;
  s.depth = poisson.depth;
  SurfaceMesh mesh = surface::screened_poisson(oriented.points, oriented.normals, poisson);
  s.reconstruction_seconds = seconds_since(start);

  start = std::chrono::steady_clock::now();
  s.removed_triangles = surface::remove_degenerate_and_doubled(mesh);
  const surface::SplitResult split = surface::split_non_manifold(mesh);
  s.split_vertices = split.copies;
  // One component is the surface itself; with more, each must be nearest to enough particles.
  if (options.min_component > 0 && split.components > 1) {
    const std::vector<std::size_t> support = surface::component_support(
        mesh, split.component, split.components, oriented.points, options.rho, options.threads);
    std::vector<std::uint8_t> keep(split.components);
    for (std::size_t c = 0; c < split.components; ++c) {
      keep[c] = support[c] >= options.min_component;
      s.removed_components += !keep[c];
    }
    s.removed_triangles += surface::keep_components(mesh, split.component, keep);
  }
  surface::remove_unused_vertices(mesh);
  s.cleanup_seconds = seconds_since(start);
  return mesh;
}

}  // namespace brink
