// The MPI session of a brink process started by mpirun: MPI_Init, deferred error messages and an
// exit every rank agrees on.
#include <fmt/format.h>
#include <mpi.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

#include "cli/mpi_cli.hpp"

namespace brink::cli {
namespace {

bool active = false;   // MPI_Init was called here and MPI_Finalize not yet
std::string deferred;  // error messages kept for finish()

// mpirun and mpiexec (Open MPI, MPICH, Slurm's PMI) set one of these in every process they start; a
// plain `brink ...` then runs without touching MPI.
bool launched_by_mpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE", "PMI_RANK"})
    if (std::getenv(name)) return true;
  return false;
}

// How long a rank that failed on its own waits for the others at finish() before it aborts the job:
// ranks that all fail the same check (a bad option) meet at once; a rank that is still computing
// means the failing one failed alone, and only MPI_Abort can release the others.
constexpr auto kMeetTimeout = std::chrono::seconds(20);

}  // namespace

MpiSession::MpiSession(int& argc, char**& argv) {
  if (!launched_by_mpi()) return;
  int provided = 0;
  // OpenMP threads inside a rank never call MPI.
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  active = true;
}

MpiSession::~MpiSession() {
  if (active) MPI_Finalize();
  active = false;
}

int MpiSession::finish(int exit_code) {
  if (!active) return exit_code;
  MPI_Request meet;
  MPI_Ibarrier(MPI_COMM_WORLD, &meet);
  if (exit_code == 0) {
    MPI_Wait(&meet, MPI_STATUS_IGNORE);
  } else {
    const auto start = std::chrono::steady_clock::now();
    int met = 0;
    while (MPI_Test(&meet, &met, MPI_STATUS_IGNORE), !met) {
      if (std::chrono::steady_clock::now() - start > kMeetTimeout) {
        std::fputs(deferred.c_str(), stderr);  // fmt::print throws, and aborted, with stderr closed
        std::fflush(stderr);
        MPI_Abort(MPI_COMM_WORLD, exit_code);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  int worst = exit_code;
  MPI_Allreduce(MPI_IN_PLACE, &worst, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  int speaker = deferred.empty() ? size : rank;  // the lowest rank with a message prints it
  MPI_Allreduce(MPI_IN_PLACE, &speaker, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  if (rank == speaker) {
    std::fputs(deferred.c_str(), stderr);  // fmt::print throws, and aborted, with stderr closed
    std::fflush(stderr);
  }
  MPI_Finalize();
  active = false;
  return worst;
}

void print_error(const std::string& message) {
  if (active)
    deferred += message;
  else
    std::fputs(message.c_str(), stderr);  // fmt::print throws, and aborted, with stderr closed
}

int mpi_rank() {
  int rank = 0;
  if (active) MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  return rank;
}

int mpi_ranks() {
  int size = 1;
  if (active) MPI_Comm_size(MPI_COMM_WORLD, &size);
  return size;
}

}  // namespace brink::cli
