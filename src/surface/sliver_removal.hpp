// Removing the slivers that marching tetrahedra makes where the surface passes close to a grid vertex
// (several crossings within a small fraction of a cell of one another: edges 1e-4 of the median,
// triangles with angles of hundredths of a degree, which Open3D's inexact tests take for
// self-intersections), and the zero-area triangles of a surface through grid vertices.
#pragma once

#include <cstddef>

#include "brink/surface.hpp"

namespace brink::surface {

struct SliverStats {
  std::size_t collapsed = 0;  // edges collapsed
  std::size_t flipped = 0;    // edges flipped
};

// On a closed, manifold, oriented mesh: collapses every edge shorter than `short_edge` (in the mesh's
// units) that can go without changing the topology (the link condition) or turning a triangle over,
// its two vertices merged at its midpoint; then flips the edges whose two triangles get a larger
// smallest angle from it, where the flip keeps them facing the same way and nearly in one plane
// (a cap's longest edge). The mesh stays closed, manifold and oriented. Sequential, in an order fixed
// by the mesh alone: the same result for any thread count.
SliverStats remove_slivers(SurfaceMesh& mesh, double short_edge);

}  // namespace brink::surface
