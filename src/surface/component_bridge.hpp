// Joining mesh components that nearly touch: where the contour parts one body by less than the
// particles resolve (two sheets of a stretched film a hundredth of rho apart), the gap is an
// accident of the grid, and a user expects one surface per body.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "brink/surface.hpp"

namespace brink::surface {

struct BridgeStats {
  std::size_t bridges = 0;  // pairs of components joined
  std::size_t refused = 0;  // near pairs left apart: every bridge tried was too sharp or crossed the mesh
};

// On a closed, manifold, oriented mesh: wherever two components come within `gap` of each other (a
// vertex of one to the triangles round a vertex of the other), removes the triangles round the two
// vertices (or the one of them nearest the other side) and joins the two holes by a short tube,
// facing the same way as the surfaces, so that the two components become one (Euler characteristic
// chi1 + chi2 - 2: two balls give a ball). A tube is kept only where none of
// its triangles is sharper than `min_angle_degrees` and none crosses a triangle of the mesh (CGAL's
// exact predicates); each pair of components is joined at most once, so no handle is made. A
// tube's end vertices may be left unused. Sequential: the same mesh for any thread count.
BridgeStats bridge_touching_components(SurfaceMesh& mesh, double gap, double min_angle_degrees);
// The same with each triangle's component given (manifold_components' numbering, `count` of them;
// a number may have no triangle).
BridgeStats bridge_touching_components(SurfaceMesh& mesh, std::span<const std::uint32_t> component,
                                       std::size_t count, double gap, double min_angle_degrees);

}  // namespace brink::surface
