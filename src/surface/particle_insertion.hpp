// Boundary particles as mesh vertices: where the contoured mesh misses a boundary particle (the grid
// chamfers a crease of the surface), the particle is inserted into the mesh as a vertex, so the mesh
// reaches the crease the particles sample.
#pragma once

#include <cstddef>
#include <span>

#include "brink/surface.hpp"

namespace brink::surface {

// In the mesh's units.
struct ParticleInsertionOptions {
  double distance = 0.0;           // particles farther than this from the mesh become vertices (> 0)
  double reach = 0.0;              // particles farther than this are not the mesh's (a dropped component)
  double min_angle_degrees = 5.5;  // no triangle of an insertion's region ends up sharper than this
  // nor turned by more than this from the triangle it replaces: on the 114K bunny 75 refused 90 of
  // 187 insertions, 85 refused 48 (ref -> mesh max 0.39 -> 0.33 rho), 95 refused 18 (no better).
  double max_turn_degrees = 85.0;
  int rounds = 3;  // passes over the particles still too far after the last one
};

struct ParticleInsertionStats {
  std::size_t candidates = 0;  // particles farther than `distance` before the first round
  std::size_t inserted = 0;    // made vertices
  std::size_t refused = 0;     // insertions undone by a guard (angle, turn, self-intersection)
  std::size_t flips = 0;       // edge flips around the inserted vertices
};

// On a closed, manifold, oriented mesh: each point of `points` (x y z each) farther than
// options.distance from the mesh and within options.reach is made a vertex: the nearest triangle (or
// the edge, where the nearest point lies near one) is split at the nearest point, the new vertex moved
// onto the point, and the edges around it flipped where that raises the smallest angle (Lawson). An
// insertion that leaves a triangle under min_angle_degrees, turns one by more than max_turn_degrees or
// makes two triangles cross (CGAL's exact predicates, against the triangles nearby) is undone. Farthest
// points first, sequential: the same mesh for any thread count (threads only share the distances). The
// mesh stays closed, manifold and oriented; new vertices are appended.
ParticleInsertionStats insert_particle_vertices(SurfaceMesh& mesh, std::span<const double> points,
                                                const ParticleInsertionOptions& options, int threads);

// The pass as reconstruct_surface() runs it: options.particle_vertices (in rho; 0: nothing runs) as
// the distance, rho as the reach. Returns the vertices inserted.
std::size_t insert_particle_vertices(SurfaceMesh& mesh, std::span<const double> points,
                                     const SurfaceOptions& options);

}  // namespace brink::surface
