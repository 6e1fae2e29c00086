// What reading one frame costs each MPI rank: `mpirun -np P mpi_read_bench FILE ranks|root`. With
// "ranks" each rank reads its own share (a binary PLY's vertex range, a raw appended .vtu's point
// range, an HDF5 file's hyperslabs, a .pvtu's pieces); with
// "root" rank 0 reads the whole file and sends each rank its run (what every other format does).
// Prints per rank the particles it ends with, the wall and CPU seconds of reading (and sending), and
// its peak resident memory before and after (getrusage; one mode per process, since the peak only
// grows). docs/scaling.md has the figures.
#include <fmt/format.h>
#include <mpi.h>
#include <sys/resource.h>

#include <cstdio>
#include <string>
#include <vector>

#include "mpi/collective.hpp"
#include "mpi/distributed_read.hpp"

namespace {

double peak_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux: kilobytes
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  MPI_Comm comm = MPI_COMM_WORLD;
  const int me = brink::mpi::rank_of(comm), size = brink::mpi::size_of(comm);
  if (argc != 3 || (std::string(argv[2]) != "ranks" && std::string(argv[2]) != "root")) {
    if (me == 0) std::fprintf(stderr, "usage: mpirun -np P mpi_read_bench FILE ranks|root\n");
    MPI_Finalize();
    return 2;
  }
  const std::string path = argv[1];
  const bool per_rank = std::string(argv[2]) == "ranks";
  const double before = peak_mb();
  MPI_Barrier(comm);
  const brink::mpi::ReadShare share =
      brink::mpi::read_shared(comm, path, {}, per_rank, [&] { return brink::io::read_particles(path); });
  const double row[6] = {
      static_cast<double>(share.size()), share.read_seconds, share.read_cpu_seconds, before, peak_mb(),
      share.per_rank ? 1.0 : 0.0};
  std::vector<double> rows(me == 0 ? 6 * size : 0);
  MPI_Gather(row, 6, MPI_DOUBLE, rows.data(), 6, MPI_DOUBLE, 0, comm);
  if (me == 0) {
    fmt::print("{}: {} particles, {} ranks, read {}\n", path, share.total, size,
               rows[5] > 0 ? "by each rank" : "on rank 0");
    fmt::print("rank  particles  read wall s  read CPU s  peak MB before  peak MB after\n");
    for (int r = 0; r < size; ++r) {
      const double* x = &rows[6 * r];
      fmt::print("{:4}  {:9.0f}  {:11.3f}  {:10.3f}  {:14.1f}  {:13.1f}\n", r, x[0], x[1], x[2], x[3], x[4]);
    }
  }
  MPI_Finalize();
  return 0;
}
