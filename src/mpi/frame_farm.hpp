// A farm of frames over the ranks of a communicator: each rank takes the next frame from a shared
// counter (frame_counter.hpp) as it becomes free and runs it; rank 0 hears how every frame went (its
// own at once, the others' as messages between its frames) and records them in the order they end.
// Without keep_going a frame that fails stops the handing out, and every rank throws the error of the
// lowest failing frame; with it, a frame whose input is bad (InputError, a file error, too little
// memory) is recorded as failed and the others go on. An internal error always stops the farm.
#pragma once

#include <mpi.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

namespace brink::mpi {

// What a frame's rank tells rank 0: its summary line (or its error), its counts and time.
struct FarmReport {
  bool failed = false;
  std::string text;
  std::uint64_t particles = 0, boundary = 0;
  double seconds = 0.0;
  std::optional<double> time;  // the frame's own, for a .pvd
};

struct FarmCalls {
  // Runs frame f on this rank; returns its summary line and counts (failed, seconds: set by the farm).
  std::function<FarmReport(std::size_t f)> work;
  // On rank 0: frame f ended as `report` says (on any rank).
  std::function<void(std::size_t f, const FarmReport& report)> record;
  // On rank 0, before it runs frame f itself (a progress bar); may be empty.
  std::function<void(std::size_t f)> before;
  // `message` for a frame that threw std::bad_alloc.
  std::function<std::string(std::size_t f)> out_of_memory;
};

// Collective. Returns once every frame was run or the farm stopped; throws as said above.
void farm(MPI_Comm comm, std::size_t frames, bool keep_going, const FarmCalls& calls);

}  // namespace brink::mpi
