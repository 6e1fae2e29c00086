// brink built without libzip (BRINK_WITH_NPZ=OFF; npz_reader_test.cpp runs otherwise): .npz input is
// an InputError that names the file, what is missing and how to get it.
#include "brink/features.hpp"
#include "io_test_support.hpp"

namespace brink::io::test {
namespace {

constexpr std::string_view kWithout =
    ": this brink was built without libzip (.npz input, numpy and PySPH): rebuild with libzip-dev "
    "installed (BRINK_WITH_NPZ=ON)";

TEST(NpzOff, ReadingNamesTheFileAndWhatIsMissing) {
  EXPECT_FALSE(has_feature("npz"));
  ScratchDir dir;
  write_file(dir / "dump.npz", std::string("PK\x05\x06", 4) + std::string(18, '\0'));  // an empty zip
  write_file(dir / "dump.bin", "anything");
  expect_input_error([&] { read_particles(dir / "dump.npz"); },
                     {(dir / "dump.npz").string() + std::string(kWithout)});
  expect_input_error([&] { read_particles(dir / "dump.bin", format_option("npz")); },
                     {(dir / "dump.bin").string() + std::string(kWithout)});
}

TEST(NpzOff, MissingAndEmptyFilesAreStillReportedAsSuch) {
  ScratchDir dir;
  expect_input_error([&] { read_particles(dir / "absent.npz"); }, {"absent.npz", "No such file"});
  write_file(dir / "empty.npz", "");
  expect_input_error([&] { read_particles(dir / "empty.npz"); }, {"empty.npz: empty file"});
}

}  // namespace
}  // namespace brink::io::test
