// One frame over the ranks of a communicator: bisect its cells (decomposition.hpp), send each rank
// its owned particles and the ghost layer the method needs, run the share (brink/share.hpp) on every
// rank and gather the flags on the root. Equal to the serial run bit for bit.
#pragma once

#include <mpi.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "brink/method.hpp"

namespace brink::mpi {

// What one rank held and sent.
struct ShareStats {
  std::uint64_t owned = 0;
  std::uint64_t ghosts = 0;
  std::uint64_t ghost_bytes_in = 0;   // ghost coordinates received
  std::uint64_t ghost_bytes_out = 0;  // and sent to other ranks
  std::uint64_t owned_bytes_in = 0;   // owned particles received (positions and indices)
  double exchange_seconds = 0.0;      // bisection and both exchanges
  double detect_seconds = 0.0;        // the share's own run, wall clock
  double detect_cpu_seconds = 0.0;    // and the CPU time of the process during it (all its threads)
};

struct DistributedResult {
  // On the root: one flag per particle of the frame, by frame index. Empty on the other ranks.
  std::vector<std::uint8_t> is_boundary;
  std::uint64_t particle_count = 0, boundary_count = 0;  // every rank
  std::vector<ShareStats> ranks;                         // on the root: one per rank
  double seconds = 0.0;                                  // the whole call
};

// What a rank owns after the exchange: the particles of its cells, their frame indices (ascending
// when the ranks pass ascending runs of the frame in rank order, as the CLI does), the records that
// travelled with them and their flags.
struct OwnedShare {
  std::vector<double> coordinates;  // dim values per particle
  std::vector<std::uint64_t> index;
  std::vector<std::byte> records;  // record_bytes per particle
  std::vector<std::uint8_t> is_boundary;
};

struct ShareOutcome {
  OwnedShare owned;
  std::uint64_t particle_count = 0, boundary_count = 0;  // every rank
  std::vector<ShareStats> ranks;                         // on the root: one per rank
  double seconds = 0.0;
};

// What travels with each particle to its owner besides its position, and when the caller's input
// may go: release_input() is called (when set) once every particle has been copied for sending, so a
// caller that owns the input can free it before the share's own memory peaks.
struct Travelling {
  std::span<const std::byte> records;  // record_bytes per particle (particle_records.hpp)
  std::size_t record_bytes = 0;
  std::function<void()> release_input;
};

// Collective over `comm`, with the inputs of find_boundary_distributed: bisects, exchanges, detects
// and leaves each rank with the particles it owns. Throws on every rank together as
// find_boundary_distributed does.
ShareOutcome detect_owned(MPI_Comm comm, std::span<const double> coordinates, std::uint64_t first_index,
                          int dim, const MethodOptions& options, const Travelling& travelling = {},
                          int root = 0);

// On the root: every rank's owned particles placed by frame index (the input order); empty elsewhere.
struct InOrder {
  std::vector<double> coordinates;
  std::vector<std::byte> records;
  std::vector<std::uint8_t> is_boundary;
};
// Collective. Throws InternalError on every rank when the indices do not cover 0 .. particle_count - 1
// once.
InOrder gather_in_order(MPI_Comm comm, const OwnedShare& owned, std::uint64_t particle_count, int dim,
                        std::size_t record_bytes, int root = 0);

// Collective over `comm`. Each rank passes the particles it holds, any part of the frame
// (interleaved, dim values each); its particle i is frame particle first_index + i. Throws on every
// rank together (collective.hpp) for bad input on any rank, for a method without a share version
// (ghost_layer()), and for options out of range.
DistributedResult find_boundary_distributed(MPI_Comm comm, std::span<const double> coordinates,
                                            std::uint64_t first_index, int dim, const MethodOptions& options,
                                            int root = 0);

}  // namespace brink::mpi
