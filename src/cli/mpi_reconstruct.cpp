// brink reconstruct under mpirun, one frame: detection shared by the ranks, the frame gathered on
// rank 0, the band surface shared again (mpi/distributed_reconstruct.hpp).
#include <mpi.h>

#include <utility>

#include "brink/error.hpp"
#include "cli/mpi_cli.hpp"
#include "cli/mpi_read.hpp"
#include "mpi/collective.hpp"
#include "mpi/distributed.hpp"
#include "mpi/distributed_reconstruct.hpp"
#include "mpi/particle_records.hpp"

namespace brink::cli {

void reconstruct_distributed(
    const DistributedFrame& frame, const CommonArgs& common, Method method,
    const std::function<void(io::ParticleData& data, double rho, const SharedRun& run)>& on_root) {
  MPI_Comm comm = MPI_COMM_WORLD;
  double rho = 0.0;
  mpi::ReadShare share = read_distributed(comm, frame, common, rho);
  const int dim = share.layout.dim;
  const MethodOptions options = common.options(method, rho);
  const mpi::Travelling travelling{share.records, share.layout.bytes, [&] {
                                     std::vector<double>().swap(share.coordinates);
                                     std::vector<std::byte>().swap(share.records);
                                   }};
  mpi::ShareOutcome outcome;
  try {
    outcome = mpi::detect_owned(comm, share.coordinates, share.first, dim, options, travelling);
  } catch (const InputError& e) {
    throw InputError(frame.input + ": " + e.what());
  }
  mpi::InOrder all =
      mpi::gather_in_order(comm, outcome.owned, outcome.particle_count, dim, share.layout.bytes);
  outcome.owned = {};
  mpi::run_sharing_surfaces(comm, [&](const mpi::ReconstructCall& call) {
    io::ParticleData data = mpi::unpack_records(share.layout, std::move(all.coordinates), all.records);
    std::vector<std::byte>().swap(all.records);
    data.source = frame.input;
    const std::vector<std::uint8_t> flags = std::move(all.is_boundary);
    on_root(data, rho, [&](std::span<const double> coordinates, int d, ReconstructOptions o) {
      // The colour field marches over all particles: no flags, as serially.
      if (o.surface == SurfaceKind::colorfield) return call(coordinates, d, o, nullptr);
      o.is_boundary = flags;
      Reconstruction r = call(coordinates, d, o, nullptr);
      MethodResult detection;
      detection.method = method;
      detection.is_boundary = flags;
      detection.particle_count = outcome.particle_count;
      detection.boundary_count = outcome.boundary_count;
      detection.seconds = outcome.seconds;
      r.detection = std::move(detection);
      r.stages.insert(r.stages.begin(), StageTime{"detect", outcome.seconds});
      return r;
    });
  });
}

}  // namespace brink::cli
