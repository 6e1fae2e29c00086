// brink reconstruct of one frame over the ranks of a communicator: the root holds the gathered frame
// and runs brink::reconstruct's chain on it, with the band surface (apss, imls) shared by every rank
// (distributed_surface.hpp: each rank fills and contours its run of the band grid, the root joins the
// pieces); the other ranks serve it. The mesh equals the serial one vertex for vertex. Normals, sheets,
// droplets, the clean-up, smoothing and vertex normals run on the root, as do Poisson, the colour
// field and 2D curves.
#pragma once

#include <mpi.h>

#include <functional>
#include <span>

#include "brink/reconstruct.hpp"
#include "mpi/distributed_surface.hpp"

namespace brink::mpi {

// brink::reconstruct's signature, as run_sharing_surfaces hands it to the root.
using ReconstructCall = std::function<Reconstruction(
    std::span<const double> coordinates, int dim, const ReconstructOptions& options, BoundaryFinder* finder)>;

// Collective: runs on_root(call, share) on the root, where call is brink::reconstruct with the band
// surface shared by the ranks (any number of calls; `share`: how the last one was shared), while the
// other ranks serve them. What on_root throws,
// or a rank's share, is thrown on every rank together (collective.hpp's agree).
void run_sharing_surfaces(MPI_Comm comm,
                          const std::function<void(const ReconstructCall&, const BandShare&)>& on_root,
                          int root = 0);

}  // namespace brink::mpi
