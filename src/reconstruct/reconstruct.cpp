// The Sec. 5 chain of one frame: which stages run, with which of their options, in data units.
#include "brink/reconstruct.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <string>

#include "brink/error.hpp"
#include "brink/features.hpp"
#include "brink/normals.hpp"
#include "not_built.hpp"
#include "reconstruct/reconstruct_with.hpp"
#include "surface/reconstruct_with.hpp"

namespace brink {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

[[noreturn]] void refuse(const char* name, const std::string& why) {
  throw InputError(fmt::format("reconstruct: {} {}", name, why));
}

// An option set where it cannot apply is a mistake to report, not a value to ignore.
void refuse_what_does_not_apply(int dim, const ReconstructOptions& o) {
  if (dim == 2) {
    const char* why = "is for 3D meshes; 2D data gives closed curves";
    if (o.surface) refuse("surface", why);
    if (o.depth) refuse("depth", why);
    if (o.min_component) refuse("min_component", why);
    if (o.colorfield_h) refuse("colorfield_h", why);
    if (o.iso) refuse("iso", why);
    if (o.vertex_normals) refuse("vertex_normals", why);
    if (o.smoothing != 0) refuse("smooth", why);
    if (o.particle_vertices > 0.0) refuse("particle_vertices", why);
    if (o.particle_pull) refuse("particle_pull", why);
    if (o.refine_rims) refuse("refine_rims", why);
    if (o.recheck_triangles) refuse("recheck_triangles", why);
    if (!o.attributes.empty()) refuse("interpolate_attributes", why);
    if (o.attribute_h) refuse("attribute_h", why);
    if (o.decimate) refuse("decimate", why);
    return;
  }
  if (o.curve_field) refuse("curve_field", "is for 2D curves; 3D data gives a mesh");
  const SurfaceKind kind = o.surface.value_or(SurfaceKind::apss);
  const bool band = kind == SurfaceKind::apss || kind == SurfaceKind::imls;
  const char* surface = kind == SurfaceKind::poisson      ? "poisson"
                        : kind == SurfaceKind::colorfield ? "colorfield"
                                                          : "";
  if (!band) {
    if (o.kernel) refuse("kernel", fmt::format("is for the apss and imls surfaces, not {}", surface));
    if (o.band) refuse("band", fmt::format("is for the apss and imls surfaces, not {}", surface));
    if (o.offset) refuse("offset", fmt::format("is for the apss and imls surfaces, not {}", surface));
    if (o.particle_vertices > 0.0)
      refuse("particle_vertices", fmt::format("is for the apss and imls surfaces, not {}", surface));
    if (o.particle_pull)
      refuse("particle_pull", fmt::format("is for the apss and imls surfaces, not {}", surface));
    if (o.refine_rims)
      refuse("refine_rims", fmt::format("is for the apss and imls surfaces, not {}", surface));
    if (o.recheck_triangles)
      refuse("recheck_triangles", fmt::format("is for the apss and imls surfaces, not {}", surface));
  }
  if (kind != SurfaceKind::poisson && o.depth) refuse("depth", "is for the poisson surface");
  if (kind == SurfaceKind::colorfield) {
    if (!o.is_boundary.empty() || !o.normals.empty() || o.normal_h)
      refuse(o.normal_h ? "normal_h" : "is_boundary",
             "is not used by the colorfield surface (it marches over all particles)");
    if (o.min_component) refuse("min_component", "is not used by the colorfield surface");
  } else if (o.colorfield_h || o.iso) {
    refuse(o.iso ? "iso" : "colorfield_h", "is for the colorfield surface");
  }
}

CurveOptions curve_options(const ReconstructOptions& o) {
  CurveOptions c;
  c.rho = o.rho;
  c.field = o.curve_field.value_or(CurveField::apss);
  if (o.offset) c.offset = *o.offset;
  if (o.kernel) c.kernel_radius = *o.kernel;
  if (o.band) c.band_radius = *o.band;
  if (o.cell_size) c.cell_size = *o.cell_size;
  c.threads = o.threads;
  return c;
}

SurfaceOptions surface_options(const ReconstructOptions& o) {
  SurfaceOptions s;
  s.rho = o.rho;
  const SurfaceKind kind = o.surface.value_or(SurfaceKind::apss);
  s.method = kind == SurfaceKind::poisson ? SurfaceMethod::poisson
             : kind == SurfaceKind::imls  ? SurfaceMethod::imls
                                          : SurfaceMethod::apss;
  if (o.depth) s.depth = *o.depth;
  if (o.cell_size) s.cell_size = *o.cell_size / o.rho;
  if (o.kernel) s.kernel_radius = *o.kernel;
  if (o.band) s.band_radius = *o.band;
  if (o.offset) s.offset = *o.offset;
  if (o.min_component) s.min_component = *o.min_component;
  s.vertex_normals = o.vertex_normals;
  s.smoothing = o.smoothing;
  s.particle_vertices = o.particle_vertices;
  s.particle_pull = o.particle_pull;
  s.refine_rims = o.refine_rims;
  if (o.recheck_triangles) s.recheck_triangles = *o.recheck_triangles;
  s.threads = o.threads;
  return s;
}

ColorFieldOptions colorfield_options(const ReconstructOptions& o) {
  ColorFieldOptions c;
  c.rho = o.rho;
  if (o.colorfield_h) c.h = *o.colorfield_h;
  if (o.iso) c.iso = *o.iso;
  if (o.cell_size) c.cell_size = *o.cell_size / o.rho;
  c.threads = o.threads;
  c.vertex_normals = o.vertex_normals;
  c.smoothing = o.smoothing;
  return c;
}

// The mesh stages' own timings, as stages.
void add_mesh_stages(Reconstruction& r, const char* surface) {
  r.stages.push_back({surface, r.surface_stats.reconstruction_seconds});
  if (r.surface_stats.cleanup_seconds > 0.0) r.stages.push_back({"cleanup", r.surface_stats.cleanup_seconds});
  if (r.surface_stats.normal_seconds > 0.0)
    r.stages.push_back({"vertex normals", r.surface_stats.normal_seconds});
}

// reconstruct's own checks, before any stage: the dimension, rho, the options that do not apply, and
// Poisson without Open3D (before the detection and normals that it would then waste).
void check_frame(int dim, const ReconstructOptions& options) {
  if (dim != 2 && dim != 3) throw InputError(fmt::format("reconstruct: dim must be 2 or 3 (got {})", dim));
  if (!(options.rho > 0.0 && std::isfinite(options.rho)))
    throw InputError(fmt::format("reconstruct: rho must be a finite number > 0 (got {})", options.rho));
  refuse_what_does_not_apply(dim, options);
  if (dim == 3 && options.surface == SurfaceKind::poisson && !has_feature("open3d"))
    throw_not_built("open3d", "surface: Screened Poisson");
}

// The first stage that reads the positions: a problem with them is reported under its name, as when
// that stage is called alone.
std::string_view first_stage(int dim, const ReconstructOptions& options) {
  if (dim == 3 && options.surface == SurfaceKind::colorfield) return "colorfield";
  if (options.is_boundary.empty())
    return options.detector ? method_name(method_of(*options.detector)) : method_name(Method::hpr);
  if (options.normals.empty()) return "normals";
  return dim == 2 ? "curves" : "surface";
}

// The chain on positions checked once: no stage checks them again.
Reconstruction run_chain(const ValidatedPoints& points, const ReconstructOptions& options,
                         BoundaryFinder* finder, const surface::ImplicitContour& contour,
                         std::chrono::steady_clock::time_point start) {
  const int dim = points.dim();
  Reconstruction r;
  r.dim = dim;
  const SurfaceKind kind = options.surface.value_or(SurfaceKind::apss);
  if (dim == 3 && kind == SurfaceKind::colorfield) {
    r.mesh = colorfield_surface(points, colorfield_options(options), &r.surface_stats);
    add_mesh_stages(r, "colorfield");
  } else {
    std::span<const std::uint8_t> is_boundary = options.is_boundary;
    if (is_boundary.empty()) {
      const MethodOptions detector =
          options.detector.value_or(default_options(Method::hpr, options.rho, options.threads));
      BoundaryFinder own;
      r.detection = (finder ? *finder : own).run(points, detector);
      r.stages.push_back({"detect", r.detection->seconds});
      is_boundary = r.detection->is_boundary;
    }
    for (const std::uint8_t flag : is_boundary) r.boundary_count += flag != 0;
    std::span<const double> normals = options.normals;
    // apss and imls compute the colour field's normals themselves, only where their planes need them.
    const bool own_normals = normals.empty() && dim == 3 && !options.return_normals &&
                             (kind == SurfaceKind::apss || kind == SurfaceKind::imls);
    const NormalOptions colour_field{
        .rho = options.rho, .h = options.normal_h.value_or(0.0), .threads = options.threads};
    if (normals.empty() && !own_normals) {
      const auto t = std::chrono::steady_clock::now();
      r.normals = boundary_normals(points, is_boundary, colour_field);
      r.stages.push_back({"normals", seconds_since(t)});
      normals = r.normals;
    } else if (!own_normals) {
      r.normals.assign(normals.begin(), normals.end());
    }
    if (dim == 2) {
      const auto t = std::chrono::steady_clock::now();
      r.curves = reconstruct_curves(points, is_boundary, normals, curve_options(options));
      r.stages.push_back({"curves", seconds_since(t)});
    } else {
      r.mesh =
          surface::reconstruct_surface_with(points, is_boundary, normals, surface_options(options),
                                            &r.surface_stats, contour, own_normals ? &colour_field : nullptr);
      if (own_normals) r.stages.push_back({"normals", r.surface_stats.colour_field_seconds});
      add_mesh_stages(r, kind == SurfaceKind::poisson ? "poisson"
                         : kind == SurfaceKind::imls  ? "imls"
                                                      : "apss");
    }
  }
  if (dim == 3 && options.decimate) {
    r.mesh = decimate_mesh(r.mesh, {.max_error = *options.decimate}, &r.decimation);
    r.stages.push_back({"decimate", r.decimation.seconds});
  }
  if (!options.attributes.empty()) {
    r.interpolation = interpolate_attributes(
        r.mesh, points, options.attributes,
        {.rho = options.rho, .h = options.attribute_h.value_or(0.0), .threads = options.threads});
    r.stages.push_back({"attributes", r.interpolation.seconds});
  }
  r.seconds = seconds_since(start);
  return r;
}

}  // namespace

Reconstruction reconstruct(std::span<const double> coordinates, int dim, const ReconstructOptions& options,
                           BoundaryFinder* finder) {
  return reconstruct_with(coordinates, dim, options, finder, {});
}

Reconstruction reconstruct(const ValidatedPoints& points, const ReconstructOptions& options,
                           BoundaryFinder* finder) {
  const auto start = std::chrono::steady_clock::now();
  check_frame(points.dim(), options);
  return run_chain(points, options, finder, {}, start);
}

Reconstruction reconstruct_with(std::span<const double> coordinates, int dim,
                                const ReconstructOptions& options, BoundaryFinder* finder,
                                const surface::ImplicitContour& contour) {
  const auto start = std::chrono::steady_clock::now();
  check_frame(dim, options);
  return run_chain(check_points(coordinates, dim, first_stage(dim, options)), options, finder, contour,
                   start);
}

}  // namespace brink
