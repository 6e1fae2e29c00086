// Where the handle search (cycle_cut.hpp) needs to look: the vertices near a bend of the surface.
#pragma once

#include <cstdint>
#include <vector>

#include "surface/edit_mesh.hpp"

namespace brink::surface {

// Per vertex, 1 where the search may start: within perimeter / 2 pi (along the edges) of a vertex whose
// triangles' normals spread by more than `bend` radians. A loop shorter than the perimeter round a
// tube turns its normal a full turn on a radius under perimeter / 2 pi, and one round a perforation of
// a sheet runs within that of the hole's rim; the flat faces of a sheet, most of a large fluid frame,
// hold neither.
std::vector<std::uint8_t> near_bends(const EditMesh& mesh, double perimeter, double bend);

}  // namespace brink::surface
