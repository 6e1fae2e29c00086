// PySPH-layout HDF5 files for the tests of brink's HDF5 reading, written with the HDF5 C library:
// /particles/fluid/arrays/{x,y,z,rho,tag}, as pysph.solver.utils.dump lays them out.
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <vector>

namespace brink::test {

// The particles `c` (`dim` values each; z = 0 for 2-D ones, which the reader makes 2-D again) with a
// float64 density and an int32 tag per particle (the tag counts the particles, so it follows each
// one through a run).
inline void write_pysph(const std::filesystem::path& path, const std::vector<double>& c, int dim) {
  const std::size_t n = c.size() / static_cast<std::size_t>(dim);
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t particles = H5Gcreate2(file, "particles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t fluid = H5Gcreate2(particles, "fluid", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t arrays = H5Gcreate2(fluid, "arrays", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const auto dataset = [&](const char* name, hid_t type, const void* values) {
    const hsize_t dims[1] = {n};
    const hid_t space = H5Screate_simple(1, dims, nullptr);
    const hid_t set = H5Dcreate2(arrays, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values);
    H5Dclose(set);
    H5Sclose(space);
  };
  std::vector<double> axes[3] = {std::vector<double>(n), std::vector<double>(n), std::vector<double>(n, 0.0)};
  std::vector<double> rho(n);
  std::vector<std::int32_t> tag(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int a = 0; a < dim; ++a)
      axes[a][i] = c[i * static_cast<std::size_t>(dim) + static_cast<std::size_t>(a)];
    rho[i] = 1000.0 + 0.5 * static_cast<double>(i % 11);
    tag[i] = static_cast<std::int32_t>(i);
  }
  dataset("x", H5T_NATIVE_DOUBLE, axes[0].data());
  dataset("y", H5T_NATIVE_DOUBLE, axes[1].data());
  dataset("z", H5T_NATIVE_DOUBLE, axes[2].data());
  dataset("rho", H5T_NATIVE_DOUBLE, rho.data());
  dataset("tag", H5T_NATIVE_INT32, tag.data());
  H5Gclose(arrays);
  H5Gclose(fluid);
  H5Gclose(particles);
  H5Fclose(file);
}

}  // namespace brink::test
