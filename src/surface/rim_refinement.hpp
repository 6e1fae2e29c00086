// Where the grid's cell is too coarse for the fitted surface (an ear's rim thinner than a cell, which
// turns by over 90 degrees within rho), the contoured triangles chamfer it, and the thin parts'
// envelope lies half a cell beyond its particles. There the triangles are split (each edge at its
// midpoint, longest-edge bisection: neighbours split the same edges, so no crack opens) and their
// vertices moved onto the fit's zero set, under the pull's guards (particle_pull.hpp's move_vertices).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "brink/surface.hpp"
#include "surface/oriented_points.hpp"

namespace brink::surface {

// Lengths in the data's unit.
struct RimRefinementOptions {
  double bend_degrees = 20.0;  // a triangle is split where a neighbour's normal turns by more,
  double curved_reach = 0.0;   // within this of a fit point whose cell's normals turn by 3/4 of that,
  double deviation = 0.0;      // and where the fit lies farther than this from a corner or a midpoint
  double largest_move = 0.0;   // moves onto the fit longer than this are not made,
  double smallest_move = 0.0;  // nor shorter than this
  double h = 0.0;              // the fit's Gaussian width; its zero set lies `offset` outward
  double offset = 0.0;
  double clearance = 0.0;     // vertices within this of a `clear` point are neither split nor moved
  double inside_reach = 0.0;  // points of `inside` within this of a vertex stay inside
  // The moves' guards (particle_pull.hpp's ParticlePullOptions).
  double max_turn_degrees = 90.0, max_fold_degrees = 150.0;
  int threads = 1;
};

struct RimRefinementStats {
  std::size_t bent_triangles = 0, split_edges = 0, moved_vertices = 0, held_vertices = 0;
};

// `points`, `normals`: the fit's oriented points (x y z each); `clear`: points whose envelope or hull
// the fit does not describe (sheets, droplets, lone particles); `inside`: the unflagged particles.
RimRefinementStats refine_rims(SurfaceMesh& mesh, std::span<const double> points,
                               std::span<const double> normals, std::span<const double> clear,
                               std::span<const double> inside, const RimRefinementOptions& options);

// The pass as reconstruct_surface() runs it (SurfaceOptions::refine_rims): the band's oriented points
// and fit width h, bends over 20 degrees, a deviation over 0.06 rho, moves of 0.1 to 1 grid cell, no
// vertex within 1.5 rho of a sheet, a droplet or a lone particle moved, the unflagged particles within
// 0.6 rho of a vertex kept inside.
RimRefinementStats refine_rims(SurfaceMesh& mesh, const OrientedPoints& oriented,
                               std::span<const double> coordinates, std::span<const std::uint8_t> is_boundary,
                               const SurfaceOptions& options, double h);

}  // namespace brink::surface
