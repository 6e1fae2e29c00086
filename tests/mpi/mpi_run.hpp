// Running brink under mpiexec from the MPI tests: P from BRINK_MPI_NP (ctest's mpi_*_npP set it).
#pragma once

#include <cstdlib>
#include <string>

#include "cli/cli_support.hpp"

namespace brink::test {

inline int ranks() {
  const char* np = std::getenv("BRINK_MPI_NP");
  return np ? std::atoi(np) : 2;
}

// Runs `mpiexec -n P brink ARGS` in the scratch directory.
inline Run mpirun(const Scratch& dir, const std::string& args) {
  return run_in(dir.path(), std::string(MPIEXEC) + " -n " + std::to_string(ranks()) + " " + brink_line(args));
}

}  // namespace brink::test
