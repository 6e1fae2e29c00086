// brink detect under mpirun: one frame shared by every rank (read by each rank where the format
// allows, written as one piece per rank for a .pvtu), or many frames handed out to them.
#include <fmt/format.h>
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>

#include "brink/error.hpp"
#include "brink/io.hpp"
#include "brink/sampling.hpp"
#include "cli/frame_outputs.hpp"
#include "cli/mpi_cli.hpp"
#include "cli/mpi_read.hpp"
#include "cli/paths.hpp"
#include "cli/progress.hpp"
#include "io/partial_read.hpp"
#include "mpi/collective.hpp"
#include "mpi/distributed.hpp"
#include "mpi/distributed_read.hpp"
#include "mpi/frame_farm.hpp"
#include "mpi/particle_records.hpp"
#include "mpi/piece_commit.hpp"

namespace brink::cli {
namespace {

// 27311 -> "27,311".
std::string grouped(std::uint64_t n) {
  std::string digits = std::to_string(n), out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

// How the frame was shared: the rank with the most particles (owned + ghosts) speaks for the load.
std::string sharing(const std::vector<mpi::ShareStats>& ranks) {
  const auto busiest = std::max_element(ranks.begin(), ranks.end(), [](const auto& a, const auto& b) {
    return a.owned + a.ghosts < b.owned + b.ghosts;
  });
  return fmt::format("{} ranks, busiest {} owned + {} ghosts", ranks.size(), grouped(busiest->owned),
                     grouped(busiest->ghosts));
}

// The .pvtu output: every rank with owned particles writes its piece under the new generation's name
// (cli/pvtu_output.hpp), committed over the ranks by mpi::commit_pieces: no index lists a missing piece.
void write_pieces(MPI_Comm comm, const DistributedFrame& frame, const mpi::RecordLayout& layout,
                  mpi::OwnedShare& owned) {
  const int me = mpi::rank_of(comm);
  const std::filesystem::path folder = pvtu_piece(frame.output, me).parent_path();
  bool made = false;  // rank 0 created the folder
  std::filesystem::path piece;
  bool in_place = false;
  const io::LabelColumn column{"boundary", owned.is_boundary};
  auto written = std::make_unique<io::OutputSet>();
  mpi::PieceSteps steps;
  steps.prepare = [&] {
    made = !std::filesystem::exists(folder);
    create_output_dir(folder);
    return next_piece_generation(frame.output);
  };
  steps.write = [&](unsigned generation) {
    piece = pvtu_piece(frame.output, me, generation);
    if (owned.index.empty()) return false;
    io::ParticleData data =
        mpi::unpack_records(layout, std::move(owned.coordinates), owned.records, &owned.index);
    std::vector<std::byte>().swap(owned.records);
    data.source = frame.input;
    io::WriteOptions write;
    write.compress = frame.write.compress;
    if (frame.write.boundary_only) write.keep = owned.is_boundary;
    written->write(piece, data, std::span<const io::LabelColumn>(&column, 1), write);
    return true;
  };
  steps.commit = [&] {
    written->commit();
    in_place = true;
  };
  steps.index = [&](const std::vector<int>& ranks, unsigned generation) {
    // The arrays as every piece has them: the layout's attributes, input_index and boundary.
    const std::vector<std::uint64_t> no_index;
    const io::ParticleData empty = mpi::unpack_records(layout, {}, {}, &no_index);
    const io::LabelColumn none{"boundary", {}};
    std::vector<std::filesystem::path> pieces;
    for (const int r : ranks) pieces.push_back(pvtu_piece(frame.output, r, generation));
    test_kill_point("pvtu-pieces-written");
    io::write_pvtu_index(frame.output, pieces,
                         io::piece_arrays(frame.output, empty, std::span<const io::LabelColumn>(&none, 1)));
    test_kill_point("pvtu-index-written");
    remove_stale_pieces(frame.output, pieces);
  };
  steps.discard = [&] {
    std::error_code ec;
    if (in_place) std::filesystem::remove(piece, ec);
    written.reset();  // a piece not yet committed: its temporary
  };
  steps.undo_prepare = [&] {
    std::error_code ec;
    if (made) std::filesystem::remove(folder, ec);  // only when empty
  };
  mpi::commit_pieces(comm, steps);
}

}  // namespace

// Each rank reads its share where the format allows; --rho auto needs every particle on one rank.
mpi::ReadShare read_distributed(MPI_Comm comm, const DistributedFrame& frame, const CommonArgs& common,
                                double& rho) {
  rho = common.rho;
  mpi::ReadShare share = mpi::read_shared(comm, frame.input, common.read_options(),
                                          frame.read_per_rank && !common.rho_auto(), [&] {
                                            io::ParticleData data = read_input(frame.input, common);
                                            rho = common.rho_for(data, frame.input);
                                            return data;
                                          });
  MPI_Bcast(&rho, 1, MPI_DOUBLE, 0, comm);
  if (frame.time) share.layout.time = frame.time;
  const int dim = share.layout.dim;
  mpi::agree(comm, [&] {
    // read_input's check, over the whole frame: one particle is no plane (sampling::constant_axis),
    // so a 1-vertex file runs as it does serially.
    if (!share.per_rank || dim != 3 || share.total < 2) return;
    for (int axis = 0; axis < 3; ++axis)
      if (share.lower[axis] == share.upper[axis])
        throw InputError(frame.input + ": " + planar_message(axis, share.lower[axis], kPlanarRemedy));
  });
  return share;
}

DetectedShare read_and_detect(MPI_Comm comm, const DistributedFrame& frame, const CommonArgs& common,
                              Method method) {
  DetectedShare d;
  d.share = read_distributed(comm, frame, common, d.rho);
  mpi::ReadShare& share = d.share;
  const mpi::Travelling travelling{share.records, share.layout.bytes, [&] {
                                     std::vector<double>().swap(share.coordinates);
                                     std::vector<std::byte>().swap(share.records);
                                   }};
  try {
    d.outcome = mpi::detect_owned(comm, share.coordinates, share.first, share.layout.dim,
                                  common.options(method, d.rho), travelling);
  } catch (const InputError& e) {
    throw InputError(frame.input + ": " + e.what());
  }
  return d;
}

void detect_distributed(const DistributedFrame& frame, const CommonArgs& common, Method method) {
  MPI_Comm comm = MPI_COMM_WORLD;
  const int me = mpi::rank_of(comm);
  DetectedShare detected = read_and_detect(comm, frame, common, method);
  const mpi::ReadShare& share = detected.share;
  mpi::ShareOutcome& outcome = detected.outcome;
  const double rho = detected.rho;
  const int dim = share.layout.dim;
  if (is_pvtu(frame.output)) {
    write_pieces(comm, frame, share.layout, outcome.owned);
  } else {
    mpi::InOrder all =
        mpi::gather_in_order(comm, outcome.owned, outcome.particle_count, dim, share.layout.bytes);
    outcome.owned = {};
    mpi::agree(comm, [&] {
      if (me != 0) return;
      io::ParticleData data = mpi::unpack_records(share.layout, std::move(all.coordinates), all.records);
      std::vector<std::byte>().swap(all.records);
      data.source = frame.input;
      write_frame_outputs(frame.input, frame.output, data, all.is_boundary, rho, frame.write);
    });
  }
  // The slowest rank's reading (with the root's scatter), wall and CPU.
  double read[2] = {share.read_seconds, share.read_cpu_seconds};
  MPI_Allreduce(MPI_IN_PLACE, read, 2, MPI_DOUBLE, MPI_MAX, comm);
  if (me == 0 && !frame.quiet) {
    fmt::print("{}: {} particles, {} boundary, {:.3f} s; {}; read {} in {:.3f} s ({:.3f} s CPU)\n",
               frame.input, outcome.particle_count, outcome.boundary_count, outcome.seconds,
               sharing(outcome.ranks), share.per_rank ? "by each rank" : "on rank 0", read[0], read[1]);
    std::fflush(stdout);
  }
  if (me == 0) warn_boundary_fraction(frame.input, outcome.boundary_count, outcome.particle_count, rho);
}

FarmDone farm_batch(const std::vector<std::string>& labels,
                    const std::function<FarmedFrame(std::size_t)>& work, bool quiet, Batch& batch) {
  const bool root = mpi::rank_of(MPI_COMM_WORLD) == 0;
  std::unique_ptr<Progress> progress;
  FarmDone outcome;
  std::size_t finished_frames = 0;
  if (root) {
    progress = std::make_unique<Progress>(labels.size());
    outcome.done.assign(labels.size(), 0);
    outcome.times.assign(labels.size(), std::nullopt);
  }
  mpi::FarmCalls calls;
  calls.work = [&](std::size_t f) {
    const FarmedFrame done = work(f);
    mpi::FarmReport report;
    report.text = done.summary;
    report.particles = done.tally.particles;
    report.boundary = done.tally.boundary;
    report.time = done.time;
    return report;
  };
  calls.record = [&](std::size_t f, const mpi::FarmReport& r) {  // rank 0's record of one frame
    ++finished_frames;
    progress->clear();
    if (r.failed) {
      batch.add_failed(labels[f], r.text, r.seconds);
      return;
    }
    if (!quiet) fmt::print("{}\n", r.text);
    std::fflush(stdout);
    batch.add_done({r.particles, r.boundary}, r.seconds);
    outcome.done[f] = 1;
    outcome.times[f] = r.time;
  };
  calls.before = [&](std::size_t f) { progress->update(finished_frames, labels[f]); };
  calls.out_of_memory = [&](std::size_t f) { return labels[f] + ": not enough memory for this input"; };
  try {
    mpi::farm(MPI_COMM_WORLD, labels.size(), batch.keep_going(), calls);
  } catch (...) {
    if (progress) progress->clear();
    throw;
  }
  if (progress) progress->clear();
  return outcome;
}

void farm_frames(const std::vector<std::string>& labels, const std::function<std::string(std::size_t)>& work,
                 bool quiet) {
  Batch batch(labels.size(), false);
  farm_batch(
      labels,
      [&](std::size_t f) {
        return FarmedFrame{work(f), {}, std::nullopt};
      },
      quiet, batch);
}

}  // namespace brink::cli
