// No output replaces a file the run reads (issue 27): the overwrite check once compared the outputs
// with the inputs as given and missed the pieces of a .pvtu, the frames of a .pvd, the --times file
// and a .pvd input named by a pattern. Each case must end in exit 1 naming both files, with the file
// read unchanged and nothing written.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "cli/cli_support.hpp"

namespace brink {
namespace {

std::string lattice() {
  std::string text;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < 5; ++k) {
        char line[32];
        std::snprintf(line, sizeof line, "%d %d %d\n", i, j, k);
        text += line;
      }
  return text;
}

// A .pvtu index listing one piece, `source` (relative to the index).
std::string pvtu(const std::string& source) {
  std::string text =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"PUnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
      "  <PUnstructuredGrid GhostLevel=\"0\">\n"
      "    <PPoints><PDataArray type=\"Float64\" NumberOfComponents=\"3\"/></PPoints>\n"
      "    <Piece Source=\"";
  text.append(source);
  text.append("\"/>\n  </PUnstructuredGrid>\n</VTKFile>\n");
  return text;
}

// A .pvd collection of one frame, `file` (relative to the .pvd).
std::string pvd(const std::string& file) {
  std::string text =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\"><Collection>"
      "<DataSet timestep=\"0\" file=\"";
  text.append(file);
  text.append("\"/></Collection></VTKFile>\n");
  return text;
}

// A scratch folder with in.xyz and the .vtu `piece` made from it.
class Overwrite : public ::testing::Test {
 protected:
  void make_piece(const std::string& piece) {
    dir_.write("in.xyz", lattice());
    std::filesystem::create_directories((dir_ / piece).parent_path());
    const auto r = dir_.brink("detect in.xyz -o " + piece + " --rho 1 -q");
    ASSERT_EQ(r.code, 0) << r.err;
  }

  // `args` is refused with `message`, and leaves every file in the folder as it was.
  void expect_refused(const std::string& args, const std::string& message) {
    std::vector<std::pair<std::string, std::string>> before;
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir_.path()))
      if (e.is_regular_file()) before.emplace_back(e.path().string(), test::slurp(e.path()));
    const auto r = dir_.brink(args);
    EXPECT_EQ(r.code, 1) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << "\nstderr: " << r.err;
    std::vector<std::pair<std::string, std::string>> after;
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir_.path()))
      if (e.is_regular_file()) after.emplace_back(e.path().string(), test::slurp(e.path()));
    std::sort(before.begin(), before.end());
    std::sort(after.begin(), after.end());
    EXPECT_TRUE(before == after) << args << ": a file was written, changed or removed";
  }

  test::Scratch dir_;
};

TEST_F(Overwrite, PieceOfAPvtuInput) {
  make_piece("f.vtu");
  dir_.write("q.pvtu", pvtu("f.vtu"));
  const std::string refused = "f.vtu: refusing to overwrite an input file (piece f.vtu of q.pvtu)";
  expect_refused("detect q.pvtu -o f.vtu --rho 1", refused);
  expect_refused("detect q.pvtu -o f.vtu --format pvtu --rho 1", refused);
  expect_refused("detect q.pvtu -o o.vtu --viewpoints f.vtu --rho 1", refused);
  expect_refused("eval q.pvtu -o f.vtu --rho 1", refused);
  // Another name of the same file: compared by identity, not by name.
  std::filesystem::create_hard_link(dir_ / "f.vtu", dir_ / "g.vtu");
  expect_refused("detect q.pvtu -o g.vtu --rho 1",
                 "g.vtu: refusing to overwrite an input file (piece f.vtu of q.pvtu)");
  // An output elsewhere is written as before.
  EXPECT_EQ(dir_.brink("detect q.pvtu -o o.vtu --rho 1 -q").code, 0);
}

TEST_F(Overwrite, PiecesAPvtuOutputWritesOrRemoves) {
  make_piece("p/p_0.vtu");
  std::filesystem::copy_file(dir_ / "p/p_0.vtu", dir_ / "p/p_3.vtu");
  dir_.write("r.pvtu", pvtu("p/p_0.vtu"));
  expect_refused("detect r.pvtu -o p.pvtu --rho 1",
                 "p/p_0.vtu: refusing to overwrite an input file (piece p/p_0.vtu of r.pvtu)");
  // p.pvtu's run removes the pieces of an earlier run at more ranks: p/p_3.vtu is one.
  dir_.write("s.pvtu", pvtu("p/p_3.vtu"));
  expect_refused("detect s.pvtu -o p.pvtu --rho 1", "p.pvtu: refusing to write it");
}

TEST_F(Overwrite, TimesFile) {
  dir_.write("in.xyz", lattice());
  dir_.write("in.txt", "0.5\n");
  expect_refused("detect in.xyz --times in.txt --output-dir . --output-format txt --rho 1",
                 "in.txt: refusing to overwrite an input file (the --times file in.txt)");
}

TEST_F(Overwrite, PvdInputNamedByAPattern) {
  make_piece("d/a.vtu");
  std::filesystem::create_directories(dir_ / "e");
  dir_.write("e/run_0.pvd", pvd("../d/a.vtu"));
  expect_refused("detect 'e/run_{}.pvd' --output-dir e --rho 1",
                 "e/run_0.pvd: refusing to overwrite an input file (the input e/run_0.pvd)");
}

TEST_F(Overwrite, PieceOfAPvtuFrameOfAPvd) {
  make_piece("f.vtu");
  dir_.write("q.pvtu", pvtu("f.vtu"));
  dir_.write("c.pvd", pvd("q.pvtu"));
  expect_refused("detect c.pvd -o f.vtu --rho 1",
                 "f.vtu: refusing to overwrite an input file (piece f.vtu of q.pvtu, a frame of c.pvd)");
}

}  // namespace
}  // namespace brink
