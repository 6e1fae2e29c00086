// HDF5 files whose datasets or links lead to other files (external storage, external links, virtual
// datasets) are refused naming the file and the dataset (issue 27): libhdf5 would read whatever file
// they name, /etc/passwd into the output, /dev/zero without end, a FIFO for ever. The other files
// here are regular files in the test's scratch folder, so the old behaviour shows as a read that
// succeeds with their contents.
#include <hdf5.h>

#include "io_test_support.hpp"

namespace brink::io::test {
namespace {

const std::vector<double> kX = {0.5, 1.5, 2.5}, kY = {-1, -2, -3}, kZ = {3, 4, 5};

// /particles/fluid/arrays of a new file, created with its parents; closed by the destructor.
class Arrays {
 public:
  explicit Arrays(const std::filesystem::path& path)
      : file_(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT)) {
    const hid_t links = H5Pcreate(H5P_LINK_CREATE);
    H5Pset_create_intermediate_group(links, 1);
    arrays_ = H5Gcreate2(file_, "/particles/fluid/arrays", links, H5P_DEFAULT, H5P_DEFAULT);
    H5Pclose(links);
  }
  ~Arrays() {
    H5Gclose(arrays_);
    H5Fclose(file_);
  }
  Arrays(const Arrays&) = delete;
  Arrays& operator=(const Arrays&) = delete;

  hid_t file() const { return file_; }
  hid_t get() const { return arrays_; }

  // A 1-D double dataset `name` with `values`, created with `create` (H5P_DEFAULT: stored in the file).
  void put(const char* name, const std::vector<double>& values, hid_t create = H5P_DEFAULT) {
    const hsize_t n = values.size();
    const hid_t space = H5Screate_simple(1, &n, nullptr);
    const hid_t set = H5Dcreate2(arrays_, name, H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, create, H5P_DEFAULT);
    if (create == H5P_DEFAULT) H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
    H5Dclose(set);
    H5Sclose(space);
  }

 private:
  hid_t file_;
  hid_t arrays_ = -1;
};

// A valid PySPH file: the target of the links and mappings below.
void write_other(const std::filesystem::path& path) {
  Arrays other(path);
  other.put("x", {7, 8, 9});
  other.put("y", kY);
  other.put("z", kZ);
}

// x (or rho) stored as raw doubles in the regular file `raw`, by HDF5 external storage.
void write_external_storage(const std::filesystem::path& path, const std::filesystem::path& raw,
                            const char* name) {
  write_file(raw, std::string(reinterpret_cast<const char*>(kX.data()), kX.size() * sizeof(double)));
  Arrays file(path);
  const hid_t create = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_external(create, raw.c_str(), 0, kX.size() * sizeof(double));
  for (const char* axis : {"x", "y", "z"})
    if (std::string_view(axis) != name) file.put(axis, axis[0] == 'x' ? kX : axis[0] == 'y' ? kY : kZ);
  file.put(name, kX, create);
  H5Pclose(create);
}

TEST(Hdf5OutsideData, ExternalStorageIsRefusedNamingTheDataset) {
  ScratchDir dir;
  for (const char* name : {"x", "rho"}) {  // rho: an attribute would have been copied to the output
    SCOPED_TRACE(name);
    const auto path = dir / (std::string(name) + ".h5");
    write_external_storage(path, dir / "raw.bin", name);
    expect_input_error([&] { read_particles(path); },
                       {path.string(), std::string("/particles/fluid/arrays/") + name, "external storage",
                        (dir / "raw.bin").string()});
  }
}

TEST(Hdf5OutsideData, ExternalLinkIsRefusedNamingItsFile) {
  ScratchDir dir;
  write_other(dir / "other.h5");
  for (const char* name : {"x", "rho"}) {
    SCOPED_TRACE(name);
    const auto path = dir / (std::string(name) + ".h5");
    {
      Arrays file(path);
      for (const char* axis : {"x", "y", "z"})
        if (std::string_view(axis) != name) file.put(axis, axis[0] == 'x' ? kX : axis[0] == 'y' ? kY : kZ);
      H5Lcreate_external((dir / "other.h5").c_str(), "/particles/fluid/arrays/x", file.get(), name,
                         H5P_DEFAULT, H5P_DEFAULT);
    }
    expect_input_error(
        [&] { read_particles(path); },
        {path.string(), std::string("/particles/fluid/arrays/") + name, "external link", "other.h5"});
  }
}

TEST(Hdf5OutsideData, SoftLinkThroughAnExternalLinkIsNotFollowed) {
  ScratchDir dir;
  write_other(dir / "other.h5");
  const auto path = dir / "soft.h5";
  {
    Arrays file(path);
    file.put("y", kY);
    file.put("z", kZ);
    H5Lcreate_external((dir / "other.h5").c_str(), "/particles/fluid/arrays", file.file(), "/elsewhere",
                       H5P_DEFAULT, H5P_DEFAULT);
    H5Lcreate_soft("/elsewhere/x", file.get(), "x", H5P_DEFAULT, H5P_DEFAULT);
  }
  // Followed, x would be other.h5's {7, 8, 9}.
  expect_input_error([&] { read_particles(path); }, {path.string(), "/particles/fluid/arrays/x"});
}

TEST(Hdf5OutsideData, VirtualDatasetIsRefused) {
  ScratchDir dir;
  write_other(dir / "other.h5");
  const auto path = dir / "virtual.h5";
  {
    Arrays file(path);
    file.put("y", kY);
    file.put("z", kZ);
    const hsize_t n = 3;
    const hid_t space = H5Screate_simple(1, &n, nullptr);
    const hid_t create = H5Pcreate(H5P_DATASET_CREATE);
    H5Pset_virtual(create, space, (dir / "other.h5").c_str(), "/particles/fluid/arrays/x", space);
    file.put("x", kX, create);
    H5Pclose(create);
    H5Sclose(space);
  }
  expect_input_error([&] { read_particles(path); },
                     {path.string(), "/particles/fluid/arrays/x", "virtual dataset"});
}

TEST(Hdf5OutsideData, ExternalLinkBesideTheArraysIsRefused) {
  ScratchDir dir;
  write_other(dir / "other.h5");
  const auto path = dir / "group.h5";
  {
    Arrays file(path);
    file.put("x", kX);
    file.put("y", kY);
    file.put("z", kZ);
    // The frame time's group, opened after the particles are read.
    H5Lcreate_external((dir / "other.h5").c_str(), "/particles", file.file(), "/solver_data", H5P_DEFAULT,
                       H5P_DEFAULT);
  }
  expect_input_error([&] { read_particles(path); }, {path.string(), "/solver_data", "external link"});
}

}  // namespace
}  // namespace brink::io::test
