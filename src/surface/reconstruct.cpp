// reconstruct_surface(): checked input -> oriented boundary points -> Screened Poisson or the
// narrow-band implicit -> cleanup.
#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "band/band_frame.hpp"
#include "brink/error.hpp"
#include "brink/surface.hpp"
#include "spatial/grid_build.hpp"
#include "spatial/vec.hpp"
#include "sph/particles.hpp"
#include "sph/small_matrix.hpp"
#include "surface/component_bridge.hpp"
#include "surface/component_support.hpp"
#include "surface/droplets.hpp"
#include "surface/implicit_surface.hpp"
#include "surface/mesh_measures.hpp"
#include "surface/mesh_repair.hpp"
#include "surface/oriented_points.hpp"
#include "surface/particle_insertion.hpp"
#include "surface/particle_pull.hpp"
#include "surface/poisson.hpp"
#include "surface/reconstruct_with.hpp"
#include "surface/rim_refinement.hpp"
#include "surface/sheets.hpp"
#include "surface/sliver_removal.hpp"
#include "surface/vertex_normals.hpp"
#include "validation/checks.hpp"
#include "validation/team.hpp"

namespace brink {
namespace {

using surface::OrientedPoints;

// The band methods' defaults, in units of rho. On the 113K bunny (rho = 1.45 surface spacings) a
// kernel of rho / 2 came closest to the reference mesh (mean 0.020 rho; 0.7 rho: 0.028, rho: 0.038),
// and a band of rho keeps the fits out of the interior, where points of both sides of a thin part
// (the ears) meet and a fit can turn positive (a band of 2 rho left a pocket 2 rho deep).
constexpr double kDefaultKernel = 0.5, kDefaultBand = 1.0;
// Two components nearer than this (in rho, a fifth of the particle spacing at rho = 1.3 to 1.5
// spacings) are one body that the grid parted: Enright's film at t = 1.5 left two pieces 0.02 and
// 0.07 rho off its sheet.
constexpr double kBridgeGap = 0.15;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void check_dimension(int dim) {
  if (dim != 3)
    throw InputError(fmt::format("surface: a surface mesh needs 3D particles (got dimension {})", dim));
}

// `own_normals`: the normals are left to the surface (reconstruct_surface_with's colour_field).
void check(const ValidatedPoints& points, std::span<const std::uint8_t> is_boundary,
           std::span<const double> normals, const SurfaceOptions& o, bool own_normals) {
  const Checks check{"surface"};
  check_dimension(points.dim());
  const std::size_t n = points.size();
  if (is_boundary.size() != n)
    throw InputError(fmt::format("surface: {} boundary flags for {} particles", is_boundary.size(), n));
  if (normals.size() != 3 * n && !(own_normals && normals.empty()))
    throw InputError(
        fmt::format("surface: {} normal components for {} particles (3 each)", normals.size(), n));
  // Given normals (Python, the library) are zero where there is none, never NaN: a NaN one would
  // poison the fit around it, and a mesh with NaN vertices is one brink's own readers refuse.
  for (std::size_t i = 0; i < normals.size(); ++i)
    if (!std::isfinite(normals[i]))
      throw InputError(fmt::format("surface: the normal of particle {} has a non-finite component ({})",
                                   i / 3, normals[i]));
  check.positive("rho", o.rho);
  if (o.depth < 0 || o.depth > 14)
    throw InputError(fmt::format("surface: depth must be 0 (automatic) or 1 to 14 (got {})", o.depth));
  check.positive("cell_size", o.cell_size);
  check.threads(o.threads);
  if (o.smoothing < 0 || o.smoothing > 1000)
    throw InputError(fmt::format("surface: smoothing must be 0 to 1000 iterations (got {})", o.smoothing));
  if (o.method != SurfaceMethod::poisson && o.method != SurfaceMethod::apss &&
      o.method != SurfaceMethod::imls)
    throw InputError(fmt::format("surface: unknown surface method ({})", static_cast<int>(o.method)));
  check.non_negative("kernel_radius", o.kernel_radius);
  check.non_negative("band_radius", o.band_radius);
  if (!(o.particle_vertices >= 0.0 && o.particle_vertices < 1.0))
    throw InputError(fmt::format("surface: particle_vertices must lie in [0, 1) (units of rho; got {})",
                                 o.particle_vertices));
  if (!std::isfinite(o.offset) || std::abs(o.offset) >= o.rho)
    throw InputError(fmt::format("surface: |offset| must be below rho = {} (got {})", o.rho, o.offset));
  if (o.method == SurfaceMethod::poisson) return;
  const double h = o.kernel_radius > 0.0 ? o.kernel_radius : kDefaultKernel * o.rho;
  const double band = o.band_radius > 0.0 ? o.band_radius : kDefaultBand * o.rho;
  if (band < o.rho || band > 3.0 * h)
    throw InputError(
        fmt::format("surface: band_radius must lie between rho = {} and 3 x kernel_radius = {} (got {})",
                    o.rho, 3.0 * h, band));
  // A grid finer than rho / 20 would cost millions of vertices per particle of surface.
  if (o.cell_size < 0.05 || o.cell_size > 1.0)
    throw InputError(fmt::format(
        "surface: cell_size must lie between 0.05 and 1 (units of rho) for the band methods (got {})",
        o.cell_size));
}

// The band methods' settings and frame: its origin lies below every particle by more than the band,
// so that the grid's indices are non-negative and coordinates small; the particles in it, in a grid of
// cells of rho (the sheets and the band's signs read it).
struct BandFrame {
  surface::ImplicitSettings settings;
  Vec<3> origin;
  SparseGrid<3> particles;

