// brink built without HDF5 (BRINK_WITH_HDF5=OFF): the PySPH HDF5 entry points, in place of
// hdf5_reader.cpp, say so and name the file.
#include "io/formats.hpp"
#include "io/partial_read.hpp"
#include "not_built.hpp"

namespace brink::io {

ParticleData read_hdf5(const std::filesystem::path& path, const ReadOptions&) {
  throw_not_built("hdf5", path.string());
}

Hdf5Shape hdf5_shape(const std::filesystem::path& path, const ReadOptions&) {
  throw_not_built("hdf5", path.string());
}

ParticleData read_hdf5_range(const std::filesystem::path& path, std::size_t, std::size_t,
                             const ReadOptions&) {
  throw_not_built("hdf5", path.string());
}

}  // namespace brink::io
