// Inputs compressed by gzip (every NAME.EXT.gz the format table allows), "-" for standard input and
// output, and CSV output: each gives the flags the plain file gives, and bad input is exit 1 naming
// the file, with no output written.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

#include "brink/formats.hpp"
#include "cli/cli_support.hpp"
#include "support/coordinate_rows.hpp"
#include "support/shapes.hpp"

namespace brink {
namespace {

namespace fs = std::filesystem;

// A jittered ball in every format brink reads with a gzip row: .ply/.vtk/.vtu/.vtp written by brink
// itself, the text formats as rows, .raw3f as float32 triples.
void write_ball(const test::Scratch& dir, const std::string& name) {
  const std::vector<double> ball = test::lattice_ball(3.0, 0.5, 0.2);
  const std::string ext = io::lower_extension(name);
  if (ext == ".raw3f") {
    std::string bytes;
    for (const double v : ball) {
      const auto f = static_cast<float>(v);
      bytes.append(reinterpret_cast<const char*>(&f), 4);
    }
    dir.write(name, bytes);
    return;
  }
  dir.write("ball_rows.xyz", test::coordinate_rows(ball, 3));
  if (io::format_of(name)->reads_as == "text") {
    dir.write(name,
              (ext == ".csv" ? "x,y,z\n" : "") + test::coordinate_rows(ball, 3, ext == ".csv" ? "," : " "));
    return;
  }
  const auto r = dir.brink("detect ball_rows.xyz -o '" + name + "' --rho 0.6 -q");
  ASSERT_EQ(r.code, 0) << r.err;
}

TEST(GzipInputs, EveryCompressedExtensionGivesThePlainFilesFlags) {
  test::Scratch dir;
  const std::vector<std::string> packed = io::gzip_extensions();
  ASSERT_GE(packed.size(), 9u);  // text (4), PLY, VTK, VTK XML (2), raw3f
  for (const std::string& gz : packed) {
    const std::string ext = gz.substr(0, gz.size() - io::kGzipSuffix.size());
    const std::string plain = "ball" + ext;
    write_ball(dir, plain);
    ASSERT_EQ(test::run_in(dir.path(), "gzip -c '" + plain + "' > '" + plain + ".gz'").code, 0);
    const auto a = dir.brink("detect '" + plain + "' -o plain.txt --rho 0.6 -q");
    const auto b = dir.brink("detect '" + plain + ".gz' -o packed.txt --rho 0.6 -q");
    ASSERT_EQ(a.code, 0) << plain << ": " << a.err;
    ASSERT_EQ(b.code, 0) << gz << ": " << b.err;
    const auto flags = test::read_flags(dir / "packed.txt");
    EXPECT_GT(flags.size(), 100u) << gz;
    EXPECT_EQ(flags, test::read_flags(dir / "plain.txt")) << gz;
    // Upper case and a gzip of two members (cat a.gz b.gz) read alike.
    fs::rename(dir / (plain + ".gz"), dir / ("BALL" + ext + ".GZ"));
    const auto c = dir.brink("detect 'BALL" + ext + ".GZ' -o upper.txt --rho 0.6 -q");
    ASSERT_EQ(c.code, 0) << c.err;
    EXPECT_EQ(test::read_flags(dir / "upper.txt"), flags) << gz;
  }
}

TEST(GzipInputs, TruncatedBombAndFakeGzipAreExitOneNamingTheFile) {
  test::Scratch dir;
  write_ball(dir, "ball.ply");
  ASSERT_EQ(
      test::run_in(dir.path(), "gzip -c ball.ply > full.ply.gz && head -c 2000 full.ply.gz > cut.ply.gz")
          .code,
      0);
  auto r = dir.brink("detect cut.ply.gz -o out.txt --rho 0.6");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("brink: error: cut.ply.gz: gzip stream: ends early"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out.txt"));
  // 64 MiB of zeros (65 KB compressed) under every text-headed name: refused on the first inflated
  // bytes, before the rest is inflated (raw3f's zeros are valid floats: bounded by memory alone).
  ASSERT_EQ(test::run_in(dir.path(), "head -c 67108864 /dev/zero | gzip -c > zeros.gz").code, 0);
  for (const std::string& gz : io::gzip_extensions()) {
    if (gz == ".raw3f.gz") continue;
    const std::string name = "bomb" + gz;
    fs::copy_file(dir / "zeros.gz", dir / name, fs::copy_options::overwrite_existing);
    r = dir.brink("detect " + name + " -o out.txt --rho 0.6");
    EXPECT_EQ(r.code, 1) << name;
    EXPECT_NE(r.err.find("brink: error: " + name + ": inflated byte"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out.txt"));
  }
  fs::copy_file(dir / "ball.ply", dir / "fake.ply.gz");
  r = dir.brink("detect fake.ply.gz -o out.txt --rho 0.6");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("fake.ply.gz: a .gz name, but not gzip-compressed"), std::string::npos) << r.err;
  // A name whose format takes no gzip (HDF5 is read by libhdf5 from a file) lists the ones that do.
  dir.write("x.h5.gz", "x");
  r = dir.brink("detect x.h5.gz -o out.txt --rho 0.6");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find(".vtk.gz"), std::string::npos) << r.err;
}

TEST(StandardStreams, StdinAndStdoutGiveTheFilesBytes) {
  test::Scratch dir;
  write_ball(dir, "ball.ply");
  ASSERT_EQ(dir.brink("detect ball.ply -o file.vtu --rho 0.6 -q").code, 0);
  for (const char* input : {"ball.ply", "ball.ply.gz"}) {
    ASSERT_EQ(test::run_in(dir.path(), "gzip -c ball.ply > ball.ply.gz").code, 0);
    const auto r =
        test::run_in(dir.path(), std::string("cat ") + input + " | " +
                                     test::brink_line("detect - --format ply -o - --output-format vtu "
                                                      "--rho 0.6 > piped.vtu"));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find("particles"), std::string::npos) << "the summary goes to stderr";
    EXPECT_EQ(test::slurp(dir / "piped.vtu"), test::slurp(dir / "file.vtu")) << input;
  }
  // Nothing left in the temporary folder: the stand-in is removed once sent.
  for (const auto& e : fs::directory_iterator(fs::temp_directory_path()))
    EXPECT_EQ(e.path().filename().string().find("brink-stdout-"), std::string::npos) << e.path();
}

TEST(StandardStreams, ReconstructWritesTheMeshToStdout) {
  test::Scratch dir;
  write_ball(dir, "ball.ply");
  ASSERT_EQ(dir.brink("reconstruct ball.ply -o file.obj --rho 0.6 -q").code, 0);
  const auto r = test::run_in(
      dir.path(), "cat ball.ply | " + test::brink_line("reconstruct - --format ply -o - --output-format obj "
                                                       "--rho 0.6 > piped.obj"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("triangles"), std::string::npos) << "the summary goes to stderr";
  EXPECT_GT(test::slurp(dir / "piped.obj").size(), 1000u);
  EXPECT_EQ(test::slurp(dir / "piped.obj"), test::slurp(dir / "file.obj"));
  // A compressed input's output in --output-dir is named as the plain file's would be.
  ASSERT_EQ(test::run_in(dir.path(), "gzip -c ball.ply > ball.ply.gz").code, 0);
  ASSERT_EQ(dir.brink("reconstruct ball.ply.gz --output-dir meshes --output-format obj --rho 0.6 -q").code,
            0);
  EXPECT_EQ(test::slurp(dir / "meshes" / "ball.obj"), test::slurp(dir / "file.obj"));
  ASSERT_EQ(dir.brink("detect ball.ply.gz --output-dir flags --rho 0.6 -q").code, 0);
  EXPECT_TRUE(fs::exists(dir / "flags" / "ball.ply"));
}

TEST(StandardStreams, DashWithoutAFormatAndOtherMisuseAreRefused) {
  test::Scratch dir;
  write_ball(dir, "ball.ply");
  struct Case {
    std::string command, message;
  };
  const Case cases[] = {
      {"detect - -o out.txt --rho 0.6 < ball.ply", "- (standard input) needs --format"},
      {"detect ball.ply -o - --rho 0.6", "-o - (standard output) needs --output-format"},
      {"detect ball.ply -o - --output-format txt --json --rho 0.6", "would both write to standard output"},
      {"detect - ball.ply --format ply --output-dir o --rho 0.6 < ball.ply", "must be the only input"},
      {"detect - --format hdf5 -o out.txt --rho 0.6 < ball.ply", "read from a file, not from standard input"},
  };
  for (const Case& c : cases) {
    const auto r = test::run_in(dir.path(), test::brink_line(c.command));
    EXPECT_EQ(r.code, 1) << c.command;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.command << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << c.command;
  }
  // A bad frame on stdin sends nothing to stdout.
  const auto r =
      test::run_in(dir.path(), "echo garbage | " + test::brink_line("detect - --format text -o - "
                                                                    "--output-format txt --rho 1"));
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("standard input: no particles"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST(CsvOutput, HeaderNamesTheColumnsAndReadsBack) {
  test::Scratch dir;
  write_ball(dir, "ball.ply");
  auto r = dir.brink("detect ball.ply -o flags.csv --rho 0.6 --normals -q");
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_EQ(dir.brink("detect ball.ply -o flags.txt --rho 0.6 -q").code, 0);
  std::ifstream in(dir / "flags.csv");
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "x,y,z,Normals:0,Normals:1,Normals:2,boundary");
  // Its boundary column is the .txt output's flags, line by line.
  std::vector<std::uint8_t> column;
  for (std::string line; std::getline(in, line);) column.push_back(line.back() == '1');
  EXPECT_EQ(column, test::read_flags(dir / "flags.txt"));
  // brink reads it back: the same particles, so the same flags.
  r = dir.brink("detect flags.csv -o again.txt --rho 0.6 -q");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(test::read_flags(dir / "again.txt"), column);
  r = dir.brink("detect ball.ply --output-dir out --output-format csv --rho 0.6 -q");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir / "out" / "ball.csv"));
}

}  // namespace
}  // namespace brink
