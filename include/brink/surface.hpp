// Surfaces from boundary particles (Sandim et al. 2016, Sec. 5): a closed triangle mesh of the fluid's
// free surface, reconstructed from the boundary particles and their outward normals, by default as the
// zero set of spheres fitted to them in a narrow band (APSS), or by Screened Poisson (Kazhdan & Hoppe
// 2013); and, for comparison, the usual SPH way of marching cubes through a colour field of all
// particles (the paper's Fig. 13 baseline).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "brink/normals.hpp"
#include "brink/points.hpp"

namespace brink {

// A triangle mesh in the particles' coordinates. Triangles list three vertex indices each, counter-
// clockwise seen from outside the fluid: the right-hand normal points out of the fluid (into a cavity
// for a cavity's surface), so the signed volume of a closed mesh is the volume it encloses.
// A per-vertex array a mesh carries to its writers (particle attributes interpolated onto the vertices,
// brink/mesh_attributes.hpp): `components` values per vertex, vertex-major. float32: written as 32-bit
// floats (the particles' attribute was float32), else as float64.
struct MeshAttribute {
  std::string name;
  int components = 1;
  bool float32 = false;
  std::vector<double> values;
};

struct SurfaceMesh {
  std::vector<double> vertices;          // x y z per vertex
  std::vector<std::uint32_t> triangles;  // 3 vertex indices per triangle
  // Empty, or x y z per vertex: unit outward vertex normals (SurfaceOptions::vertex_normals).
  std::vector<double> normals;
  std::vector<MeshAttribute> attributes;  // each with components values per vertex

  std::size_t vertex_count() const { return vertices.size() / 3; }
  std::size_t triangle_count() const { return triangles.size() / 3; }
};

// How reconstruct_surface() makes the surface from the oriented boundary particles.
enum class SurfaceMethod {
  // Screened Poisson (Kazhdan & Hoppe 2013, Open3D's implementation): one global solve over an octree.
  poisson,
  // Narrow band, algebraic point set surfaces (Guennebaud & Gross 2007): at each grid vertex within
  // band_radius of a boundary particle, the signed distance to the sphere fitted by Gaussian-weighted
  // least squares to the nearby boundary particles and their normals; the zero level set contoured
  // by marching tetrahedra. The 3D twin of the 2D curves' default field.
  apss,
  // The same band with implicit moving least squares (Kolluri 2005): the weighted mean of the
  // signed distances to the particles' tangent planes. Bulges convex parts by about h^2 / (4 R).
  imls,
};

struct SurfaceOptions {
  double rho = 0.0;  // required, > 0: the sampling radius of the detection (data length unit)

  SurfaceMethod method = SurfaceMethod::apss;

  // Screened Poisson's octree depth: the finest cells are 2^-depth of the cube around the boundary
  // particles (1.1 times their bounding box's largest side). 0 chooses the smallest depth whose
  // finest cell is at most `cell_size` * rho; otherwise 1 to 14.
  int depth = 0;
  // In units of rho, > 0: Poisson's finest cell when depth = 0; apss and imls: the grid spacing.
  double cell_size = 0.5;

  // apss, imls (data length unit): the Gaussian's width h in w = exp(-r^2 / h^2), cut at 3h (0:
  // rho / 2); the field is evaluated within band_radius of a boundary particle (0: rho; at least rho,
  // at most 3h), farther vertices count as fluid when a particle lies within rho of them; the surface
  // lies `offset` outward of the fitted spheres (0: through the boundary particles, as Poisson's;
  // |offset| below rho).
  double kernel_radius = 0.0;
  double band_radius = 0.0;
  double offset = 0.0;

  // Cleanup: a component of the mesh is dropped when fewer than this many boundary particles have it
  // as their nearest component (within rho). Screened Poisson can close off small shells where no
  // particle is; droplets of this many boundary particles or more are kept, and with apss and imls
  // every droplet (a cluster of at most 20 particles linked within 2 rho: wrapped in its grown convex
  // hull) and every boundary particle without a normal. 0 keeps everything.
  std::size_t min_component = 3;

  // apss, imls, in units of rho, 0 to 1: boundary particles farther than this from the contoured mesh
  // are inserted into it as vertices (the grid chamfers creases the particles sample; boundary
  // particles lie on the surface), each insertion undone where it would leave a triangle under 5.5
  // degrees, turn one by over 85 degrees or make triangles cross (surface/particle_insertion.hpp).
  // 0: off.
  double particle_vertices = 0.0;
  // apss, imls: the contoured mesh pulled onto the boundary particles (surface/particle_pull.hpp):
  // each particle's offset from its nearest point on the mesh spread over the vertices near that point
  // (Gaussian of 0.35 rho), 3 rounds, a vertex's move shortened where a triangle would turn by more
  // than 45 degrees or get sharper than 5; not the particles of sheets and droplets, whose envelopes
  // and hulls lie beyond them on purpose. Before particle_vertices.
  bool particle_pull = false;
  // apss, imls: where the grid's cell chamfers a rim that turns faster than it resolves (an ear thinner
  // than a cell) or the thin parts' envelope lies beyond the fit, the triangles there are split
  // (longest-edge bisection, no crack) and their vertices moved onto the fit's zero set, under the
  // pull's guards (surface/rim_refinement.hpp). Before particle_pull.
  bool refine_rims = false;
  // apss, imls: where the sliver removal's first (unchecked) collapses and flips pushed a film's two
  // sides through each other or folded the surface, the components there are done again with the
  // edits near those places checked against crossing (surface/sliver_removal.hpp), on contoured meshes
  // of up to this many triangles (on the 20M block's 10.8M it cost 16 % more CPU, for 6 -> 0 CGAL
  // pairs); 0: never.
  std::size_t recheck_triangles = 2'000'000;

