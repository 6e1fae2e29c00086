// brink under mpirun: the MPI session of the process, one distributed frame, and frame farms. Built
// from mpi_session.cpp, mpi_detect.cpp and mpi_reconstruct.cpp with BRINK_WITH_MPI, from mpi_off.cpp without
// (one rank, and mpirun -np P > 1 refused).
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "brink/io.hpp"
#include "brink/method.hpp"
#include "brink/reconstruct.hpp"
#include "cli/batch.hpp"
#include "cli/common_options.hpp"
#include "cli/frame_outputs.hpp"

namespace brink::cli {

// Starts MPI when the process was launched by mpirun/mpiexec (and brink was built with MPI), and ends
// it in finish(). Under MPI, error messages wait for finish(), which prints one for all ranks.
class MpiSession {
 public:
  MpiSession(int& argc, char**& argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  // Collective: the exit code every rank returns (the highest), after one message is printed.
  int finish(int exit_code);
};

// Prints an error message to stderr now, or under MPI keeps it for MpiSession::finish().
void print_error(const std::string& message);

// The rank of this process and the number of ranks (0 and 1 without MPI).
int mpi_rank();
int mpi_ranks();

// One frame shared by every rank: each rank reads its share of a binary PLY, a PySPH HDF5 file or a
// .pvtu (any other input, or --rho auto, is read by rank 0 and scattered in equal runs, every
// attribute with it), the ranks bisect the frame's cells, exchange ghosts and detect their shares.
// A .pvtu output is written as one piece per rank under an index rank 0 writes (frame_outputs.hpp:
// OUT/OUT_<rank>.vtu); any other output is gathered on rank 0 in input order and written as one
// file. Either way atomically: no index unless every piece was written, no piece left after a
// failure. Rank 0 prints the summary with how the frame was shared. Collective; throws on every rank
// together.
struct DistributedFrame {
  std::string input;
  std::filesystem::path output;
  std::optional<double> time;  // --times or the collection's, over the file's own
  FrameOutputOptions write;
  bool quiet = false;
  bool read_per_rank = true;  // --mpi-read ranks
};
void detect_distributed(const DistributedFrame& frame, const CommonArgs& common, Method method);

// One frame of reconstruct shared by every rank: read as detect_distributed reads it, detected by the
// ranks, gathered on rank 0 in input order, where on_root(data, rho, run) makes the surface: run is
// brink::reconstruct on that frame with the flags the ranks found (its "detect" stage) and the band
// surface shared by the ranks (mpi/distributed_reconstruct.hpp). Without share_detection (a method
// without a share version, the colour field) rank 0 reads the frame and run detects as serially.
// Collective; throws on every rank together.
using SharedRun =
    std::function<Reconstruction(std::span<const double> coordinates, int dim, ReconstructOptions options)>;
// `sharing()` says how the band surface was shared, once run has returned ("" when it was not).
using SharingNote = std::function<std::string()>;
void reconstruct_distributed(
    const DistributedFrame& frame, const CommonArgs& common, Method method, bool share_detection,
    const std::function<void(io::ParticleData& data, double rho, const SharedRun& run,
                             const SharingNote& sharing)>& on_root);

// One farmed frame's outcome on the rank that ran it.
struct FarmedFrame {
  std::string summary;
  FrameTally tally;
  std::optional<double> time;  // the frame's, for the .pvd
};

// Frames handed to the ranks as they become free (a shared counter on rank 0): work(f) runs frame f
// on the rank that took it; rank 0 prints the summary lines (unless quiet) under one progress bar and
// records every outcome in `batch` (rank 0's; the other ranks' is unused). Without keep_going a frame
// that fails stops the handing out and every rank throws the error of the lowest failing frame; with
// it, a bad frame (not an internal error) is reported by rank 0 and the others go on, and rank 0's
// batch.finish() then ends with exit 1. Returns on rank 0 which frames were done and their times.
// Collective.
struct FarmDone {
  std::vector<std::uint8_t> done;            // per frame
  std::vector<std::optional<double>> times;  // per frame done
};
FarmDone farm_batch(const std::vector<std::string>& labels,
                    const std::function<FarmedFrame(std::size_t)>& work, bool quiet, Batch& batch);

// farm_batch without --keep-going for commands that only print a summary line per frame.
void farm_frames(const std::vector<std::string>& labels, const std::function<std::string(std::size_t)>& work,
                 bool quiet);

}  // namespace brink::cli
