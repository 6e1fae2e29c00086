// The narrow-band surface: an implicit function of the oriented boundary particles (APSS or IMLS,
// the 3D twin of the 2D curves' fields) evaluated only at the grid vertices near them, and contoured
// by marching tetrahedra.
#pragma once

#include <algorithm>
#include <cstddef>
#include <functional>
#include <vector>

#include "brink/surface.hpp"
#include "spatial/grid.hpp"
#include "spatial/vec.hpp"
#include "surface/block_field.hpp"

namespace brink::surface {

struct ImplicitSettings {
  SurfaceMethod method = SurfaceMethod::apss;  // apss or imls
  double rho = 0.0;
  double h = 0.0;       // Gaussian width, cut at 3h (data units)
  double band = 0.0;    // the field is evaluated within this distance of a boundary particle
  double cell = 0.0;    // grid spacing
  double offset = 0.0;  // the surface lies this far outward of the fitted spheres
  int threads = 1;
  // BlockField::fill_blocks' bound on the field's slope for the coarse-to-fine skip; 0: no skip.
  double lipschitz = 1.0;
  std::size_t recheck_triangles = 0;  // SurfaceOptions::recheck_triangles
};

// The surface {f = 0} of the field of `points` (the oriented boundary particles) and `normals`
// (unit, outward), united with the envelope of the `sheets` particles (sheet_field.hpp) and the grown
// hulls of the `droplets` (each a list of its particles; droplets.hpp), over a grid
// whose vertices farther than `band` from every point get a sign instead of a value: inside when one
// of `particles` (all of them) lies within rho, outside otherwise. Closed and manifold by
// construction, facing out of the fluid; vertices in the particles' coordinates. Deterministic for
// any thread count. Also reports the vertices computed.
SurfaceMesh implicit_surface(const std::vector<Vec<3>>& points, const std::vector<Vec<3>>& normals,
                             const std::vector<Vec<3>>& sheets,
                             const std::vector<std::vector<Vec<3>>>& droplets,
                             const std::vector<Vec<3>>& particles, const ImplicitSettings& settings,
                             std::size_t* evaluated = nullptr);
// The same with the particles already in a grid (origin (0, 0, 0), cells of rho).
SurfaceMesh implicit_surface(const std::vector<Vec<3>>& points, const std::vector<Vec<3>>& normals,
                             const std::vector<Vec<3>>& sheets,
                             const std::vector<std::vector<Vec<3>>>& droplets, const SparseGrid<3>& particles,
                             const ImplicitSettings& settings, std::size_t* evaluated = nullptr);
// The same, the grid freed once the field is computed (the contour and the sliver removal do not read
// it): reconstruct's, whose grid was 53 MB of the 1.9M Enright frame's peak.
SurfaceMesh implicit_surface(const std::vector<Vec<3>>& points, const std::vector<Vec<3>>& normals,
                             const std::vector<Vec<3>>& sheets,
                             const std::vector<std::vector<Vec<3>>>& droplets, SparseGrid<3>&& particles,
                             const ImplicitSettings& settings, std::size_t* evaluated = nullptr);

// implicit_surface in its two parts, for a grid shared by MPI ranks (mpi/distributed_surface.hpp): the
// blocks it samples (sorted, unique), and its field on any sorted, unique list of blocks, each value
// as implicit_surface computes it wherever the inputs hold every point, sheet particle, droplet and
// particle within implicit_reach() of the blocks (in the same frame, in any order).
std::vector<CellCoord<3>> band_blocks(const std::vector<Vec<3>>& points, const std::vector<Vec<3>>& sheets,
                                      const std::vector<std::vector<Vec<3>>>& droplets,
                                      const ImplicitSettings& settings);
BlockField band_field(const std::vector<Vec<3>>& points, const std::vector<Vec<3>>& normals,
                      const std::vector<Vec<3>>& sheets, const std::vector<std::vector<Vec<3>>>& droplets,
                      const SparseGrid<3>& particles, const ImplicitSettings& settings,
                      std::vector<CellCoord<3>> blocks, std::size_t* evaluated = nullptr);
// The distance from a block beyond which no input changes its values: the fits' and the sheets'
// reach (3h or the band; the sheets' densities another 3h), the droplets' band and rho for the signs.
inline double implicit_reach(const ImplicitSettings& s) {
  return std::max(3.0 * s.h, s.band) + 3.0 * s.h + s.band + s.rho;
}

// Throws InputError where the contour left `openings` cubes out (contour_unrefined's): the grid's
// signs have gaps inside the fluid, where its particles lie farther apart than rho, so the mesh would
// be open. Never on a frame whose rho is at least the particle spacing.
void check_closed_contour(std::size_t openings, double rho);

// What may stand in for implicit_surface (its second form) inside reconstruct_surface.
using ImplicitContour = std::function<SurfaceMesh(
    const std::vector<Vec<3>>& points, const std::vector<Vec<3>>& normals, const std::vector<Vec<3>>& sheets,
    const std::vector<std::vector<Vec<3>>>& droplets, const SparseGrid<3>& particles,
    const ImplicitSettings& settings, std::size_t* evaluated)>;

}  // namespace brink::surface
