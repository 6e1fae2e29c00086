// Free-surface curves of 2D particle fluids from their boundary particles and outward normals (Sandim
// et al. 2016, Sec. 5 and Figs. 9-10): an implicit function whose zero level set is the surface,
// contoured by marching squares into closed polylines, one per droplet or hole.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <span>
#include <vector>

#include "brink/points.hpp"

namespace brink {

// Which implicit function the curve is the zero level set of. Both are negative inside the fluid.
enum class CurveField {
  // Algebraic point set surface (Guennebaud & Gross 2007): at x, the signed distance to the circle
  // fitted by Gaussian-weighted least squares to the nearby boundary particles and their normals.
  // Local (linear in the number of boundary particles) and exact on circles; the default, as it came
  // closest to Zalesak's analytic disk (docs/surfaces_2d.md).
  apss,
  // Implicit moving least squares (Kolluri 2005; Shen et al. 2004): at x, the Gaussian-weighted mean
  // of the signed distances (x - q_i) . n_i to the tangent lines of the nearby boundary particles.
  // Local too, but the mean of tangent lines bulges convex parts outward by about h^2 / (4 R).
  imls,
  // The paper's choice: a thin-plate-spline radial basis function interpolating 0 at the boundary
  // particles and +-epsilon at points moved +-epsilon along the normals (Carr et al. 2001). A dense
  // solve of 3m + 3 unknowns for m boundary particles (cubic time, quadratic memory), so it is
  // limited to rbf_max_particles.
  rbf,
};

inline constexpr double kCurveAuto = std::numeric_limits<double>::quiet_NaN();

// Options of reconstruct_curves(). Every length is in the data's length unit; NaN means "derive it"
// as stated.
struct CurveOptions {
  // Sampling radius rho the boundary was found with. Required: finite and > 0.
  double rho = 0.0;

  CurveField field = CurveField::apss;

  // Distance from the boundary particles' centres to the curve, outward along their normals. A
  // particle stands for a cell of its fluid about one spacing wide, so the fluid ends about half a
  // spacing beyond the outermost centres. NaN: half of `spacing`. 0: the curve passes through the
  // centres (the paper's Fig. 10). May be negative (inward); |offset| must stay below rho.
  double offset = kCurveAuto;

  // Particle spacing s (the side of the square that one particle fills). NaN: estimated as
  // sqrt(2 x the mean area) of the Delaunay triangles between interior particles (see
  // estimate_spacing; CurveSet::spacing reports it). Only read when offset is NaN.
  double spacing = kCurveAuto;

  // apss, imls: the Gaussian's width h in w = exp(-r^2 / h^2), cut at 3h. NaN: rho. Larger smooths
  // the particles' jitter more and rounds corners more. The field is defined within min(3h,
  // band_radius) of a boundary particle.
  double kernel_radius = kCurveAuto;

  // rbf: the off-surface distance epsilon. NaN: rho / 2.
  double rbf_epsilon = kCurveAuto;
  std::size_t rbf_max_particles = 4000;

  // Edge of the marching-squares grid. NaN: rho / 4 (rho / 8 moved the Zalesak area by 0.02%). At
  // most rho.
  double cell_size = kCurveAuto;

  // The field is evaluated only at grid nodes within this distance of a boundary particle; farther
  // nodes count as fluid when an interior particle lies within rho of them, as empty space otherwise. NaN:
  // 2 rho. Must exceed |offset|.
  double band_radius = kCurveAuto;

  int threads = 0;  // 0: OpenMP's default. The result does not depend on it.
};

// One closed polyline: points[0] -> points[1] -> ... -> points.back() -> points[0] (the first point is
// not repeated). Oriented with the fluid on its left: counter-clockwise around a droplet, clockwise
// around a hole (a bubble, or the water enclosed by a droplet's ring).
struct Curve {
  std::vector<std::array<double, 2>> points;
  double signed_area = 0.0;  // shoelace area: > 0 for an outer boundary, < 0 for a hole
  bool is_hole() const { return signed_area < 0.0; }
};

struct CurveSet {
  std::vector<Curve> curves;  // in a fixed order (by their lowest grid edge), the same for any thread count

  // What the reconstruction used, after the defaults were filled in.
  double offset = 0.0;
  double spacing = 0.0;  // NaN when offset was given and spacing was not needed
  double cell_size = 0.0;
  std::size_t boundary_used = 0;    // boundary particles with a normal, the ones fitted
  std::size_t normals_missing = 0;  // boundary particles with a zero normal, left out of the fit
  std::size_t disks = 0;            // particles added back as disks (see reconstruct_curves)
  std::size_t open_dropped = 0;     // polylines that ran into a node without a value (not expected)
  std::size_t empty_dropped = 0;    // counter-clockwise curves around no particle: artefacts, dropped
  std::size_t nodes_evaluated = 0;  // grid nodes where the field was computed

