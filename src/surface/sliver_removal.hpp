// Removing the slivers that marching tetrahedra makes where the surface passes close to a grid vertex
// (several crossings within a small fraction of a cell of one another: edges 1e-4 of the median,
// triangles with angles of hundredths of a degree, which Open3D's inexact tests take for
// self-intersections), and the zero-area triangles of a surface through grid vertices.
#pragma once

#include <cmath>
#include <cstddef>

#include "brink/surface.hpp"

namespace brink::surface {

struct SliverStats {
  std::size_t collapsed = 0;  // edges collapsed
  std::size_t flipped = 0;    // edges flipped
};

// In the mesh's units.
struct SliverOptions {
  double short_edge = 0.0;   // every edge shorter than this is collapsed where it can be
  double needle_edge = 0.0;  // and a needle's (an angle under 6 degrees) shortest edge up to this
  // A needle's collapse must leave both ends of the edge within this of the planes of the triangles
  // made.
  double max_offset = INFINITY;
};

// On a closed, manifold, oriented mesh: collapses the edges that `options` names where that keeps the
// topology (the link condition), turns no triangle over and (a needle's) moves the surface less than max_offset,
// the two vertices merged at one of them (else at the midpoint); then flips the edges whose two
// triangles get a larger smallest angle from it, where the flip keeps them facing the same way and
// nearly in one plane (a cap's longest edge); both again while either changes something. The mesh
// stays closed, manifold and oriented. Sequential, in an order fixed by the mesh alone: the same
// result for any thread count.
SliverStats remove_slivers(SurfaceMesh& mesh, const SliverOptions& options);

}  // namespace brink::surface
