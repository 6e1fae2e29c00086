// The catalogue's HDF5 inputs, written with libhdf5 (BRINK_WITH_HDF5): valid, cut, sparse and
// damaged PySPH files, and the fuzzed files libhdf5 itself fails on.
#include <hdf5.h>

#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "inputs.hpp"

namespace brink::test {
namespace {

void put(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// PySPH layout with x, y, z datasets of `declared` values stored as an unwritten chunked dataset.
void sparse_hdf5(const std::filesystem::path& path, hsize_t declared) {
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t particles = H5Gcreate2(file, "particles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t fluid = H5Gcreate2(particles, "fluid", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t arrays = H5Gcreate2(fluid, "arrays", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const hsize_t chunk = 1024;
  const hid_t plist = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(plist, 1, &chunk);
  const hid_t space = H5Screate_simple(1, &declared, nullptr);
  for (const char* name : {"x", "y", "z"})
    H5Dclose(H5Dcreate2(arrays, name, H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, plist, H5P_DEFAULT));
  H5Sclose(space);
  H5Pclose(plist);
  H5Gclose(arrays);
  H5Gclose(fluid);
  H5Gclose(particles);
  H5Fclose(file);
}

void valid_hdf5(const std::filesystem::path& path) {
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t particles = H5Gcreate2(file, "particles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t fluid = H5Gcreate2(particles, "fluid", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t arrays = H5Gcreate2(fluid, "arrays", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  std::vector<double> values(1000);
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = static_cast<double>(i % 10);
  const hsize_t n = values.size();
  const hid_t space = H5Screate_simple(1, &n, nullptr);
  for (const char* name : {"x", "y", "z"}) {
    const hid_t set =
        H5Dcreate2(arrays, name, H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
    H5Dclose(set);
  }
  H5Sclose(space);
  H5Gclose(arrays);
  H5Gclose(fluid);
  H5Gclose(particles);
  H5Fclose(file);
}

// A PySPH file whose x leads to the file `other` (a FIFO here: followed, libhdf5 would wait on it for
// ever): by external storage, an external link or a virtual dataset's mapping.
enum class Outside { storage, link, mapping };
void outside_hdf5(const std::filesystem::path& path, const std::filesystem::path& other, Outside how) {
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t links = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(links, 1);
  const hid_t arrays = H5Gcreate2(file, "/particles/fluid/arrays", links, H5P_DEFAULT, H5P_DEFAULT);
  const std::vector<double> values = {0, 1, 2, 3};
  const hsize_t n = values.size();
  const hid_t space = H5Screate_simple(1, &n, nullptr);
  for (const char* name : {"y", "z"}) {
    const hid_t set =
        H5Dcreate2(arrays, name, H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
    H5Dclose(set);
  }
  const hid_t create = H5Pcreate(H5P_DATASET_CREATE);
  if (how == Outside::storage) H5Pset_external(create, other.c_str(), 0, n * sizeof(double));
  if (how == Outside::mapping) H5Pset_virtual(create, space, other.c_str(), "/x", space);
  if (how == Outside::link)
    H5Lcreate_external(other.c_str(), "/x", arrays, "x", H5P_DEFAULT, H5P_DEFAULT);
  else
    H5Dclose(H5Dcreate2(arrays, "x", H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, create, H5P_DEFAULT));
  H5Pclose(create);
  H5Sclose(space);
  H5Gclose(arrays);
  H5Pclose(links);
  H5Fclose(file);
}

}  // namespace

void make_hdf5_inputs(const std::filesystem::path& dir) {
  const auto at = [&](const char* name) { return dir / name; };
  put(at("garbage.h5"), std::string("\x89HDF\r\n\x1a\n", 8) + std::string(100, '\x01'));
  sparse_hdf5(at("sparse.h5"), hsize_t{1} << 40);
  sparse_hdf5(at("unwritten.h5"), hsize_t{200000000});
  valid_hdf5(at("valid.h5"));
  outside_hdf5(at("external_storage.h5"), at("fifo.xyz"), Outside::storage);
  outside_hdf5(at("external_link.h5"), at("fifo.xyz"), Outside::link);
  outside_hdf5(at("virtual.h5"), at("fifo.xyz"), Outside::mapping);
  {
    std::ifstream in(at("valid.h5"), std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    put(at("cut.h5"), bytes.substr(0, bytes.size() / 2));
    // A version 0 superblock pointing at a driver information block that declares 2 GB (a fuzz find).
    std::string driver = bytes;
    const std::uint64_t block = driver.size();
    for (int i = 0; i < 8; ++i) driver[48 + i] = static_cast<char>(block >> (8 * i) & 0xff);
    put(at("driver_info.h5"),
        driver + std::string(4, '\0') + std::string("\x6b\x00\x00\x78", 4) + std::string(8, '\0'));
    // Every local heap's data segment declared 2^64 - 1 bytes (a fuzz find: libhdf5 copied it unchecked).
    std::string heaps = bytes;
    for (std::size_t at = heaps.find("HEAP"); at != std::string::npos; at = heaps.find("HEAP", at + 1))
      for (int i = 0; i < 8; ++i) heaps[at + 8 + i] = '\xff';
    put(at("local_heap.h5"), heaps);
    // The root group's object header declares more bytes than the file has (libhdf5 leaked on it).
    std::string header = bytes;
    std::uint64_t root = 0;
    for (int i = 7; i >= 0; --i) root = root << 8 | static_cast<unsigned char>(header[64 + i]);
    if (root + 12 <= header.size()) header[root + 10] = header[root + 11] = '\xff';
    put(at("header_past_end.h5"), header);
  }
  // Fuzzed files libhdf5 1.10.8 itself crashes on, or spends GBs on (tests/io/data/README.md).
  for (const char* name :
       {"fuzz_hdf5_contiguous_read.h5", "fuzz_hdf5_chunk_divide_by_zero.h5", "fuzz_hdf5_stored_base.h5"}) {
    std::ifstream in(std::filesystem::path(BRINK_TEST_DATA) / name, std::ios::binary);
    put(at(name), std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()));
  }
}

}  // namespace brink::test
