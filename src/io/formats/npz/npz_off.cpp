// brink built without libzip (BRINK_WITH_NPZ=OFF): .npz input, in place of npz_reader.cpp, says so and
// names the file.
#include "io/formats.hpp"
#include "not_built.hpp"

namespace brink::io {

ParticleData read_npz(const std::filesystem::path& path, std::string_view, const ReadOptions&) {
  throw_not_built("npz", path.string());
}

}  // namespace brink::io
