// The hostile input files of the catalogue, made in a scratch folder: every reader's truncations,
// absurd counts, non-finite and extreme values, and files that are not regular files.
#pragma once

#include <filesystem>

namespace brink::test {

// Writes every catalogue input into `dir` (names as used by the rows of catalogue_test.cpp).
void make_catalogue_inputs(const std::filesystem::path& dir);

// Its HDF5 files (hdf5_inputs.cpp; without libhdf5, hdf5_inputs_off.cpp writes only those that need
// none).
void make_hdf5_inputs(const std::filesystem::path& dir);

}  // namespace brink::test
