// Which particles pull the contoured mesh onto them (particle_pull.hpp), and which of them may pull it
// inward beyond their neighbours' median: a particle with nothing on its outward side is on the surface,
// wherever the mesh lies.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "spatial/grid.hpp"

namespace brink::surface {

// The particles that pull (x y z each): `surface`, the boundary particles outside sheets, their rims
// and droplets (an envelope or a hull that lies beyond its particles on purpose: a sheet one particle
// thick has no side to pull onto); `near`, the other particles with no boundary particle within
// `clearance`: where a detector leaves a patch of the surface unflagged, its particles there pull when
// they lie within near_reach of the mesh. `inside`: the other unflagged particles. The pull leaves both
// kinds inside the mesh where they were inside (ParticlePullOptions::inside_reach). `all`: every particle
// (not owned: the caller's coordinates), for exposed().
struct PullPoints {
  std::vector<double> surface, near, inside;
  std::span<const double> all;
};

// `clearance` in the coordinates' units; `threads` <= 0: all cores.
PullPoints pull_points(std::span<const double> coordinates, std::span<const std::uint8_t> is_boundary,
                       std::span<const std::uint8_t> sheet,
                       const std::vector<std::vector<std::uint32_t>>& droplets, double clearance,
                       int threads);

// Whether no particle of `grid` (positions relative to its origin, as `p`) lies within `reach` of p in
// the cone of half-angle 60 degrees about the unit vector `outward`, p itself aside. A detector's false
// positive 0.4 rho under the surface has the surface's particles above it; a surface particle in a
// hollow the mesh bridges has none (on a surface curved into a hollow of radius R, the neighbours at
// distance r rise by asin(r / 2R) over the tangent plane: they enter the cone only where R < r).
bool exposed(const SparseGrid<3>& grid, const Vec<3>& p, const Vec<3>& outward, double reach);

}  // namespace brink::surface
