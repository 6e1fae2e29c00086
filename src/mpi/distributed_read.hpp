// One frame read by the ranks together. A binary PLY is read by vertex ranges, a .vtu or .vtp of one
// piece in raw uncompressed appended data by point ranges, a PySPH HDF5 file by hyperslabs and a
// .pvtu by whole pieces, each rank reading its own share (io/partial_read.hpp), --dim 2 included
// (two_dimensional.hpp); any other file is read whole by the root, which sends each rank its share. Either
// way each rank ends with a contiguous run of the frame's particles in file order, every attribute packed
// with it (particle_records.hpp).
#pragma once

#include <mpi.h>

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "brink/io.hpp"
#include "mpi/particle_records.hpp"

namespace brink::mpi {

struct ReadShare {
  std::vector<double> coordinates;  // this rank's run, layout.dim values per particle
  std::vector<std::byte> records;   // layout.bytes per particle
  RecordLayout layout;              // the same on every rank
  std::uint64_t first = 0;          // frame index of the run's first particle
  std::uint64_t total = 0;          // particles in the frame
  bool per_rank = false;            // each rank read its own share
  // The frame's per-axis extent (every rank): a 3-D frame flat on an axis is refused like serially.
  std::array<double, 3> lower{}, upper{};
  double read_seconds = 0.0, read_cpu_seconds = 0.0;  // this rank's reading and scattering

  std::size_t size() const {
    return layout.dim > 0 ? coordinates.size() / static_cast<std::size_t>(layout.dim) : 0;
  }
};

// Whether `path` can be read a share per rank with `options` (decided from the file name and, for a
// PLY or a VTK XML file, its header).
bool per_rank_readable(const std::string& path, const io::ReadOptions& options);

// Collective. With per_rank and a file per_rank_readable() takes, each rank reads its share (a
// balanced range of a PLY's vertices, a VTK XML file's points or an HDF5 file's particles; whole
// .pvtu pieces balanced by their bytes); else the root runs
// read_whole() and sends the ranks equal runs. Throws on every rank together (collective.hpp) for a bad
// input on any rank, the message naming the file (and the piece) and the place.
ReadShare read_shared(MPI_Comm comm, const std::string& path, const io::ReadOptions& options, bool per_rank,
                      const std::function<io::ParticleData()>& read_whole, int root = 0);

}  // namespace brink::mpi
