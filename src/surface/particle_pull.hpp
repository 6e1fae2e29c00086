// The contoured mesh pulled onto the boundary particles: they lie on the surface, but the band's fits
// round its creases off (the mesh passes inside them) and the thin parts' envelope lies beyond them.
// Each particle's offset from its nearest point on the mesh (its foot) is spread over the mesh's
// vertices near that foot (a Gaussian-weighted mean, Shepard's), and the vertices move by it; a few
// rounds, each from the feet the last one left.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "brink/surface.hpp"
#include "surface/pull_points.hpp"

namespace brink::surface {

// In the mesh's units (except the angles and the counts).
struct ParticlePullOptions {
  double width = 0.0;       // the Gaussian's width over the feet, cut at 3 widths (> 0)
  double reach = 0.0;       // surface particles farther than this from the mesh are not its own (> width / 3)
  double near_reach = 0.0;  // the same for the near ones (PullPoints)
  // A particle inside the mesh pulls it inward only as far as the median of the particles whose feet
  // lie within this of its own: one flagged particle below the surface (a detector's false positive,
  // up to 0.4 rho inside on the bunnies) would dent the mesh, where an envelope that lies beyond
  // every particle of a thin part moves in.
  double median_radius = 0.0;
  // ... unless it is one of the `surface` points (flagged) and no particle lies within this of it on
  // its outward side (the foot's normal; pull_points.hpp's exposed()): on the surface, wherever the
  // mesh lies (on the 114K bunny, the rims of the ears, where the fits leave the mesh up to 0.3 rho out).
  // 0: none. (The `near` ones keep the cut: with it lifted, Enright t = 1.5 had 1 more interior
  // particle outside the mesh and the dam break t = 0.6 3 more, for no gain on the bunnies.)
  double exposure_reach = 0.0;
  // The unflagged points (PullPoints' `near` and `inside`) within this of a vertex that lie inside the
  // mesh before the pull stay inside: a move that leaves one outside is dropped, as a crossing's is
  // (with --pull-to-particles, interior particles outside: Enright t = 1.5 54 -> 23, the dam break at
  // t = 0.4 5 -> 1). 0: none.
  double inside_reach = 0.0;
  int rounds = 3;
  // A vertex's move is halved (up to 8 times, then dropped) while a triangle on it would turn by more
  // than this from where it was before the pull, or get a smallest angle under min_angle_degrees (or
  // under its own, where it was sharper already).
  double max_turn_degrees = 45.0;
  double min_angle_degrees = 5.0;
  // ... or fold against a neighbour by more than this (the angle between their normals), where it
  // folded less before. 0: not tested.
  double max_fold_degrees = 0.0;
};

struct ParticlePullStats {
  std::size_t moved = 0;        // vertices moved, in any round
  double largest_move = 0.0;    // the farthest one vertex moved in all (mesh units)
  std::size_t held = 0;         // vertices whose move a guard shortened or dropped, in any round
  std::size_t kept_inside = 0;  // times an inside point would have been left outside, in any round
};

// On a closed, oriented mesh: pulls it onto the points, as above. Deterministic: the same
// mesh for any thread count (each vertex's sum runs over the feet in a fixed order). Topology and
// triangles stay; only vertex positions change.
ParticlePullStats pull_to_particles(SurfaceMesh& mesh, const PullPoints& points,
                                    const ParticlePullOptions& options, int threads);

// Moves each vertex of `moving` by its `move` (indexed by vertex), under the pull's guards: a
// vertex's move is halved (8 times, then dropped) while a triangle on it would turn by more than
// max_turn_degrees or get sharper than min_angle_degrees, and dropped where a triangle on it would
// cross another or a point of `inside` (x y z each) within inside_reach of a vertex, inside the mesh
// before, would be left outside. The other options are not read.
ParticlePullStats move_vertices(SurfaceMesh& mesh, const std::vector<std::uint32_t>& moving,
                                const std::vector<std::array<double, 3>>& move,
                                std::span<const double> inside, const ParticlePullOptions& options,
                                int threads);

// The pass as reconstruct_surface() runs it when options.particle_pull is set (sheet: the labels of
// sheets.hpp, or empty): width 0.35 rho, reach 0.6 rho, near ones within 0.5 rho of the mesh and
// 0.5 rho of no boundary particle, median radius 0.8 rho, exposure within rho, the unflagged particles
// within 0.6 rho of a vertex kept inside, 3 rounds.
ParticlePullStats pull_to_particles(SurfaceMesh& mesh, std::span<const double> coordinates,
                                    std::span<const std::uint8_t> is_boundary,
                                    std::span<const std::uint8_t> sheet,
                                    const std::vector<std::vector<std::uint32_t>>& droplets,
                                    const SurfaceOptions& options);

}  // namespace brink::surface
