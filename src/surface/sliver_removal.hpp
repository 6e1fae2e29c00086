// Removing the slivers that marching tetrahedra makes where the surface passes close to a grid vertex
// (several crossings within a small fraction of a cell of one another: edges 1e-4 of the median,
// triangles with angles of hundredths of a degree, which Open3D's inexact tests take for
// self-intersections), and the zero-area triangles of a surface through grid vertices.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>

#include "brink/surface.hpp"

namespace brink::surface {

struct SliverStats {
  std::size_t collapsed = 0;  // edges collapsed
  std::size_t creased = 0;    // of them, needles across a crease (measured by distance, not planes)
  std::size_t flipped = 0;    // edges flipped
  std::size_t cut = 0;        // short cycles cut (cycle_cut.hpp)
  std::size_t widened = 0;    // necks' three-edge cycles widened instead of parted
  std::size_t deferred = 0;   // candidates left from their block's pass to the sequential one
  bool checked = false;       // started again with the edits near a crossing or fold checked (recheck)
};

// The lengths for a mesh contoured on a grid, in cells. Edges shorter than kContourShortEdge are
// collapsed: the crossings that the level makes near one grid vertex, which give slivers; and a
// needle's shortest edge up to kContourNeedleEdge where the surface moves by less than
// kContourMaxOffset. Collapsing every edge up to 0.2 cells took the bunny's smallest angle from 0.02
// to 5.2 degrees but moved the mesh off the particles more (a two-layer slab's corner particle ended
// outside, the ball's mean distance grew by 6%); 0.1 alone left angles of 4.3 degrees; needles
// without the offset bound put the slab's particle outside again, and a bound of 0.005 or 0.02 cells
// left angles of 0.6 and 2 degrees on the bunny.
constexpr double kContourShortEdge = 0.1, kContourNeedleEdge = 0.25, kContourMaxOffset = 0.04;
// A cycle of three edges round a tunnel or a neck is at most a few cells long (each edge lies within
// a cube or two): 4.5 cells, 2.25 rho at the default cell of rho / 2, a circle 0.7 rho across, which
// the particles do not resolve. The dam break and Enright's had cycles of up to 3.4 cells.
constexpr double kContourTunnelPerimeter = 4.5;
// The cubes the removal runs in parallel in: 32 cells.
constexpr double kContourBlock = 32.0;
// Where the unchecked edits made sheets cross or folded the surface, the edits within this many cells
// of the place are checked when the removal starts again (a collapse's star spans about a cell; the
// places found on Enright's film and the splash lay within a cell or two of the edit that made them),
// once (enough on every frame tried: a second look found nothing).
constexpr double kCheckedReach = 3.0;
// By default only on contoured meshes of up to this many triangles (SurfaceOptions::recheck_triangles
// sets it): on larger ones the look alone cost 2 CPU s and doing a body's component again 10 s of 67
// (the 20M block: 78 places in its one large body),
// and a start again of only the places' surroundings (splicing them into the mesh done) failed where
// the edits near them chain across any rim. The Enright 1.9M frame (2.6M triangles contoured) and the
// 20M block are over it.
constexpr std::size_t kMostRecheckedTriangles = 2'000'000;

// In the mesh's units.
struct SliverOptions {
  double short_edge = 0.0;   // every edge shorter than this is collapsed where it can be
  double needle_edge = 0.0;  // and a needle's (an angle under 6 degrees) shortest edge up to this
  // A needle's collapse must leave both ends of the edge within this of the planes of the triangles
  // made.
  double max_offset = INFINITY;
  // A cycle of three edges that bounds no triangle and is shorter than this, where it keeps an edge
  // to collapse from collapsing, is cut, and longer cycles up to 1.6 times this round a handle
  // (remove_slivers); 0: never.
  double tunnel_perimeter = 0.0;
  // The edits run in cubes of this side in parallel, each on the vertices in it, then the edits that
  // reach across cubes one after another; 0: all one after another. Either way the result depends
  // on the mesh and this side only, not on `threads`.
  double block = 0.0;
  int threads = 1;
  // Empty, or per vertex: 1 where another sheet is near (contour_unrefined's `close`): where the
  // collapses of short edges, which are not checked against crossing (they move the surface less than
  // a tenth of a cell, and a check costs tens of microseconds), can push one sheet through the other.
  std::span<const std::uint8_t> close_sheets{};
  // The recheck, on meshes of up to this many triangles (0: never) and only with a tunnel_perimeter
  // (its cell measures): after the collapses and flips that come before the cuts, where a triangle
  // near close_sheets that an edit moved crosses another such triangle, or two triangles round a
  // vertex cross (a fold), the components there start again as given, with every edit within
  // kCheckedReach cells of those places checked against crossing (and a sliver there kept from
  // turning over). Meshes without such places come out the same either way.
  std::size_t recheck_triangles = kMostRecheckedTriangles;
};

// On a closed, manifold, oriented mesh: collapses the edges that `options` names where that keeps the
// topology (the link condition), turns no triangle over and (a needle's) moves the surface less than
// max_offset, the two vertices merged at one of them (else at the midpoint; a needle across a crease
// also at the point nearest its star's planes, if every end stays within max_offset of the new
// triangles and no triangle crosses another); then flips the edges whose two triangles get a larger smallest
// angle from it, where the flip keeps them facing the same way and nearly in one plane (a cap's longest
// edge); both again while either changes something. Where the link condition refuses a collapse on a cycle
// shorter than tunnel_perimeter, the mesh is cut along it if that parts nothing (a tunnel closes, a handle
// parts; a neck's cycle is widened instead, so that a body keeps one surface). Then, in the components with 1
// to 16 handles (Euler characteristic 0 to -30), cycles of any length up to 1.6 times tunnel_perimeter that
// part nothing are searched for, from the vertices near a bend of the surface (handle_sources.hpp), and cut
// (cycle_cut.hpp), with every later edit checked against crossing the triangles nearby (the earlier
// ones where the recheck finds a crossing or a fold, starting again). The mesh stays
// closed, manifold and oriented. In cubes of `block` in parallel, then the rest in an order fixed by the
// mesh: the same result for any thread count.
SliverStats remove_slivers(SurfaceMesh& mesh, const SliverOptions& options);

// The same on Screened Poisson's mesh (its marching cubes makes slivers too), with the lengths that
// marching tetrahedra uses in units of the finest octree cell: `scale` times the points' bounding
// cube over 2^depth. Leaves a mesh that is not closed and manifold as it is.
SliverStats remove_octree_slivers(SurfaceMesh& mesh, std::span<const double> points, int depth, double scale);

}  // namespace brink::surface
