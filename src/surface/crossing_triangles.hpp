// Which triangles of a mesh cross another: the pull's test that a thin part's two sides were not pulled
// through each other (particle_pull.cpp).
#pragma once

#include <cstdint>
#include <span>

#include "brink/surface.hpp"

namespace brink::surface {

// Sets crossing[k] to 1 where triangle tested[k] of the mesh crosses another (CGAL's exact predicates,
// triangles_cross() of triangle_crossing.hpp: other than in the corners they share, those sharing an
// edge aside); leaves the others as they are. Where `partner` is not empty (one per tested triangle),
// partner[k] is set to a triangle crossing tested[k], where one is found: the first in the grids'
// order, the same whichever others are tested. The candidates are the triangles whose bounding spheres
// (about their boxes' centres) meet, from grids of the triangles' centres, then whose boxes meet; each
// pair is tested once. Threads <= 0: all cores; the result does not depend on them.
void mark_crossing_triangles(const SurfaceMesh& mesh, std::span<const std::uint32_t> tested,
                             std::span<std::uint8_t> crossing, int threads,
                             std::span<std::uint32_t> partner = {});

}  // namespace brink::surface
