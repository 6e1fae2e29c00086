// The paper's Sec. 5 as one call: detect (any method) -> outward normals -> a closed triangle mesh (3D)
// or closed curves (2D), or the colour-field baseline; with the options as one table of named
// parameters, from which the CLI's reconstruct flags and Python's keyword arguments are made.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "brink/curve.hpp"
#include "brink/decimate.hpp"
#include "brink/mesh_attributes.hpp"
#include "brink/method.hpp"
#include "brink/surface.hpp"

namespace brink {

// What the chain ends in. 3D: a mesh by apss, imls or poisson from the boundary particles, or by the
// colour field of all particles (no detection). 2D data always gives curves (CurveField chooses how).
enum class SurfaceKind { apss, imls, poisson, colorfield };

// Every length in the data's unit. An empty optional means "derive it" (the comment says from what);
// one that is set where it cannot apply (a 3D option on 2D data, a band option for Poisson) is refused.
struct ReconstructOptions {
  double rho = 0.0;  // required, > 0: the sampling radius

  // Detection: nullopt is HPR at default_options(Method::hpr, rho, threads). Skipped when
  // is_boundary is given (one flag per particle), and the normals when `normals` is (dim per particle).
  std::optional<MethodOptions> detector;
  std::span<const std::uint8_t> is_boundary;
  std::span<const double> normals;
  std::optional<double> normal_h;  // the normals' Gaussian length; nullopt: rho
  // Whether Reconstruction::normals holds every boundary particle's colour-field normal when they are
  // not given. False leaves it empty, and apss and imls then compute them only where their planes'
  // normals need them (SurfaceStats::colour_field_normals: 165 of the 113K bunny's 24,064 boundary
  // particles, 0.04 of its 0.59 CPU s); the mesh is the same. The CLI and
  // brink.reconstruct_surface do so.
  bool return_normals = true;

  std::optional<SurfaceKind> surface;     // 3D; nullopt: apss
  std::optional<CurveField> curve_field;  // 2D; nullopt: apss

  // Grid spacing (apss, imls, colorfield, curves; Poisson's finest cell when depth is derived):
  // nullopt: rho / 2 in 3D, rho / 4 in 2D.
  std::optional<double> cell_size;
  std::optional<int> depth;                      // poisson: 1-14; nullopt: from cell_size
  std::optional<std::size_t> recheck_triangles;  // apss, imls (SurfaceOptions); nullopt: its default
  // apss, imls, curves: the Gaussian's width h; nullopt: rho / 2 in 3D, rho in 2D.
  std::optional<double> kernel;
  // apss, imls, curves: where the field is computed; nullopt: rho in 3D, 2 rho in 2D.
  std::optional<double> band;
  // apss, imls, curves: the surface lies this far outward of the fitted one; nullopt: 0 in 3D (through
  // the boundary particles, as the paper), half the particle spacing (estimated) in 2D.
  std::optional<double> offset;
  std::optional<std::size_t> min_component;  // 3D: SurfaceOptions::min_component; nullopt: 3
  double particle_vertices = 0.0;  // apss, imls: SurfaceOptions::particle_vertices (units of rho); 0: off
  bool particle_pull = false;      // apss, imls: SurfaceOptions::particle_pull
  bool refine_rims = false;        // apss, imls: SurfaceOptions::refine_rims

  // colorfield: the cubic spline's smoothing length (nullopt: rho) and the level (nullopt: 0.5).
  std::optional<double> colorfield_h;
  std::optional<double> iso;

  // 3D meshes: outward vertex normals, Taubin smoothing iterations (SurfaceOptions), and particle
  // attributes interpolated onto the vertices with smoothing length attribute_h (nullopt: rho).
  bool vertex_normals = false;
  int smoothing = 0;
  std::vector<ParticleAttribute> attributes;
  std::optional<double> attribute_h;
  // 3D meshes: decimate_mesh() after the surface (and its smoothing and vertex normals), before the
  // attributes, with this max_error (data length unit: every point of the result within it of the
  // undecimated mesh); nullopt: no decimation.
  std::optional<double> decimate;

  int threads = 0;  // 0: OpenMP's default; no result depends on it
};

// What reconstruct() made. `stages` in order: "detect" (absent when is_boundary was given), "normals"
// (absent when given; for colorfield), then "surface" / "curves" / "colorfield", "cleanup" (3D),
// "vertex normals", "decimate", "attributes" when asked for.
struct Reconstruction {
  int dim = 3;
  std::optional<MethodResult> detection;  // when reconstruct() ran the detector
  std::vector<double> normals;            // dim per particle (empty for colorfield, or not returned)
  SurfaceMesh mesh;                       // 3D
  SurfaceStats surface_stats;             // 3D
  InterpolationStats interpolation;       // when attributes were interpolated
  DecimateStats decimation;               // when the mesh was decimated
  CurveSet curves;                        // 2D
  std::vector<StageTime> stages;
  std::size_t boundary_count = 0;  // boundary particles (0 for colorfield)
  double seconds = 0.0;            // the whole call
};

// Runs the chain on one frame (`coordinates`: dim values per particle, dim 2 or 3). Throws
// InputError as each stage does (find_boundary, boundary_normals, reconstruct_surface,
// reconstruct_curves, colorfield_surface, interpolate_attributes), and naming the option (by its
// parameter name below) when one is set that does not apply to the dimension or the surface. `finder`:
// one kept between the frames of a run (its buffers are reused), or nullptr.
Reconstruction reconstruct(std::span<const double> coordinates, int dim, const ReconstructOptions& options,
                           BoundaryFinder* finder = nullptr);

// The same for positions checked once by check_points() (brink/points.hpp): no stage checks them again.
// (The overload above checks them once, reporting a problem under the first stage's name, as that
// stage alone would.)
Reconstruction reconstruct(const ValidatedPoints& points, const ReconstructOptions& options,
                           BoundaryFinder* finder = nullptr);

// One named option of reconstruct(), for command lines (--flag) and Python keyword arguments (name).
struct ReconstructParameter {
  enum class Unit {
    none,    // a count, a flag, a word
    rho,     // given in units of rho, stored times rho
    length,  // given in the data's unit
  };
  std::string name;  // Python keyword, e.g. "cell_size"
  std::string flag;  // CLI long flag without dashes, e.g. "cell-size"
  ParameterInfo::Kind kind = ParameterInfo::Kind::number;
  std::vector<std::string> choices;  // Kind::choice
  Unit unit = Unit::none;
  std::string default_text;     // what an unset value means, for help texts and docstrings
  double min = 0.0, max = 0.0;  // inclusive, for numbers and integers (in the given unit)
  int dim = 0;                  // 2 or 3: only for that dimension; 0: both
  std::string help;
};

// The table, in the order the CLI's help lists it.
std::span<const ReconstructParameter> reconstruct_parameters();

// Sets one named option, converting from its unit (Unit::rho: times options.rho, which must be set
// first) and checking its range. Throws InputError for an unknown name (listing the names), a value
// of the wrong kind or out of range, naming the parameter.
void set_reconstruct_parameter(ReconstructOptions& options, std::string_view name,
                               const ParameterValue& value);

}  // namespace brink
