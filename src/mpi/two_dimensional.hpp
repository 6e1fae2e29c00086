// --dim 2 on a frame read in shares, by io::read_particles' rule over the whole frame: a 3-D frame
// loses z when z is the same for every particle (or with drop_z), else becomes (y, z) when x is the
// same for every particle, (x, z) when y is, and is refused when none is. Only every particle can
// tell which, so the ranks choose together.
#pragma once

#include <mpi.h>

#include <cstdint>
#include <string>

#include "brink/io.hpp"

namespace brink::mpi {

enum class Plane {
  keep,    // the frame is 2-D already
  drop_z,  // read the shares again with dim 2, as the serial reader reads the file again
  yz,      // x is constant: the particles become (y, z)
  xz,      // y is constant: (x, z)
};

// Collective. `data` is this rank's share as the file gives it (dim 0, or 3 for a PySPH z made 2-D
// after), `first` the frame index of its first particle. Throws InputError on every rank, with the
// serial reader's message, when no coordinate is constant and options.drop_z is off.
Plane choose_plane(MPI_Comm comm, const io::ParticleData& data, std::uint64_t first,
                   const io::ReadOptions& options, const std::string& path);

// The share's 3-D particles as 2-D ones in `plane` (yz or xz); attributes stay as they are.
void project(io::ParticleData& data, Plane plane);

}  // namespace brink::mpi
