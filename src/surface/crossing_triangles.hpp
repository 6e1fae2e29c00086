// Which triangles of a mesh cross another one they share no corner with: the pull's test that a
// thin part's two sides were not pulled through each other (particle_pull.cpp).
#pragma once

#include <cstdint>
#include <span>

#include "brink/surface.hpp"

namespace brink::surface {

// Sets crossing[k] to 1 where triangle tested[k] of the mesh crosses (CGAL's exact predicates,
// triangle_crossing.hpp) a triangle it shares no corner with; leaves the others as they are. The
// candidates are the triangles whose bounding spheres (about their boxes' centres) meet, from one
// grid of the triangles' centres, then whose boxes meet. Threads <= 0: all cores; the result does not
// depend on them.
void mark_crossing_triangles(const SurfaceMesh& mesh, std::span<const std::uint32_t> tested,
                             std::span<std::uint8_t> crossing, int threads);

}  // namespace brink::surface