  // Seconds per stage.
  double seconds_fit = 0.0;      // spacing estimate and (rbf) the dense solve
  double seconds_field = 0.0;    // field at the grid nodes
  double seconds_contour = 0.0;  // marching squares and joining the segments into loops

  // Area enclosed: the sum of signed areas (holes subtract).
  double area() const;
  // Points of all curves together (inline: the writers in src/io/ count them without calling into
  // src/curve/, a folder of the same layer).
  std::size_t point_count() const {
    std::size_t n = 0;
    for (const Curve& c : curves) n += c.points.size();
    return n;
  }
};

// Reconstructs the curves. `coordinates` holds every particle, x0 y0 x1 y1 ... (2D only);
// `is_boundary` one flag per particle (non-zero: boundary); `normals` the outward unit normal of each
// boundary particle, either 2 values per particle (as brink::boundary_normals returns them; entries of
// interior particles are ignored) or 2 values per boundary particle in input order. A zero normal
// (no direction defined) leaves that particle out of the fit. Non-unit normals are normalised.
//
// With offset > 0, a particle that the fitted field leaves outside the fluid (in a filament one
// particle thick, where no normal tells one side from the other) and a boundary particle without a
// normal (a lone droplet) are added back as disks of radius max(offset, cell_size) (a smaller disk could
// fall between the grid's nodes), so that every particle lies inside a curve.
//
// Throws InputError naming the problem for: bad sizes, NaN or infinite coordinates or normals (naming
// the particle), options out of range (naming the option), fewer than 3 boundary particles with a
// normal, every particle a boundary particle (rho too small for the sampling, no interior), boundary
// particles on one line, no interior triangle for the spacing estimate when offset is NaN, and for rbf
// more than rbf_max_particles boundary particles or a singular system.
CurveSet reconstruct_curves(std::span<const double> coordinates, std::span<const std::uint8_t> is_boundary,
                            std::span<const double> normals, const CurveOptions& options);

// The same for positions checked once by check_points() (brink/points.hpp): not checked again. Throws
// InputError, besides the above, for 3D points.
CurveSet reconstruct_curves(const ValidatedPoints& particles, std::span<const std::uint8_t> is_boundary,
                            std::span<const double> normals, const CurveOptions& options);

// The particle spacing that CurveOptions::spacing defaults to: sqrt(2 x the mean area) of the Delaunay
// triangles whose corners are interior particles and whose edges are at most 2 rho (a triangulation
// has about two triangles per point). Throws InputError when no triangle qualifies.
double estimate_spacing(std::span<const double> coordinates, std::span<const std::uint8_t> is_boundary,
                        double rho);
double estimate_spacing(const ValidatedPoints& particles, std::span<const std::uint8_t> is_boundary,
                        double rho);

// Area of the region inside exactly one of the two sets (each set's region is what its curves enclose,
// holes excluded), computed exactly with CGAL's Boolean operations on the polylines.
double symmetric_difference_area(const CurveSet& a, const CurveSet& b);

// Writers. Each writes to a temporary file beside `path` and renames it, so a failure leaves no partial
// file; InputError for a missing directory, InternalError for a failed write.
//  - legacy VTK: ASCII POLYDATA, POINTS (z = 0), one closed LINES cell per curve (its first point id
//    repeated at the end), CELL_DATA: SCALARS "area" (signed) and a FIELD array "hole" (0/1).
//  - VTP: the same as VTK XML PolyData (ASCII).
//  - SVG: the curves filled even-odd over the particles (grey; boundary particles red when
//    `is_boundary` is given), y up, scaled to `width_px`.
void write_curves_vtk(const CurveSet& curves, const std::filesystem::path& path);
void write_curves_vtp(const CurveSet& curves, const std::filesystem::path& path);
struct SvgOptions {
  std::span<const double> coordinates;        // particles to draw under the curves (may be empty)
  std::span<const std::uint8_t> is_boundary;  // empty, or one flag per particle
  double width_px = 800.0;
};
void write_curves_svg(const CurveSet& curves, const std::filesystem::path& path,
                      const SvgOptions& options = {});
// By extension: .vtk, .vtp or .svg; InputError for any other.
void write_curves(const CurveSet& curves, const std::filesystem::path& path, const SvgOptions& svg = {});

}  // namespace brink
