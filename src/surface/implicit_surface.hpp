// The narrow-band surface: an implicit function of the oriented boundary particles (APSS or IMLS,
// the 3D twin of the 2D curves' fields) evaluated only at the grid vertices near them, and contoured
// by marching tetrahedra.
#pragma once

#include <vector>

#include "brink/surface.hpp"
#include "spatial/grid.hpp"
#include "spatial/vec.hpp"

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

}  // namespace brink::surface