  BandFrame(const ValidatedPoints& points, const SurfaceOptions& o) {
    const std::span<const double> coordinates = points.coordinates();
    surface::ImplicitSettings& s = settings;
    s.method = o.method;
    s.rho = o.rho;
    s.h = o.kernel_radius > 0.0 ? o.kernel_radius : kDefaultKernel * o.rho;
    s.band = o.band_radius > 0.0 ? o.band_radius : kDefaultBand * o.rho;
    s.cell = o.cell_size * o.rho;
    s.offset = o.offset;
    s.recheck_triangles = o.recheck_triangles;
    s.threads = team_size(o.threads);
    origin = band::band_origin<3>(points.lower<3>(), s.cell, s.band);
    particles.build_with([&](std::size_t i) { return local(&coordinates[3 * i]); }, coordinates.size() / 3,
                         Vec<3>{}, s.rho, s.threads);
  }
  Vec<3> local(const double* p) const { return {p[0] - origin[0], p[1] - origin[1], p[2] - origin[2]}; }
};

static_assert(SurfaceOptions{}.recheck_triangles == surface::kMostRecheckedTriangles,
              "the public default is the removal's");

// The band's implicit surface. Without a `contour`, the frame's particle grid is freed once the field
// is computed.
SurfaceMesh band_surface(BandFrame& frame, const OrientedPoints& oriented, std::size_t& evaluated,
                         const surface::ImplicitContour& contour) {
  std::vector<Vec<3>> points(oriented.size()), normals(oriented.size()), sheets;
  for (std::size_t i = 0; i < oriented.size(); ++i) {
    points[i] = frame.local(&oriented.points[3 * i]);
    normals[i] = {oriented.normals[3 * i], oriented.normals[3 * i + 1], oriented.normals[3 * i + 2]};
  }
  for (const std::vector<double>* wrapped : {&oriented.sheets, &oriented.rims, &oriented.lone})
    for (std::size_t i = 0; i < wrapped->size(); i += 3) sheets.push_back(frame.local(&(*wrapped)[i]));
  std::vector<std::vector<Vec<3>>> droplets;
  for (const std::vector<double>& d : oriented.droplets) {
    std::vector<Vec<3>>& local = droplets.emplace_back();
    for (std::size_t i = 0; i < d.size(); i += 3) local.push_back(frame.local(&d[i]));
  }
  SurfaceMesh mesh =
      contour ? contour(points, normals, sheets, droplets, frame.particles, frame.settings, &evaluated)
              : surface::implicit_surface(points, normals, sheets, droplets, std::move(frame.particles),
                                          frame.settings, &evaluated);
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v)
    for (int k = 0; k < 3; ++k) mesh.vertices[3 * v + k] += frame.origin[k];
  return mesh;
}

// Throws when the points span no volume: all on one plane or line (thinner than 1e-3 rho).
void check_spread(const OrientedPoints& o, double rho) {
  const std::size_t n = o.size() + o.sheet_count();
  auto at = [&](std::size_t i, int k) {
    return i < o.size() ? o.points[3 * i + k] : o.sheets[3 * (i - o.size()) + k];
  };
  double mean[3] = {};
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) mean[k] += at(i, k) / static_cast<double>(n);
  sph::Matrix<3> c{};
  for (std::size_t i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a)
      for (int b = a; b < 3; ++b)
        c[a][b] += (at(i, a) - mean[a]) * (at(i, b) - mean[b]) / static_cast<double>(n);
  const double thickness = std::sqrt(std::max(0.0, sph::smallest_eigenvalue<3>(c)));
  if (thickness < 1e-3 * rho)
    throw InputError(
        fmt::format("surface: the {} boundary particles lie on one plane or line (spread {:.3g} across it, "
                    "rho {:.6g}): they "
                    "bound no volume",
                    n, thickness, rho));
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
  check_dimension(dim);
  return reconstruct_surface(check_points(coordinates, dim, "surface"), is_boundary, normals, options, stats);
}

