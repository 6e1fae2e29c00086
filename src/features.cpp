// The optional parts and whether this build has them: BRINK_WITH_* come from CMake (src/CMakeLists.txt)
// for this file alone, so the other sources compile the same in every configuration.
#include "brink/features.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <string>

#include "brink/error.hpp"
#include "not_built.hpp"

namespace brink {
namespace {

constexpr Feature kFeatures[] = {
    {"hdf5", BRINK_WITH_HDF5, "HDF5", ".h5 .hdf5 input, PySPH", "libhdf5-dev", "BRINK_WITH_HDF5"},
    {"npz", BRINK_WITH_NPZ, "libzip", ".npz input, numpy and PySPH", "libzip-dev", "BRINK_WITH_NPZ"},
    {"open3d", BRINK_WITH_OPEN3D, "Open3D", "Screened Poisson surfaces, --surface poisson", "libopen3d-dev",
     "BRINK_WITH_OPEN3D"},
    {"mpi", BRINK_WITH_MPI, "MPI", "mpirun -np P brink ...", "libopenmpi-dev", "BRINK_WITH_MPI"},
};

const Feature* find(std::string_view name) {
  const auto* it = std::find_if(std::begin(kFeatures), std::end(kFeatures),
                                [&](const Feature& f) { return name == f.name; });
  return it == std::end(kFeatures) ? nullptr : it;
}

}  // namespace

std::span<const Feature> features() {
  return kFeatures;
}

bool has_feature(std::string_view name) {
  const Feature* f = find(name);
  return f && f->built;
}

std::string not_built_message(std::string_view name, std::string_view where) {
  const Feature* f = find(name);
  if (!f) throw InternalError(fmt::format("not_built_message: no optional part '{}'", name));
  return fmt::format("{}: this brink was built without {} ({}): rebuild with {} installed ({}=ON)", where,
                     f->library, f->serves, f->package, f->option);
}

void throw_not_built(std::string_view name, std::string_view where) {
  throw InputError(not_built_message(name, where));
}

}  // namespace brink
