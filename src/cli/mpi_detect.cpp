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
#include "mpi/frame_counter.hpp"
#include "mpi/particle_records.hpp"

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

constexpr int kSummaryTag = 1;  // a frame's summary line, to rank 0
constexpr int kDoneTag = 2;     // a rank takes no more frames

void send_line(const std::string& line, int tag) {
  MPI_Send(line.data(), static_cast<int>(line.size()), MPI_CHAR, 0, tag, MPI_COMM_WORLD);
}

// Receives one message from any rank; returns its tag.
int receive_line(std::string& line, bool wait) {
  MPI_Status status;
  int ready = 1;
  if (wait)
    MPI_Probe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
  else
    MPI_Iprobe(MPI_ANY_SOURCE, kSummaryTag, MPI_COMM_WORLD, &ready, &status);
  if (!ready) return 0;
  int length = 0;
  MPI_Get_count(&status, MPI_CHAR, &length);
  line.resize(static_cast<std::size_t>(length));
  MPI_Recv(line.data(), length, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return status.MPI_TAG;
}

// The .pvtu output: every rank with owned particles writes its piece (to a temporary) under the new
// generation's name, the pieces are renamed into place only once all were written, rank 0 renames the
// index over the earlier one last and only then removes the earlier pieces (cli/pvtu_output.hpp). A
// failure at any step removes the new pieces already in place, so an index never lists a missing piece.
void write_pieces(MPI_Comm comm, const DistributedFrame& frame, const mpi::RecordLayout& layout,
                  mpi::OwnedShare& owned) {
  const int me = mpi::rank_of(comm), size = mpi::size_of(comm);
  const std::filesystem::path folder = pvtu_piece(frame.output, me).parent_path();
  int made = 0;  // rank 0 created the folder
  unsigned generation = 0;
  mpi::agree(comm, [&] {
    if (me != 0) return;
    made = !std::filesystem::exists(folder);
    create_output_dir(folder);
    generation = next_piece_generation(frame.output);
  });
  MPI_Bcast(&generation, 1, MPI_UNSIGNED, 0, comm);
  const std::filesystem::path piece = pvtu_piece(frame.output, me, generation);
  const auto remove_folder = [&] {
    std::error_code ec;
    if (me == 0 && made) std::filesystem::remove(folder, ec);  // only when empty
  };
  const io::LabelColumn column{"boundary", owned.is_boundary};
  const std::span<const io::LabelColumn> labels(&column, 1);
  auto written = std::make_unique<io::OutputSet>();
  const int mine = owned.index.empty() ? 0 : 1;
  try {
    mpi::agree(comm, [&] {
      if (!mine) return;
      io::ParticleData data =
          mpi::unpack_records(layout, std::move(owned.coordinates), owned.records, &owned.index);
      std::vector<std::byte>().swap(owned.records);
      data.source = frame.input;
      io::WriteOptions write;
      write.compress = frame.write.compress;
      if (frame.write.boundary_only) write.keep = owned.is_boundary;
      written->write(piece, data, labels, write);
    });
  } catch (...) {
    written.reset();
    mpi::agree(comm, [] {});  // every rank's temporary is gone before rank 0 removes the folder
    remove_folder();
    throw;
  }
  std::vector<int> wrote(me == 0 ? size : 0);
  MPI_Gather(&mine, 1, MPI_INT, wrote.data(), 1, MPI_INT, 0, comm);
  bool in_place = false;
  try {
    mpi::agree(comm, [&] {
      written->commit();
      in_place = mine;
    });
    mpi::agree(comm, [&] {
      if (me != 0) return;
      // The arrays as every piece has them: the layout's attributes, input_index and boundary.
      const std::vector<std::uint64_t> no_index;
      const io::ParticleData empty = mpi::unpack_records(layout, {}, {}, &no_index);
      const io::LabelColumn none{"boundary", {}};
      std::vector<std::filesystem::path> pieces;
      for (int r = 0; r < size; ++r)
        if (wrote[r]) pieces.push_back(pvtu_piece(frame.output, r, generation));
      test_kill_point("pvtu-pieces-written");
      io::write_pvtu_index(frame.output, pieces,
                           io::piece_arrays(frame.output, empty, std::span<const io::LabelColumn>(&none, 1)));
      test_kill_point("pvtu-index-written");
      remove_stale_pieces(frame.output, pieces);
    });
  } catch (...) {
    std::error_code ec;
    if (in_place) std::filesystem::remove(piece, ec);
    written.reset();
    mpi::agree(comm, [] {});
    remove_folder();
    throw;
  }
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

void detect_distributed(const DistributedFrame& frame, const CommonArgs& common, Method method) {
  MPI_Comm comm = MPI_COMM_WORLD;
  const int me = mpi::rank_of(comm);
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

namespace {

// What a rank tells rank 0 about a frame it ran: a fixed head, then the summary line or the error.
struct FrameReport {
  std::uint64_t frame = 0;
  std::uint8_t failed = 0;
  std::uint8_t has_time = 0;
  double time = 0.0;
  std::uint64_t particles = 0, boundary = 0;
  double seconds = 0.0;
};

void send_report(const FrameReport& head, const std::string& text) {
  std::string message(sizeof head, '\0');
  std::memcpy(message.data(), &head, sizeof head);
  send_line(message + text, kSummaryTag);
}

FrameReport parse_report(const std::string& message, std::string& text) {
  FrameReport head;
  std::memcpy(&head, message.data(), sizeof head);
  text = message.substr(sizeof head);
  return head;
}

}  // namespace

FarmDone farm_batch(const std::vector<std::string>& labels,
                    const std::function<FarmedFrame(std::size_t)>& work, bool quiet, Batch& batch) {
  MPI_Comm comm = MPI_COMM_WORLD;
  const int me = mpi::rank_of(comm), size = mpi::size_of(comm);
  const bool keep_going = batch.keep_going();
  const std::uint64_t none = std::numeric_limits<std::uint64_t>::max();
  std::uint64_t failed = none;  // the frame this rank failed on (and stopped at)
  int kind = 0;                 // 1 bad input, 2 internal
  std::string message;
  std::unique_ptr<Progress> progress;
  FarmDone outcome;
  std::size_t finished_frames = 0;
  if (me == 0) {
    progress = std::make_unique<Progress>(labels.size());
    outcome.done.assign(labels.size(), 0);
    outcome.times.assign(labels.size(), std::nullopt);
  }
  // Rank 0's record of one frame, its own or another rank's.
  const auto record = [&](const FrameReport& head, const std::string& text) {
    ++finished_frames;
    progress->clear();
    if (head.failed) {
      batch.add_failed(labels[head.frame], text, head.seconds);
    } else {
      if (!quiet) fmt::print("{}\n", text);
      std::fflush(stdout);
      batch.add_done({head.particles, head.boundary}, head.seconds);
      outcome.done[head.frame] = 1;
      if (head.has_time) outcome.times[head.frame] = head.time;
    }
  };
  const auto handle = [&](const std::string& line) {
    std::string text;
    const FrameReport head = parse_report(line, text);
    record(head, text);
  };
  {
    mpi::FrameCounter counter(comm, labels.size());
    while (const auto f = counter.next()) {
      if (me == 0) {
        std::string line;
        while (receive_line(line, false) == kSummaryTag) handle(line);
        progress->update(finished_frames, labels[*f]);
      }
      const auto start = std::chrono::steady_clock::now();
      FrameReport head;
      head.frame = *f;
      std::string text;
      int frame_kind = 0;
      try {
        const FarmedFrame done = work(*f);
        text = done.summary;
        head.particles = done.tally.particles;
        head.boundary = done.tally.boundary;
        head.has_time = done.time.has_value();
        head.time = done.time.value_or(0.0);
      } catch (const InputError& e) {
        frame_kind = 1, text = e.what();
      } catch (const std::filesystem::filesystem_error& e) {
        frame_kind = 1, text = e.what();
      } catch (const std::bad_alloc&) {
        frame_kind = 1, text = labels[*f] + ": not enough memory for this input";
      } catch (const std::exception& e) {
        frame_kind = 2, text = e.what();
      }
      head.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (frame_kind == 2 || (frame_kind == 1 && !keep_going)) {
        failed = *f, kind = frame_kind, message = text;
        counter.stop();
        break;
      }
      head.failed = frame_kind != 0;
      if (me == 0)
        record(head, text);
      else
        send_report(head, text);
    }
    if (me != 0) {
      send_line("", kDoneTag);
    } else {
      for (int finished = 1; finished < size;) {
        std::string line;
        if (receive_line(line, true) == kDoneTag)
          ++finished;
        else
          handle(line);
      }
      progress->clear();
    }
  }  // the counter's window is freed here, on every rank
  // The lowest failing frame's error, on every rank.
  std::uint64_t first = failed;
  MPI_Allreduce(MPI_IN_PLACE, &first, 1, MPI_UINT64_T, MPI_MIN, comm);
  if (first == none) return outcome;
  int speaker = failed == first ? me : size;
  MPI_Allreduce(MPI_IN_PLACE, &speaker, 1, MPI_INT, MPI_MIN, comm);
  MPI_Bcast(&kind, 1, MPI_INT, speaker, comm);
  message = mpi::broadcast(comm, message, speaker);
  if (kind == 1) throw InputError(message);
  throw InternalError(message);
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
