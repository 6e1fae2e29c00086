// PySPH HDF5 input, on files made here with the HDF5 C API in PySPH's layout.
#include <hdf5.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "io_test_support.hpp"

namespace brink::io::test {
namespace {

// Writes /particles/<array>/arrays/<name> datasets.
class PysphWriter {
 public:
  explicit PysphWriter(const std::filesystem::path& path)
      : file_(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT)),
        particles_(H5Gcreate2(file_, "particles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT)) {}
  ~PysphWriter() {
    for (hid_t group : groups_) H5Gclose(group);
    H5Gclose(particles_);
    H5Fclose(file_);
  }

  hid_t array(const char* name) {
    const hid_t group = H5Gcreate2(particles_, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const hid_t arrays = H5Gcreate2(group, "arrays", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    groups_.push_back(group);
    groups_.push_back(arrays);
    return arrays;
  }

  template <typename T>
  static void dataset(hid_t arrays, const char* name, hid_t type, const std::vector<T>& values,
                      std::vector<hsize_t> dims = {}) {
    if (dims.empty()) dims = {values.size()};
    const hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
    const hid_t set = H5Dcreate2(arrays, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
    H5Dclose(set);
    H5Sclose(space);
  }

 private:
  hid_t file_;
  hid_t particles_;
  std::vector<hid_t> groups_;
};

void write_fluid(const std::filesystem::path& path, const std::vector<double>& z) {
  PysphWriter file(path);
  const hid_t fluid = file.array("fluid");
  PysphWriter::dataset(fluid, "x", H5T_NATIVE_DOUBLE, std::vector<double>{0.5, 1.5, 2.5});
  PysphWriter::dataset(fluid, "y", H5T_NATIVE_DOUBLE, std::vector<double>{-1, -2, -3});
  if (!z.empty()) PysphWriter::dataset(fluid, "z", H5T_NATIVE_DOUBLE, z);
  PysphWriter::dataset(fluid, "rho", H5T_NATIVE_DOUBLE, std::vector<double>{1000, 1000.5, 999.25});
  PysphWriter::dataset(fluid, "tag", H5T_NATIVE_INT32, std::vector<std::int32_t>{0, -1, 2});
  PysphWriter::dataset(fluid, "gid", H5T_NATIVE_UINT32, std::vector<std::uint32_t>{7, 8, 4000000000u});
  PysphWriter::dataset(fluid, "stride", H5T_NATIVE_DOUBLE, std::vector<double>(6, 1.0), {3, 2});  // not 1-D
  PysphWriter::dataset(fluid, "short", H5T_NATIVE_DOUBLE, std::vector<double>{1.0});  // not per particle
  const hid_t solid = file.array("solid");
  PysphWriter::dataset(solid, "x", H5T_NATIVE_FLOAT, std::vector<float>{9, 10});
  PysphWriter::dataset(solid, "y", H5T_NATIVE_FLOAT, std::vector<float>{11, 12});
  PysphWriter::dataset(solid, "z", H5T_NATIVE_FLOAT, std::vector<float>{13, 14});
  const hid_t broken = file.array("broken");
  PysphWriter::dataset(broken, "x", H5T_NATIVE_INT32, std::vector<std::int32_t>{1, 2});
  PysphWriter::dataset(broken, "y", H5T_NATIVE_DOUBLE, std::vector<double>{1, 2});
}

// A valid two-particle file (x and y under /particles/fluid/arrays) for the damaged-file tests, which
// patch bytes of its version 0 superblock (libhdf5's default) with 8-byte offsets; returns its bytes.
std::string write_two_particles(const std::filesystem::path& path) {
  {
    PysphWriter file(path);
    const hid_t arrays = file.array("fluid");
    for (const char* name : {"x", "y"})
      PysphWriter::dataset(arrays, name, H5T_NATIVE_DOUBLE, std::vector<double>{1, 2});
  }
  EXPECT_EQ(read_particles(path).size(), 2u);
  std::string bytes = read_file(path);
  EXPECT_EQ(bytes[8], '\0') << "libhdf5 wrote a superblock version other than 0";
  EXPECT_EQ(bytes[13], '\x08') << "offsets are not 8 bytes";
  return bytes;
}

TEST(Hdf5Reader, ReadsPositionsAndPerParticleArrays) {
  ScratchDir dir;
  write_fluid(dir / "run_100.hdf5", {0.25, 0, 0});
  const ParticleData data = read_particles(dir / "run_100.hdf5");
  EXPECT_EQ(data.dim, 3);
  EXPECT_EQ(data.coordinates, (std::vector<double>{0.5, -1, 0.25, 1.5, -2, 0, 2.5, -3, 0}));
  const auto info = describe_attributes(data);
  ASSERT_EQ(info.size(), 3u);  // alphabetical; the 2-D and short datasets are left out
  EXPECT_EQ(info[0].name, "gid");
  EXPECT_EQ(info[0].type, brink::io::AttributeType::uint32);
  EXPECT_EQ(info[1].name, "rho");
  EXPECT_EQ(info[2].name, "tag");
  EXPECT_EQ(info[2].type, brink::io::AttributeType::int32);
  EXPECT_EQ(find_attribute(data, "gid")->get<std::uint32_t>(2), 4000000000u);
  EXPECT_EQ(find_attribute(data, "rho")->get<double>(2), 999.25);
  EXPECT_EQ(find_attribute(data, "tag")->get<std::int32_t>(1), -1);
}

TEST(Hdf5Reader, AbsentOrAllZeroZMeansTwoDimensions) {
  ScratchDir dir;
  write_fluid(dir / "flat.h5", {0, 0, 0});
  const ParticleData flat = read_particles(dir / "flat.h5");
  EXPECT_EQ(flat.dim, 2);
  EXPECT_EQ(flat.coordinates, (std::vector<double>{0.5, -1, 1.5, -2, 2.5, -3}));
  EXPECT_EQ(read_particles(dir / "flat.h5", dim_option(3)).dim, 3);
  write_fluid(dir / "noz.h5", {});
  EXPECT_EQ(read_particles(dir / "noz.h5").dim, 2);
  expect_input_error([&] { read_particles(dir / "noz.h5", dim_option(3)); },
                     {"noz.h5", "/particles/fluid/arrays/z"});
}

TEST(Hdf5Reader, OtherParticleArraysByName) {
  ScratchDir dir;
  write_fluid(dir / "run.h5", {1, 2, 3});
  const ParticleData solid = read_particles(dir / "run.h5", array_option("solid"));
  EXPECT_EQ(solid.dim, 3);
  EXPECT_EQ(solid.coordinates, (std::vector<double>{9, 11, 13, 10, 12, 14}));
  expect_input_error([&] { read_particles(dir / "run.h5", array_option("gas")); },
                     {"run.h5", "/particles/gas", "no such particle array", "broken, fluid, solid"});
  expect_input_error([&] { read_particles(dir / "run.h5", array_option("broken")); },
                     {"run.h5", "/particles/broken/arrays/x", "floating-point"});
}

TEST(Hdf5Reader, DamagedFilesNameTheProblem) {
  ScratchDir dir;
  write_fluid(dir / "run.h5", {1, 2, 3});
  const std::string bytes = read_file(dir / "run.h5");
  write_file(dir / "cut.h5", bytes.substr(0, bytes.size() / 2));
  expect_input_error([&] { read_particles(dir / "cut.h5"); }, {"cut.h5"});
  write_file(dir / "text.h5", "1 2 3\n");
  expect_input_error([&] { read_particles(dir / "text.h5"); }, {"text.h5", "not an HDF5 file"});
  expect_input_error([&] { read_particles(dir / "absent.h5"); }, {"absent.h5", "No such file"});
  {
    PysphWriter file(dir / "bare.h5");
    PysphWriter::dataset(file.array("fluid"), "x", H5T_NATIVE_DOUBLE, std::vector<double>{1});
  }
  expect_input_error([&] { read_particles(dir / "bare.h5"); },
                     {"bare.h5", "/particles/fluid/arrays/y", "no such dataset"});
}

// Fuzzed files (tests/io/data/README.md): a damaged metadata size that libhdf5 tries to allocate,
// a damaged dataset header, and two damaged local heaps. Each is an InputError naming the file and the
// missing object.
TEST(Hdf5Reader, FuzzedFilesAreInputErrors) {
  const char* root = std::getenv("BRINK_SOURCE_DIR");
  ASSERT_NE(root, nullptr) << "BRINK_SOURCE_DIR is not set";
  const std::filesystem::path data = std::filesystem::path(root) / "tests/io/data";
  // Its metadata size is the root's local heap's: now refused from the heap, before libhdf5's cache.
  expect_input_error([&] { read_particles(data / "fuzz_hdf5_cache_size.h5"); },
                     {"fuzz_hdf5_cache_size.h5", "the root group: the local heap at byte 680"});
  expect_input_error([&] { read_particles(data / "fuzz_hdf5_damaged_x.h5"); },
                     {"fuzz_hdf5_damaged_x.h5", "/particles/fluid/arrays/x: no such dataset"});
  // libhdf5's metadata accumulator copied from a null buffer on this local heap (SIGSEGV).
  expect_input_error([&] { read_particles(data / "fuzz_hdf5_local_heap.h5"); },
                     {"fuzz_hdf5_local_heap.h5", "/particles: no such group"});
  // A local heap's data segment of 2^64 - 1 bytes: libhdf5 memcpy'd a size of -1 (the CLI aborted).
  expect_input_error(
      [&] { read_particles(data / "fuzz_hdf5_heap_data_size.h5"); },
      {"fuzz_hdf5_heap_data_size.h5", "the local heap at byte 1384", "past the end of the file"});
  // A superblock whose stored base address (64) is not where its signature is (0): libhdf5 counts
  // from the signature, so must brink's checks, or the root's damaged heap (a 2.3 GB data segment)
  // passes them and libhdf5 spends 4.5 GB and 50 s on it.
  expect_input_error([&] { read_particles(data / "fuzz_hdf5_stored_base.h5"); },
                     {"fuzz_hdf5_stored_base.h5", "the root group: the local heap at byte 680"});
  // libhdf5 1.10.8 itself crashes on these (a null read in H5Dread of a damaged contiguous layout, a
  // division by zero in H5Dopen2 for a chunk of size 0): the reader's child process takes the signal.
  expect_input_error([&] { read_particles(data / "fuzz_hdf5_contiguous_read.h5"); },
                     {"fuzz_hdf5_contiguous_read.h5", "libhdf5 crashed reading it", "a damaged file"});
  expect_input_error([&] { read_particles(data / "fuzz_hdf5_chunk_divide_by_zero.h5"); },
                     {"fuzz_hdf5_chunk_divide_by_zero.h5", "libhdf5 crashed reading it", "a damaged file"});
  // fuzz_hdf5_outside's find: a dataset's layout message read from a damaged global heap (a memcpy
  // from a bad address inside H5HG_read, under H5Dopen2).
  expect_input_error([&] { read_particles(data / "fuzz_hdf5_global_heap_read.h5"); },
                     {"fuzz_hdf5_global_heap_read.h5", "libhdf5 crashed reading it", "a damaged file"});
}

// The isolation is the reader's option: in the caller's process the same particles come back.
TEST(Hdf5Reader, IsolationIsAnOptionOfTheReader) {
  ScratchDir dir;
  write_fluid(dir / "run_100.hdf5", {0.25, 0, 0});
  ReadOptions in_process;
  in_process.hdf5_isolation = ReadOptions::Isolation::in_process;
  const ParticleData isolated = read_particles(dir / "run_100.hdf5");
  const ParticleData direct = read_particles(dir / "run_100.hdf5", in_process);
  EXPECT_EQ(direct.coordinates, isolated.coordinates);
  EXPECT_EQ(describe_attributes(direct).size(), describe_attributes(isolated).size());
  EXPECT_EQ(find_attribute(direct, "gid")->get<std::uint32_t>(2), 4000000000u);
}

// In process, the file libhdf5 crashes on takes the caller down instead of becoming an InputError,
// which shows that no child process ran. No scratch folder here: the death test's child reruns the
// test from its start and dies, so it would leave one behind in /tmp on every run.
TEST(Hdf5Reader, InProcessReadRunsNoChild) {
  ReadOptions in_process;
  in_process.hdf5_isolation = ReadOptions::Isolation::in_process;
  const char* root = std::getenv("BRINK_SOURCE_DIR");
  ASSERT_NE(root, nullptr) << "BRINK_SOURCE_DIR is not set";
  const std::filesystem::path crash =
      std::filesystem::path(root) / "tests/io/data/fuzz_hdf5_contiguous_read.h5";
  if (std::getenv("BRINK_IN_PROCESS")) GTEST_SKIP() << "BRINK_IN_PROCESS is set: every read is in process";
  expect_input_error([&] { read_particles(crash); }, {"libhdf5 crashed reading it"});
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_DEATH(read_particles(crash, in_process), "");
}

// A fuzzed file's defect, rebuilt from a valid file: the version 0 superblock points at a driver
// information block whose declared size (2 GB) runs past the end. libhdf5 would zero-fill a buffer of
// that size before any check; brink refuses from the superblock alone.
TEST(Hdf5Reader, DriverInformationBlockPastTheEndIsRefusedBeforeOpening) {
  ScratchDir dir;
  const std::filesystem::path path = dir / "driver.h5";
  std::string bytes = write_two_particles(path);
  // Version 0: four 8-byte addresses from byte 24; the fourth is the driver information block's.
  const std::uint64_t block = bytes.size();
  for (int i = 0; i < 8; ++i) bytes[24 + 3 * 8 + i] = static_cast<char>(block >> (8 * i) & 0xff);
  std::string header(16, '\0');
  const std::uint32_t declared = 0x7800006b;
  for (int i = 0; i < 4; ++i) header[4 + i] = static_cast<char>(declared >> (8 * i) & 0xff);
  write_file(path, bytes + header);
  expect_input_error([&] { read_particles(path); },
                     {"driver.h5", "driver information block at byte", "declares 2013266027 bytes"});
}

// A fuzz find's defect (the "infinite loop closing library"), rebuilt from a valid file: an
// object header declares more bytes than the file has. libhdf5 1.10.8 refuses it, but its error path
// leaks 424 bytes for good (LeakSanitizer reports it under make sanitize; the release CLI printed
// "HDF5: infinite loop closing library" at exit). brink checks each header before libhdf5 loads it:
// the root group's from the superblock, the others through their links.
TEST(Hdf5Reader, ObjectHeaderPastTheEndIsRefusedBeforeLibhdf5LoadsIt) {
  ScratchDir dir;
  const std::filesystem::path path = dir / "header.h5";
  const std::string valid = write_two_particles(path);
  // Where libhdf5 put each object's header.
  const auto header_of = [&](const char* object) {
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    H5O_info_t info;
    const herr_t status = H5Oget_info_by_name2(file, object, &info, H5O_INFO_BASIC, H5P_DEFAULT);
    H5Fclose(file);
    return status < 0 ? std::uint64_t{0} : static_cast<std::uint64_t>(info.addr);
  };
  const std::uint64_t root = header_of("/"), x = header_of("/particles/fluid/arrays/x");
  // Version 0 superblock: four addresses from byte 24, then the root's link name offset and header.
  std::uint64_t root_entry = 0;
  for (int i = 7; i >= 0; --i)
    root_entry = root_entry << 8 | static_cast<unsigned char>(valid[24 + 5 * 8 + i]);
  EXPECT_EQ(root_entry, root);
  const struct {
    std::uint64_t at;
    const char* message;
  } cases[] = {{root, "HDF5 superblock: the root group: the object header at byte"},
               {x, "/particles/fluid/arrays/x: the object header at byte"}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.message);
    ASSERT_GT(c.at, 0u);
    ASSERT_LT(c.at + 16, valid.size());
    ASSERT_EQ(valid[c.at], '\x01') << "not a version 1 object header";
    // Its header size (4 bytes at +8) gets the fuzzed file's two 0xff bytes: past the file's end.
    std::string bytes = valid;
    bytes[c.at + 10] = '\xff';
    bytes[c.at + 11] = '\xff';
    write_file(path, bytes);
    expect_input_error([&] { read_particles(path); }, {"header.h5", c.message, "more than the file holds"});
    EXPECT_EQ(H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL), 0);
  }
  // The same through the superblock's end of file address (the "EOA" libhdf5 checks headers against),
  // cut to end inside y's header, the last object written: the file is longer, libhdf5 reads to the EOA.
  const std::uint64_t y = header_of("/particles/fluid/arrays/y");
  ASSERT_GT(y, x);
  std::string bytes = valid;
  const std::uint64_t eoa = y + 20;
  for (int i = 0; i < 8; ++i) bytes[24 + 2 * 8 + i] = static_cast<char>(eoa >> (8 * i) & 0xff);
  write_file(path, bytes);
  expect_input_error(
      [&] { read_particles(path); },
      {"header.h5", "/particles/fluid/arrays/y: the object header at byte", "more than the file holds"});
  EXPECT_EQ(H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL), 0);
}

// A fuzz find's defect (tests/io/data/fuzz_hdf5_heap_data_size.h5), rebuilt from a valid file: a group's
// local heap declares a data segment of 2^64 - 1 bytes, or one that starts past the end of the file.
// libhdf5 1.10.8 copies that segment unchecked (a memcpy of size -1 that corrupted the C heap: the
// release CLI aborted). Every group brink opens has its heap checked first, whichever it is.
TEST(Hdf5Reader, LocalHeapPastTheEndIsRefusedBeforeLibhdf5LoadsIt) {
  ScratchDir dir;
  const std::filesystem::path path = dir / "heap.h5";
  const std::string valid = write_two_particles(path);
  // A local heap: "HEAP", version 0, 3 reserved bytes, data segment size (8), free list offset (8), data
  // segment address (8). The root, /particles, /particles/fluid and its arrays group each have one.
  std::vector<std::size_t> heaps;
  for (std::size_t at = valid.find("HEAP"); at != std::string::npos; at = valid.find("HEAP", at + 1))
    heaps.push_back(at);
  ASSERT_EQ(heaps.size(), 4u);
  const auto set_u64 = [](std::string& bytes, std::size_t at, std::uint64_t value) {
    for (int i = 0; i < 8; ++i) bytes[at + i] = static_cast<char>(value >> (8 * i) & 0xff);
  };
  for (const std::size_t heap : heaps) {
    SCOPED_TRACE(heap);
    const std::string message = "the local heap at byte " + std::to_string(heap) + " declares a data segment";
    std::string bytes = valid;
    set_u64(bytes, heap + 8, ~std::uint64_t{0});
    write_file(path, bytes);
    expect_input_error([&] { read_particles(path); }, {"heap.h5", message, "past the end of the file"});
    bytes = valid;
    set_u64(bytes, heap + 24, valid.size());
    write_file(path, bytes);
    expect_input_error([&] { read_particles(path); }, {"heap.h5", message, "past the end of the file"});
    EXPECT_EQ(H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL), 0);
  }
}

}  // namespace
}  // namespace brink::io::test
