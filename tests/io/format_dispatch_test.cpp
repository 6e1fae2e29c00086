// Choosing the format: extensions, explicit names, and the errors for files that cannot be read.
#include <cctype>
#include <string>
#include <vector>

#include "brink/features.hpp"
#include "ply_fixtures.hpp"

namespace brink::io::test {
namespace {

TEST(FormatDispatch, ExtensionsChooseTheReaderInAnyCase) {
  ScratchDir dir;
  for (const char* name : {"a.xyz", "a.txt", "a.dat", "a.csv", "A.TXT"}) {
    write_file(dir / name, "1 2 3\n");
    EXPECT_EQ(read_particles(dir / name).size(), 1u) << name;
  }
  write_file(dir / "B.PLY", ply_fixture(PlyEncoding::ascii));
  EXPECT_EQ(read_particles(dir / "B.PLY").size(), 3u);
}

TEST(FormatDispatch, ExplicitFormatOverridesTheExtension) {
  ScratchDir dir;
  write_file(dir / "cloud.bin", ply_fixture(PlyEncoding::little));
  EXPECT_EQ(read_particles(dir / "cloud.bin", format_option("ply")).size(), 3u);
  write_file(dir / "frame.ply", "1 2\n");
  EXPECT_EQ(read_particles(dir / "frame.ply", format_option("text")).dim, 2);
  ParticleData data;
  data.dim = 2;
  data.coordinates = {1, 2};
  write_particles(dir / "result.bin", data, {}, write_format_option("vtk"));
  EXPECT_TRUE(read_file(dir / "result.bin").starts_with("# vtk DataFile"));
}

// output_format, which the CLI checks its outputs with before any work, names what write_particles
// writes by the extension: the same bytes as asking for that format by name, in any case.
TEST(FormatDispatch, OutputFormatNamesWhatWriteParticlesWritesByExtension) {
  ScratchDir dir;
  ParticleData data;
  data.dim = 3;
  data.coordinates = {1, 2, 3, 4.5, 5, 6};
  const std::vector<std::uint8_t> flags{0, 1};
  const LabelColumn label{"boundary", flags};
  const std::vector<std::string> extensions = output_extensions();
  ASSERT_EQ(extensions.size(), 10u);  // .csv among them
  for (const std::string& ext : extensions) {
    const std::string format = output_format("p" + ext);
    ASSERT_FALSE(format.empty()) << ext;
    std::string upper = ext;
    for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    EXPECT_EQ(output_format("dir/P" + upper), format) << ext;
    write_particles(dir / ("by_extension" + ext), data, {&label, 1});
    write_particles(dir / "by_name.bin", data, {&label, 1}, write_format_option(format));
    EXPECT_EQ(read_file(dir / ("by_extension" + ext)), read_file(dir / "by_name.bin")) << ext;
  }
  for (const char* name : {"p.dat", "p.h5", "p.pvd", "p.gz", "p", "p.ply.bak"}) {
    EXPECT_EQ(output_format(name), "") << name;
    expect_input_error(
        [&] {
          write_particles(dir / name, data, {&label, 1});
        },
        {name, "unknown output extension"});
  }
}

TEST(FormatDispatch, UnknownExtensionsAndFormatsAreInputErrors) {
  ScratchDir dir;
  write_file(dir / "p.foo", "1 2\n");
  expect_input_error([&] { read_particles(dir / "p.foo"); }, {"p.foo", "unknown file extension '.foo'"});
  expect_input_error([&] { read_particles(dir / "p.foo", format_option("obj")); },
                     {"p.foo", "unknown input format 'obj'"});
  ParticleData data;
  data.dim = 2;
  data.coordinates = {1, 2};
  expect_input_error([&] { write_particles(dir / "out.dat", data, {}); },
                     {"out.dat", "unknown output extension '.dat'"});
  expect_input_error([&] { write_particles(dir / "out.ply", data, {}, write_format_option("h5")); },
                     {"out.ply", "unknown output format 'h5'"});
}

TEST(FormatDispatch, MissingEmptyAndDirectoryInputsAreInputErrors) {
  ScratchDir dir;
  expect_input_error([&] { read_particles(dir / "absent.ply"); }, {"absent.ply", "No such file"});
  std::vector<std::string> empties = {"empty.ply", "empty.vtk", "empty.xyz"};
  if (has_feature("hdf5")) empties.push_back("empty.h5");  // without HDF5 the build is refused first
  for (const std::string& name : empties) {
    write_file(dir / name, "");
    expect_input_error([&] { read_particles(dir / name); }, {name, "empty file"});
  }
  std::filesystem::create_directory(dir / "folder.txt");
  expect_input_error([&] { read_particles(dir / "folder.txt"); }, {"folder.txt", "directory"});
}

TEST(FormatDispatch, DimensionMustBeZeroTwoOrThree) {
  ScratchDir dir;
  write_file(dir / "p.txt", "1 2 3\n");
  expect_input_error([&] { read_particles(dir / "p.txt", dim_option(4)); }, {"p.txt", "dimension 4"});
}

}  // namespace
}  // namespace brink::io::test
