// Implemented in src/registry/ (share.cpp).
// A rank's share of a frame: boundary flags for the particles a process owns, computed from those
// particles and a layer of ghosts around them, and equal bit for bit to what the whole frame gives
// them. This is what brink's MPI driver runs on each rank, and what an SPH solver with its own domain
// decomposition and halo calls inside its time loop (docs/scaling.md has the example). No MPI here.
//
// Why it is exact: HPR and the exact method look at particles through a grid of cells of edge 2 rho
// whose origin follows from the frame's lower corner. A share that is given that corner builds the
// same cells as the serial run, and every flag of a particle depends only on the cells within a fixed
// number of layers of its own cell (ghost_layer() derives that number from the method). When those
// cells are complete in the share, every sum, neighbour list and hull the flag depends on receives the
// same particles in the same order as in the serial run.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>

#include "brink/method.hpp"

namespace brink {

// The per-axis minimum of `coordinates` (dim values per particle; z = 0 in 2D; zeros when empty).
// The frame's lower corner is the minimum of this over every share (an MPI_Allreduce with MPI_MIN).
std::array<double, 3> lower_corner(std::span<const double> coordinates, int dim);

// How many ghosts a method needs around the particles a share owns.
struct GhostLayer {
  // Layers of grid cells around each owned particle's cell: every particle of the frame whose cell is
  // at most this many cells away on every axis must be in the share (owned or ghost).
  int cells = 0;
  // The edge of the method's grid cells, data length unit (2 rho for HPR and the exact method).
  double cell_edge = 0.0;
  // (cells + 1) * cell_edge: a halo chosen by distance instead of cells holds every cell above when it
  // takes every particle within this distance, on every axis, of an owned particle (or of the owning
  // subdomain's box). Add a hair (1%) for rounding at cell faces; choosing by ShareGrid cells is exact.
  double width = 0.0;
};

// The ghost layer the method `options` configures needs (derivation in docs/scaling.md):
//  - HPR, visibility radius v rho: a viewpoint that sees an owned particle gathers the particles
//    of a cell range that contains the particle's cell and spans at most floor(v) + 1 cells (2 v rho
//    of cells of edge 2 rho, plus one for rounding at a cell face): floor(v) + 1 layers, 5 at the
//    paper's v = 4. The cavity viewpoints that can see the particle come from cells at most
//    floor((v + 1) / 2) + 1 away, whose 3^D block (the 2 rho mean and the clearance test) reaches one
//    more: 4 at v = 4, inside the 5.
//  - exact: the Voronoi cell of a particle is clipped by the particles of the 3^D block around its
//    cell (every neighbour within 2 rho): 1 layer.
// Throws InputError for a method that has no share version yet (the kernel methods) and for options
// out of range.
GhostLayer ghost_layer(const MethodOptions& options);

// The grid of the method `options` configures, for a frame of dimension `dim` with lower corner
// `frame_lower`: which cell a position lies in, computed with the same arithmetic the method uses,
// so that a decomposition that picks owned particles and ghosts by cells is exact. Throws as
// ghost_layer(), and InputError for a dim other than 2 or 3 or a corner that is not finite.
class ShareGrid {
 public:
  ShareGrid(const MethodOptions& options, int dim, const std::array<double, 3>& frame_lower);

  int dim() const { return dim_; }
  const GhostLayer& ghost() const { return ghost_; }
  // The cell of a position (dim values; the z cell is 0 in 2D).
  std::array<std::int64_t, 3> cell_of(const double* position) const;

 private:
  int dim_ = 3;
  GhostLayer ghost_;
  std::array<double, 3> origin_{};
  int exponent_ = 0;
  double cell_ = 1.0;
};

// Runs the method `options` configures on a share: `coordinates` holds the owned particles first
// (owned_count of them), then the ghosts, interleaved, dim values per particle. `frame_lower` is the
// lower corner of the whole frame (lower_corner() reduced over every share). Returns flags for the
// owned particles only (is_boundary.size() == owned_count, particle_count and boundary_count count
// them), equal to the serial run's for those particles when the ghosts hold every particle of the
// ghost_layer() around them; viewpoint counts (HPR) are the share's own, ghosts' included.
// Throws as find_boundary(), InputError when owned_count exceeds the particle count, when a particle
// lies below frame_lower, and for methods that ghost_layer() refuses.
MethodResult find_boundary_share(std::span<const double> coordinates, std::size_t owned_count, int dim,
                                 const std::array<double, 3>& frame_lower, const MethodOptions& options);

// find_boundary_share() for the frames of a simulation: keeps the HPR detector's buffers between
// calls, like BoundaryFinder. Not safe to share between threads.
class ShareFinder {
 public:
  ShareFinder();
  ~ShareFinder();
  ShareFinder(ShareFinder&&) noexcept;
  ShareFinder& operator=(ShareFinder&&) noexcept;

  MethodResult run(std::span<const double> coordinates, std::size_t owned_count, int dim,
                   const std::array<double, 3>& frame_lower, const MethodOptions& options);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace brink