SurfaceMesh reconstruct_surface(const ValidatedPoints& points, std::span<const std::uint8_t> is_boundary,
                                std::span<const double> normals, const SurfaceOptions& options,
                                SurfaceStats* stats) {
  return surface::reconstruct_surface_with(points, is_boundary, normals, options, stats, {});
}

SurfaceMesh surface::reconstruct_surface_with(const ValidatedPoints& points,
                                              std::span<const std::uint8_t> is_boundary,
                                              std::span<const double> normals, const SurfaceOptions& options,
                                              SurfaceStats* stats, const ImplicitContour& contour,
                                              const NormalOptions* colour_field) {
  SurfaceStats local;
  SurfaceStats& s = stats ? *stats : local;
  s = {};
  const bool band = options.method != SurfaceMethod::poisson;
  // Given no normals, the band methods compute the colour field's only where their planes need them.
  const bool own_normals = colour_field != nullptr && normals.empty() && band;
  check(points, is_boundary, normals, options, own_normals);
  const std::span<const double> coordinates = points.coordinates();
  // The band methods' stage counts what only they need: the particles' grid, the sheets, the
  // droplets and the planes' normals (a fifth of the stage on the 113K bunny), not only the field.
  const auto begin = std::chrono::steady_clock::now();
  const std::size_t n = is_boundary.size(), boundary = std::count(is_boundary.begin(), is_boundary.end(), 1);
  std::optional<BandFrame> frame;
  std::vector<std::uint8_t> sheet;
  std::vector<std::vector<std::uint32_t>> droplets;
  if (band && n > 0) {
    frame.emplace(points, options);
    sheet = surface::sheet_particles(frame->particles, is_boundary, options.rho, frame->settings.threads);
    droplets = surface::find_droplets(frame->particles, is_boundary, options.rho);
  }
  const auto sheets = static_cast<std::size_t>(std::count(sheet.begin(), sheet.end(), surface::kSheet));
  const auto thin = static_cast<std::size_t>(std::count(sheet.begin(), sheet.end(), surface::kThin));
  // Every particle on the boundary: the particles sample no volume, unless they all lie in sheets or
  // thin parts (a film, a slab two particles thick), which the band methods wrap.
  if (boundary == n && n > 0 && sheets + thin < n)
    throw InputError(
        fmt::format("surface: all {} particles are boundary particles: at rho = {:.6g} they do not "
                    "sample a volume (is rho smaller than the particle spacing?)",
                    n, options.rho));
  const surface::ParticleRoles roles{is_boundary, sheet, droplets};
  const double cell = options.cell_size * options.rho;
  OrientedPoints oriented;
  if (own_normals) {
    oriented = surface::planes_oriented_points(points, roles, *colour_field, cell, options.rho,
                                               frame->settings.threads, frame->particles, frame->origin,
                                               s.colour_field_normals, s.colour_field_seconds);
  } else if (band) {
    oriented = surface::planes_oriented_points(coordinates, roles, normals, cell, options.rho,
                                               frame->settings.threads, frame->particles, frame->origin);
  } else {
    oriented = surface::oriented_points(coordinates, roles, normals, cell);
  }
  constexpr std::size_t minimum = 8;
  if (oriented.size() + sheets < minimum && droplets.empty())
    throw InputError(
        fmt::format("surface: too few boundary particles with a normal for a surface: {} of {} (at least {})",
                    oriented.size() + sheets, boundary, minimum));
  // The sheets inside droplets are the droplets' (their hulls): a frame of droplets alone has no spread.
  if (oriented.size() + oriented.sheet_count() > 0) check_spread(oriented, options.rho);
  s.input_points = oriented.size() + sheets + oriented.lone.size() / 3 + oriented.droplet_particles();
  s.sheet_points = sheets;

  auto start = std::chrono::steady_clock::now();
  SurfaceMesh mesh;
  if (options.method == SurfaceMethod::poisson) {
    surface::PoissonSettings poisson;
    poisson.depth =
        options.depth > 0 ? options.depth : automatic_depth(oriented, options.cell_size * options.rho);
    poisson.threads = options.threads;
    s.depth = poisson.depth;
    mesh = surface::screened_poisson(oriented.points, oriented.normals, poisson);
  } else {
    mesh = band_surface(*frame, oriented, s.field_values, contour);
  }
  // The colour field's normals computed here are a stage of their own (reconstruct's "normals").
  s.reconstruction_seconds = seconds_since(band ? begin : start) - s.colour_field_seconds;

  start = std::chrono::steady_clock::now();
  surface::SplitResult split;
  if (options.method == SurfaceMethod::poisson) {
    s.removed_triangles = surface::remove_degenerate_and_doubled(mesh);
    split = surface::split_non_manifold(mesh);
    s.split_vertices = split.copies;
    // Its marching cubes leaves slivers too; the triangles change, so their components are found again.
    const surface::SliverStats slivers =
        surface::remove_octree_slivers(mesh, oriented.points, s.depth, surface::PoissonSettings{}.scale);
    if (slivers.collapsed + slivers.flipped > 0)
      split.component = surface::triangle_components(mesh, split.components);
  } else {  // marching tetrahedra: closed and manifold already, no repeated vertex
    split.component = surface::manifold_components(mesh, split.components);
  }
  // One component is the surface itself; with more, each must be nearest to enough particles.
  if (options.min_component > 0 && split.components > 1) {
    std::vector<double> supporting = oriented.points;  // a sheet's envelope lies within rho of it too
    supporting.insert(supporting.end(), oriented.sheets.begin(), oriented.sheets.end());
    const std::vector<std::size_t> support = surface::component_support(
        mesh, split.component, split.components, supporting, options.rho, options.threads);
    // A droplet is as real as a large volume, however few its particles: its hull stays, as does the
    // envelope of a boundary particle without a normal.
    std::vector<double> small = oriented.lone;
    for (const std::vector<double>& d : oriented.droplets) small.insert(small.end(), d.begin(), d.end());
    const std::vector<std::size_t> lone = surface::component_support(mesh, split.component, split.components,
                                                                     small, options.rho, options.threads);
    std::vector<std::uint8_t> keep(split.components);
    for (std::size_t c = 0; c < split.components; ++c) {
      keep[c] = support[c] >= options.min_component || lone[c] > 0;
      s.removed_components += !keep[c];
    }
    s.removed_triangles += surface::keep_components(mesh, split.component, keep);
    std::erase_if(split.component, [&](std::uint32_t c) { return !keep[c]; });
  }
  // Components closer than the particles resolve are one body (a stretched film's two sheets).
  if (band && split.components - s.removed_components > 1)
    s.bridged_components = surface::bridge_touching_components(mesh, split.component, split.components,
                                                               kBridgeGap * options.rho, 5.5)
                               .bridges;
  surface::remove_unused_vertices(mesh);
  if (band && options.refine_rims)
    s.refined_edges =
        surface::refine_rims(mesh, oriented, coordinates, is_boundary, options, frame->settings.h)
            .split_edges;
  if (band)
    s.pulled_vertices =
        surface::pull_to_particles(mesh, coordinates, is_boundary, sheet, droplets, options).moved;
  if (band) s.inserted_vertices = surface::insert_particle_vertices(mesh, oriented.points, options);
  s.cleanup_seconds = seconds_since(start);
  surface::smooth(mesh, options.smoothing, s);
  if (options.vertex_normals) {  // last: from the final vertices, after every cleanup
    start = std::chrono::steady_clock::now();
    surface::VertexNormals v =
        band ? surface::band_vertex_normals(mesh, oriented.points, oriented.normals, options.method,
                                            frame->settings.h, options.offset, 0.25 * frame->settings.cell,
                                            options.threads)
             : surface::face_vertex_normals(mesh);
    mesh.normals = std::move(v.normals);
    s.face_normal_vertices = v.from_faces;
    s.normal_seconds = seconds_since(start);
  }
  return mesh;
}

}  // namespace brink
