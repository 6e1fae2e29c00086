// Contouring a BlockField by marching tetrahedra: each grid cube is cut into the six tetrahedra around
// its main diagonal (the Freudenthal triangulation, the same in every cube, so neighbouring cubes
// agree on their shared faces), and each tetrahedron crossed by the level gives one or two triangles.
// Unlike marching cubes there is no ambiguous case, so the mesh is closed and manifold wherever the
// level stays inside the sampled blocks.
#pragma once

#include "brink/surface.hpp"
#include "surface/block_field.hpp"

namespace brink::surface {

// The surface {value = level}, facing from values above the level to values below (a value equal to
// the level counts as below). Cubes with a NaN corner are left out. Vertices are shared between the triangles
// that meet on one edge of the triangulation; then the slivers that crossings close to a grid vertex
// make are collapsed and flipped away (sliver_removal.hpp). Deterministic for any thread count.
SurfaceMesh contour(const BlockField& field, double level, int threads);

}  // namespace brink::surface
