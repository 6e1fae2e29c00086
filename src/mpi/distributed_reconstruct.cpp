#include "mpi/distributed_reconstruct.hpp"

#include "mpi/collective.hpp"
#include "mpi/distributed_surface.hpp"
#include "reconstruct/reconstruct_with.hpp"

namespace brink::mpi {

void run_sharing_surfaces(MPI_Comm comm,
                          const std::function<void(const ReconstructCall&, const BandShare&)>& on_root,
                          int root) {
  agree(comm, [&] {
    if (rank_of(comm) != root) return serve_contours(comm, root);
    const SharedContour shared(comm, root);  // its end lets the other ranks go
    const surface::ImplicitContour contour = shared.contour();
    on_root(
        [&](std::span<const double> coordinates, int dim, const ReconstructOptions& options,
            BoundaryFinder* finder) { return reconstruct_with(coordinates, dim, options, finder, contour); },
        shared.last());
  });
}

}  // namespace brink::mpi
