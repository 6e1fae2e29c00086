// Implemented in src/features.cpp.
// The optional parts of brink: each needs one library and serves one feature, and is built when CMake
// finds that library (BRINK_WITH_* options). A part left out says so where it is used: an InputError
// naming the file or the option, what is missing and how to get it.
#pragma once

#include <span>
#include <string_view>

namespace brink {

struct Feature {
  const char* name;     // "hdf5", "npz", "open3d", "mpi"
  bool built;           // in this build
  const char* library;  // what it needs: "HDF5"
  const char* serves;   // what it is for: ".h5 .hdf5 input (PySPH)"
  const char* package;  // the Debian package to build it with: "libhdf5-dev"
  const char* option;   // the CMake option: "BRINK_WITH_HDF5"
};

// Every optional part, built or not, in a fixed order: hdf5, npz, open3d (Screened Poisson
// surfaces), mpi (the brink command under mpirun; the library itself never uses MPI).
std::span<const Feature> features();

// Whether the part `name` (one of features()' names) was built; false for any other name.
bool has_feature(std::string_view name);

}  // namespace brink
