// brink::reconstruct with the band surface's contouring done by another (reconstruct_surface_with):
// what an MPI run of one frame calls on its root (mpi/distributed_reconstruct.hpp). An empty
// `contour`: brink::reconstruct itself.
#pragma once

#include <span>

#include "brink/reconstruct.hpp"
#include "surface/implicit_surface.hpp"

namespace brink {

Reconstruction reconstruct_with(std::span<const double> coordinates, int dim,
                                const ReconstructOptions& options, BoundaryFinder* finder,
                                const surface::ImplicitContour& contour);

}  // namespace brink
