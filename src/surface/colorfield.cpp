// colorfield_surface(): the SPH colour field of all particles, sampled on the blocks near them and
// contoured by marching tetrahedra (the baseline of the paper's Fig. 13).
#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "brink/error.hpp"
#include "brink/surface.hpp"
#include "spatial/grid.hpp"
#include "spatial/point_copy.hpp"
#include "sph/density.hpp"
#include "sph/particles.hpp"
#include "sph/sph_kernels.hpp"
#include "surface/block_field.hpp"
#include "surface/marching_tetrahedra.hpp"
#include "surface/vertex_normals.hpp"
#include "validation/checks.hpp"
#include "validation/team.hpp"

namespace brink {
namespace {

void check_dimension(int dim) {
  if (dim != 3)
    throw InputError(fmt::format("colorfield: a surface mesh needs 3D particles (got dimension {})", dim));
}

void check(const ValidatedPoints& particles, const ColorFieldOptions& o) {
  const Checks check{"colorfield"};
  check_dimension(particles.dim());
  if (particles.empty()) throw InputError("colorfield: no particles");
  check.positive("rho", o.rho);
  check.non_negative("h", o.h);
  if (!(o.iso > 0.0 && o.iso < 1.0))
    throw InputError(fmt::format("colorfield: iso must be in (0, 1) (got {})", o.iso));
  check.positive("cell_size", o.cell_size);
  check.threads(o.threads);
  if (o.smoothing < 0 || o.smoothing > 1000)
    throw InputError(fmt::format("colorfield: smoothing must be 0 to 1000 iterations (got {})", o.smoothing));
}

// The blocks whose vertices lie within `reach` of a particle, and their neighbours: outside them the
// field is zero, and the extra layer keeps every cell with a non-zero corner inside sampled blocks.
std::vector<CellCoord<3>> touched_blocks(const std::vector<Vec<3>>& points, double block, double reach) {
  std::vector<CellCoord<3>> blocks;
  for (const Vec<3>& p : points) {
    CellCoord<3> lo, hi;
    for (int k = 0; k < 3; ++k) {
      lo[k] = static_cast<std::int64_t>(std::floor((p[k] - reach) / block)) - 1;
      hi[k] = static_cast<std::int64_t>(std::floor((p[k] + reach) / block)) + 1;
    }
    for (std::int64_t z = lo[2]; z <= hi[2]; ++z)
      for (std::int64_t y = lo[1]; y <= hi[1]; ++y)
        for (std::int64_t x = lo[0]; x <= hi[0]; ++x) blocks.push_back({x, y, z});
    if (blocks.size() > (std::size_t{1} << 22)) {  // keep the list short while it grows
      std::sort(blocks.begin(), blocks.end(), cell_before<3>);
      blocks.erase(std::unique(blocks.begin(), blocks.end()), blocks.end());
    }
  }
  std::sort(blocks.begin(), blocks.end(), cell_before<3>);
  blocks.erase(std::unique(blocks.begin(), blocks.end()), blocks.end());
  return blocks;
}

}  // namespace

SurfaceMesh colorfield_surface(std::span<const double> coordinates, int dim, const ColorFieldOptions& options,
                               SurfaceStats* stats) {
  check_dimension(dim);
  return colorfield_surface(check_points(coordinates, dim, "colorfield"), options, stats);
}

SurfaceMesh colorfield_surface(const ValidatedPoints& particles, const ColorFieldOptions& options,
                               SurfaceStats* stats) {
  check(particles, options);
  const std::span<const double> coordinates = particles.coordinates();
  SurfaceStats local;
  SurfaceStats& s = stats ? *stats : local;
  s = {};
  const auto start = std::chrono::steady_clock::now();
  const int team = team_size(options.threads);
  const sph::CubicSpline<3> w(options.h > 0.0 ? options.h : options.rho);
  const double support = w.support();

  const Vec<3> lo = lower_corner<3>(coordinates, team);
  SparseGrid<3> grid;
  grid.build(coordinates, lo, support, team);
  s.input_points = grid.point_count();

  // The rest density n0: the 90th percentile of the particles' own kernel sums (as the detectors take it).
  std::vector<double> own(grid.point_count());
  sph::parallel_for(static_cast<std::uint32_t>(own.size()), team, [&](std::uint32_t t) {
    double sum = 0.0;
    grid.for_each_within(grid.local_point(t), support, [&](std::uint32_t, double r2) { sum += w.value(r2); });
    own[t] = sum;
  });
  const double n0 = sph::reference_density(own, 0.9, 0.0);

  // Sampled in grid-local coordinates (the particles' lower corner at zero), positions shifted back below.
  const double spacing = options.cell_size * options.rho;
  std::vector<Vec<3>> local_points(grid.point_count());
  for (std::uint32_t t = 0; t < grid.point_count(); ++t) local_points[t] = grid.local_point(t);
  surface::BlockField field({0.0, 0.0, 0.0}, spacing,
                            touched_blocks(local_points, spacing * surface::BlockField::edge, support), 0.0);
  field.fill(team, [&](const Vec<3>& x) {
    double sum = 0.0;
    grid.for_each_within(x, support, [&](std::uint32_t, double r2) { sum += w.value(r2); });
    return sum / n0;
  });
  SurfaceMesh mesh = surface::contour(field, options.iso, team);
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v)
    for (int k = 0; k < 3; ++k) mesh.vertices[3 * v + k] += lo[k];
  s.reconstruction_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  surface::smooth(mesh, options.smoothing, s);
  if (options.vertex_normals) {
    const auto t = std::chrono::steady_clock::now();
    surface::VertexNormals v = surface::colorfield_vertex_normals(mesh, coordinates, w.h, team);
    mesh.normals = std::move(v.normals);
    s.face_normal_vertices = v.from_faces;
    s.normal_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  }
  return mesh;
}

}  // namespace brink
