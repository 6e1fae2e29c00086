// brink reconstruct under mpirun, one frame: detection shared by the ranks, the frame gathered on
// rank 0, the band surface shared again (mpi/distributed_reconstruct.hpp).
#include <fmt/format.h>
#include <mpi.h>

#include <algorithm>
#include <utility>

#include "brink/error.hpp"
#include "cli/mpi_cli.hpp"
#include "cli/mpi_read.hpp"
#include "mpi/collective.hpp"
#include "mpi/distributed.hpp"
#include "mpi/distributed_reconstruct.hpp"
#include "mpi/particle_records.hpp"

namespace brink::cli {
namespace {

// "band over 2 ranks: busiest 1,204 blocks, 3.1 s CPU (the least 2.9 s)".
std::string band_note(const mpi::BandShare& band) {
  if (band.blocks.empty()) return "";
  const auto most = std::max_element(band.cpu_seconds.begin(), band.cpu_seconds.end());
  const auto least = std::min_element(band.cpu_seconds.begin(), band.cpu_seconds.end());
  return fmt::format("band over {} ranks: busiest {} blocks, {:.3f} s CPU (the least {:.3f} s)",
                     band.blocks.size(),
                     band.blocks[static_cast<std::size_t>(most - band.cpu_seconds.begin())], *most, *least);
}

}  // namespace

void reconstruct_distributed(
    const DistributedFrame& frame, const CommonArgs& common, Method method, bool share_detection,
    const std::function<void(io::ParticleData& data, double rho, const SharedRun& run,
                             const SharingNote& sharing)>& on_root) {
  MPI_Comm comm = MPI_COMM_WORLD;
  if (!share_detection) {  // rank 0 reads and detects as serially; the band surface is still shared
    return mpi::run_sharing_surfaces(comm, [&](const mpi::ReconstructCall& call, const mpi::BandShare& band) {
      io::ParticleData data = read_input(frame.input, common);
      const double rho = common.rho_for(data, frame.input);
      on_root(
          data, rho,
          [&](std::span<const double> coordinates, int d, const ReconstructOptions& o) {
            return call(coordinates, d, o, nullptr);
          },
          [&] { return band_note(band); });
    });
  }
  DetectedShare detected = read_and_detect(comm, frame, common, method);
  const mpi::ReadShare& share = detected.share;
  mpi::ShareOutcome& outcome = detected.outcome;
  const double rho = detected.rho;
  const int dim = share.layout.dim;
  mpi::InOrder all =
      mpi::gather_in_order(comm, outcome.owned, outcome.particle_count, dim, share.layout.bytes);
  outcome.owned = {};
  mpi::run_sharing_surfaces(comm, [&](const mpi::ReconstructCall& call, const mpi::BandShare& band) {
    io::ParticleData data = mpi::unpack_records(share.layout, std::move(all.coordinates), all.records);
    std::vector<std::byte>().swap(all.records);
    data.source = frame.input;
    const std::vector<std::uint8_t> flags = std::move(all.is_boundary);
    on_root(
        data, rho,
        [&](std::span<const double> coordinates, int d, ReconstructOptions o) {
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
        },
        [&] { return band_note(band); });
  });
}

}  // namespace brink::cli
