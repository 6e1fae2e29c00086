// brink built without MPI: one rank, errors printed at once.
#include <fmt/format.h>

#include <cstdio>

#include "brink/error.hpp"
#include "cli/mpi_cli.hpp"

namespace brink::cli {

MpiSession::MpiSession(int&, char**&) {}
MpiSession::~MpiSession() = default;
int MpiSession::finish(int exit_code) {
  return exit_code;
}

void print_error(const std::string& message) {
  fmt::print(stderr, "{}", message);
}

int mpi_rank() {
  return 0;
}

int mpi_ranks() {
  return 1;
}

void detect_distributed(const DistributedFrame&, const CommonArgs&, Method) {
  throw InternalError("brink was built without MPI (BRINK_MPI=OFF)");
}

FarmDone farm_batch(const std::vector<std::string>&, const std::function<FarmedFrame(std::size_t)>&, bool,
                    Batch&) {
  throw InternalError("brink was built without MPI (BRINK_MPI=OFF)");
}

void farm_frames(const std::vector<std::string>&, const std::function<std::string(std::size_t)>&, bool) {
  throw InternalError("brink was built without MPI (BRINK_MPI=OFF)");
}

}  // namespace brink::cli