  // Unit outward normals at the final vertices (SurfaceMesh::normals), computed after every cleanup:
  // apss and imls, the gradient of the band's field (by finite differences of 1e-3 kernel_radius) at
  // the vertex, the normal of the zero set the mesh was contoured from; where the vertex lies on no
  // fit (a sheet's envelope: |field| above a quarter cell) or the gradient disagrees with the
  // triangles, and for Poisson, the area-weighted normal of the triangles around it.
  bool vertex_normals = false;
  // Taubin smoothing iterations with a volume correction (brink/mesh_smoothing.hpp), 0 to 1000, after
  // the cleanup and before the vertex normals; 0: none.
  int smoothing = 0;

  int threads = 0;  // 0: OpenMP's default
};

// What reconstruct_surface() and colorfield_surface() did, for summaries and benchmarks.
struct SurfaceStats {
  int depth = 0;                       // the octree depth used (Poisson)
  std::size_t input_points = 0;        // oriented points handed to the reconstruction
  std::size_t sheet_points = 0;        // of those, in one-particle-thick sheets (apss, imls)
  std::size_t field_values = 0;        // grid vertices where the field was computed (apss, imls)
  std::size_t removed_components = 0;  // dropped by the cleanup
  std::size_t bridged_components = 0;  // joined to a component they nearly touched (apss, imls)
  std::size_t removed_triangles = 0;   // in those components, plus degenerate and doubled ones
  std::size_t split_vertices = 0;      // vertex copies made to repair non-manifold edges and vertices
  std::size_t inserted_vertices = 0;   // boundary particles made vertices (particle_vertices)
  std::size_t pulled_vertices = 0;     // vertices moved by particle_pull
  std::size_t refined_edges = 0;       // edges split by refine_rims
  // reconstruct() without given normals (ReconstructOptions::return_normals false), apss and imls:
  // the boundary particles whose colour-field normal the surface computed (the planes' normals need it
  // only where there is no plane or the interior does not decide its side, and the thin parts'
  // envelope), and the seconds that took.
  std::size_t colour_field_normals = 0;
  double colour_field_seconds = 0.0;
  // Screened Poisson, or the colour field, or for apss and imls everything they alone need: the
  // particles' grid, sheets, droplets, planes' normals, the band's field and the contouring.
  double reconstruction_seconds = 0.0;
  double cleanup_seconds = 0.0;
  std::size_t face_normal_vertices = 0;  // vertex normals taken from the triangles, not the field
  double normal_seconds = 0.0;           // the vertex normals
  // smoothing: the relative volume change of the Taubin steps alone and after the volume correction,
  // and the farthest a vertex moved (data length unit).
  double taubin_volume_change = 0.0;
  double smoothed_volume_change = 0.0;
  double smoothing_largest_move = 0.0;
};

// The free surface from the boundary particles (dim must be 3) and their normals (3 per particle, as
// boundary_normals() gives; only boundary particles with a non-zero normal are used), by
// options.method. apss, imls: the field of the oriented boundary particles at the grid vertices within
// band_radius of one, the others signed by whether a particle lies within rho, contoured by marching
// tetrahedra: closed and manifold by construction, the same to the bit for any thread count. Boundary
// particles in a sheet one particle thick (flat within rho, all their neighbours boundary particles,
// fluid on neither side or both; their normals lie in the sheet or vanish) are wrapped instead in an
// envelope of their own, at least two grid cells thick, united with the fitted surface, so a thin
// front comes out closed and without holes; a set made only of such sheets is accepted. poisson:
// Screened Poisson followed by a cleanup: degenerate and doubled triangles removed, non-manifold edges
// and vertices repaired by giving each sheet its own vertex copies; not trimmed by density (that opens
// holes). Then every method drops the components below min_component, and apss and imls join the
// components that come within 0.15 rho of each other by a short tube (component_bridge.hpp).
//
// Throws InputError for a dimension other than 3, bad coordinates (as boundary_normals()), flag or
// normal counts that do not match the particles, an option out of range, fewer than 8 oriented
// boundary particles, boundary particles that all lie on one plane or line, or every particle being
// a boundary particle (rho too small for the spacing: the particles do not sample a volume) unless
// they all lie in sheets (apss, imls). Throws
// InternalError naming the stage when Poisson's library fails.
SurfaceMesh reconstruct_surface(std::span<const double> coordinates, int dim,
                                std::span<const std::uint8_t> is_boundary, std::span<const double> normals,
                                const SurfaceOptions& options, SurfaceStats* stats = nullptr);

// The same for positions checked once by check_points() (brink/points.hpp): not checked again.
SurfaceMesh reconstruct_surface(const ValidatedPoints& points, std::span<const std::uint8_t> is_boundary,
                                std::span<const double> normals, const SurfaceOptions& options,
                                SurfaceStats* stats = nullptr);

// Colour-field marching (the usual SPH surface, over all particles): c(x) = sum_j W(x - x_j) / n0 with
// the cubic spline W of smoothing length h and n0 the rest number density (the 90th percentile of the
// particles' own sums), contoured at c = iso on a grid of spacing cell_size * rho by marching
// tetrahedra. Closed and manifold by construction.
struct ColorFieldOptions {
  double rho = 0.0;        // required, > 0 (data length unit)
  double h = 0.0;          // cubic-spline smoothing length (support 2h); 0: rho
  double iso = 0.5;        // level of the normalised colour field, in (0, 1)
  double cell_size = 0.5;  // grid spacing in units of rho, > 0
  int threads = 0;         // 0: OpenMP's default
  // Unit outward normals at the vertices: minus the colour field's gradient there (the triangles'
  // area-weighted normal where it vanishes or disagrees with them).
  bool vertex_normals = false;
  int smoothing = 0;  // as SurfaceOptions::smoothing
};

// Throws InputError for a dimension other than 3, bad coordinates, no particles or an option out of
// range.
SurfaceMesh colorfield_surface(std::span<const double> coordinates, int dim, const ColorFieldOptions& options,
                               SurfaceStats* stats = nullptr);

// The same for positions checked once by check_points() (brink/points.hpp): not checked again.
SurfaceMesh colorfield_surface(const ValidatedPoints& points, const ColorFieldOptions& options,
                               SurfaceStats* stats = nullptr);

// What a mesh is, checked on its half-edges.
struct MeshTopology {
  std::size_t vertices = 0;  // referenced by a triangle
  std::size_t triangles = 0;
  std::size_t edges = 0;
  std::size_t boundary_edges = 0;         // on one triangle only: a hole's rim
  std::size_t non_manifold_edges = 0;     // on three or more triangles
  std::size_t misoriented_edges = 0;      // two triangles running along it the same way
  std::size_t non_manifold_vertices = 0;  // whose triangles form two or more separate fans
  std::size_t degenerate_triangles = 0;   // a vertex index repeated
  std::size_t components = 0;             // connected through shared edges
  long long euler_characteristic = 0;     // V - E + F: 2 per sphere-like closed component
  double volume = 0.0;                    // signed enclosed volume (divergence theorem)
  double area = 0.0;
  // Triangle quality, over the triangles without a repeated vertex (0 and 0 for a mesh without any):
  double min_angle_degrees = 0.0;    // the smallest angle of any triangle
  double shortest_edge_ratio = 0.0;  // the shortest edge over the median edge
  // Three distinct vertices on one line (CGAL's exact test): no normal; CGAL's and Open3D's queries
  // (distances, rays, self-intersection) fail or misreport on them.
  std::size_t zero_area_triangles = 0;
  // Smallest angle under 1 degree: slivers, which Open3D's inexact test takes for intersections.
  std::size_t near_degenerate_triangles = 0;
  // Pairs of triangles that meet other than in their shared vertices or edge (CGAL's exact
  // self_intersections, zero-area triangles left out); -1: not checked (InspectOptions, or triangles
  // that do not form a polygon mesh CGAL can build: an edge on more than two triangles, a non-manifold
  // vertex).
  long long self_intersecting_pairs = -1;

  bool edge_manifold() const { return non_manifold_edges == 0; }
  // Watertight: every edge on exactly two triangles that run along it in opposite directions.
  bool closed() const {
    return boundary_edges == 0 && non_manifold_edges == 0 && misoriented_edges == 0 &&
           degenerate_triangles == 0;
  }
  bool manifold() const { return closed() && non_manifold_vertices == 0; }
  // What Open3D's is_watertight() and CGAL's checks accept: manifold, no zero-area triangle, no
  // self-intersection (checked and none found).
  bool watertight() const { return manifold() && zero_area_triangles == 0 && self_intersecting_pairs == 0; }
};

struct InspectOptions {
  // Run CGAL's exact self-intersection test (MeshTopology::self_intersecting_pairs). It takes longer
  // than the band surface itself (docs/performance.md, "Measured choices").
  bool self_intersections = true;
};

// The topology, volume, area and triangle quality of a mesh. Throws InputError when a triangle names
// a vertex that does not exist.
MeshTopology inspect_mesh(const SurfaceMesh& mesh, const InspectOptions& options = {});

}  // namespace brink
