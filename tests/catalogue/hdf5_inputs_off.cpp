// Without libhdf5 (BRINK_WITH_HDF5=OFF) the catalogue makes the one HDF5 input that needs no library:
// brink refuses it by name (catalogue_test.cpp's rows without HDF5).
#include <fstream>
#include <string>

#include "inputs.hpp"

namespace brink::test {

void make_hdf5_inputs(const std::filesystem::path& dir) {
  std::ofstream(dir / "garbage.h5", std::ios::binary)
      << std::string("\x89HDF\r\n\x1a\n", 8) + std::string(100, '\x01');
}

}  // namespace brink::test
