// brink built without HDF5 (BRINK_WITH_HDF5=OFF; hdf5_reader_test.cpp runs otherwise): every way into
// the PySPH HDF5 reader is an InputError that names the file, what is missing and how to get it.
#include <algorithm>

#include "brink/features.hpp"
#include "io/partial_read.hpp"
#include "io_test_support.hpp"

namespace brink::io::test {
namespace {

constexpr std::string_view kWithout =
    ": this brink was built without HDF5 (.h5 .hdf5 input, PySPH): rebuild with libhdf5-dev installed "
    "(BRINK_WITH_HDF5=ON)";

TEST(Hdf5Off, FeaturesSayHdf5IsOff) {
  EXPECT_FALSE(has_feature("hdf5"));
  const auto all = features();
  const auto it =
      std::find_if(all.begin(), all.end(), [](const Feature& f) { return f.name == std::string("hdf5"); });
  ASSERT_NE(it, all.end());
  EXPECT_FALSE(it->built);
  EXPECT_STREQ(it->package, "libhdf5-dev");
}

TEST(Hdf5Off, ReadingNamesTheFileAndWhatIsMissing) {
  ScratchDir dir;
  // A real HDF5 signature: the file is refused for the build, not for its contents.
  write_file(dir / "f.hdf5", std::string("\x89HDF\r\n\x1a\n", 8) + std::string(100, '\0'));
  write_file(dir / "f.h5", "anything");
  write_file(dir / "frame.bin", "anything");
  const std::string hdf5 = (dir / "f.hdf5").string(), h5 = (dir / "f.h5").string();
  expect_input_error([&] { read_particles(dir / "f.hdf5"); }, {hdf5 + std::string(kWithout)});
  expect_input_error([&] { read_particles(dir / "f.h5"); }, {h5 + std::string(kWithout)});
  expect_input_error([&] { read_particles(dir / "frame.bin", format_option("hdf5")); },
                     {(dir / "frame.bin").string() + std::string(kWithout)});
  // The shares MPI ranks read go through the same entry points.
  expect_input_error([&] { hdf5_shape(dir / "f.hdf5", {}); }, {hdf5 + std::string(kWithout)});
  expect_input_error([&] { read_hdf5_range(dir / "f.hdf5", 0, 1, {}); }, {hdf5 + std::string(kWithout)});
}

TEST(Hdf5Off, AMissingFileIsStillReportedAsMissing) {
  ScratchDir dir;
  expect_input_error([&] { read_particles(dir / "absent.h5"); }, {"absent.h5", "No such file"});
}

}  // namespace
}  // namespace brink::io::test
