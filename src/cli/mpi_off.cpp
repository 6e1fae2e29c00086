// brink built without MPI (BRINK_WITH_MPI=OFF): one rank, errors printed at once.
#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>

#include "brink/error.hpp"
#include "cli/commands.hpp"
#include "cli/mpi_cli.hpp"
#include "not_built.hpp"

namespace brink::cli {

namespace {

// The world size mpirun/mpiexec (Open MPI, MPICH, Slurm's PMI) gives every process it starts; 1 when
// not started by one.
long launched_ranks() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* value = std::getenv(name)) return std::strtol(value, nullptr, 10);
  return 1;
}

bool first_rank() {
  for (const char* name : {"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK"})
    if (const char* value = std::getenv(name)) return std::strtol(value, nullptr, 10) == 0;
  return true;
}

}  // namespace

// Under mpirun -np P > 1 each process would run the whole command on its own, all writing the same
// outputs: refused before any work, with one message (rank 0's). mpirun -np 1 is one plain run.
MpiSession::MpiSession(int&, char**&) {
  if (launched_ranks() <= 1) return;
  if (first_rank())
    print_error(
        fmt::format("brink: error: {}; or run brink without mpirun\n", not_built_message("mpi", "mpirun")));
  std::exit(exit_bad_input);
}
MpiSession::~MpiSession() = default;
int MpiSession::finish(int exit_code) {
  return exit_code;
}

void print_error(const std::string& message) {
  std::fputs(message.c_str(), stderr);  // fmt::print throws, and aborted, with stderr closed
}

int mpi_rank() {
  return 0;
}

int mpi_ranks() {
  return 1;
}

void detect_distributed(const DistributedFrame&, const CommonArgs&, Method) {
  throw InternalError("brink was built without MPI (BRINK_WITH_MPI=OFF)");
}

void reconstruct_distributed(
    const DistributedFrame&, const CommonArgs&, Method, bool,
    const std::function<void(io::ParticleData&, double, const SharedRun&, const SharingNote&)>&) {
  throw InternalError("brink was built without MPI (BRINK_WITH_MPI=OFF)");
}

FarmDone farm_batch(const std::vector<std::string>&, const std::function<FarmedFrame(std::size_t)>&, bool,
                    Batch&) {
  throw InternalError("brink was built without MPI (BRINK_WITH_MPI=OFF)");
}

void farm_frames(const std::vector<std::string>&, const std::function<std::string(std::size_t)>&, bool) {
  throw InternalError("brink was built without MPI (BRINK_WITH_MPI=OFF)");
}

}  // namespace brink::cli
