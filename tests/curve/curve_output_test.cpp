// Curve files: VTK's own readers (python3-vtk9) read the .vtk and .vtp back with every curve closed and
// the same areas; SVG is well formed; a failed write leaves no file.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "brink/curve.hpp"
#include "brink/error.hpp"
#include "curve_support.hpp"

namespace brink {
namespace {

namespace fs = std::filesystem;

// A disk with a hole and a second droplet: three curves, one a hole.
CurveSet sample() {
  test::Oriented2d d = test::ring_annulus(0.5, 1.0, 10);
  const test::Oriented2d e = test::ring_disk(2.5, 0.0, 0.5, 10);
  d.xy.insert(d.xy.end(), e.xy.begin(), e.xy.end());
  d.boundary.insert(d.boundary.end(), e.boundary.begin(), e.boundary.end());
  d.normals.insert(d.normals.end(), e.normals.begin(), e.normals.end());
  CurveOptions o;
  o.rho = 0.1;
  o.offset = 0.0;
  return reconstruct_curves(d.xy, d.boundary, d.normals, o);
}

fs::path scratch(const char* name) {
  const fs::path dir = fs::temp_directory_path() / ("brink_curve_output_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

std::string run(const std::string& command, int& status) {
  std::string out;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) {
    status = -1;
    return out;
  }
  std::array<char, 4096> buffer;
  while (std::fgets(buffer.data(), buffer.size(), pipe)) out += buffer.data();
  status = ::pclose(pipe);
  return out;
}

TEST(CurveOutput, VtkReaderReadsBothFormatsBack) {
  const CurveSet set = sample();
  ASSERT_EQ(set.curves.size(), 3u);
  const fs::path vtk = scratch("curves.vtk"), vtp = scratch("curves.vtp");
  write_curves(set, vtk);
  write_curves(set, vtp);
  const char* root = std::getenv("BRINK_SOURCE_DIR");
  const fs::path script = fs::path(root ? root : ".") / "tests/curve/read_curves.py";
  int status = 0;
  const std::string out =
      run("/usr/bin/python3 " + script.string() + " " + vtk.string() + " " + vtp.string(), status);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 3) GTEST_SKIP() << "python3-vtk9 is not installed";
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << out;
  std::istringstream lines(out);
  for (int file = 0; file < 2; ++file) {
    std::size_t points = 0, cells = 0, closed = 0, holes = 0;
    ASSERT_TRUE(lines >> points >> cells >> closed >> holes) << out;
    EXPECT_EQ(points, set.point_count());
    EXPECT_EQ(cells, 3u);
    EXPECT_EQ(closed, 3u);
    EXPECT_EQ(holes, 1u);
    for (const Curve& c : set.curves) {
      double area = 0.0;
      ASSERT_TRUE(lines >> area);
      EXPECT_DOUBLE_EQ(area, c.signed_area);  // shortest round-trip decimals
    }
  }
  fs::remove_all(vtk.parent_path());
}

TEST(CurveOutput, SvgHasOnePathWithEveryCurve) {
  const CurveSet set = sample();
  const fs::path svg = scratch("curves.svg");
  const std::vector<double> particles = {0.0, 0.0, 1.0, 1.0};
  const std::vector<std::uint8_t> flags = {0, 1};
  SvgOptions o;
  o.coordinates = particles;
  o.is_boundary = flags;
  write_curves(set, svg, o);
  std::ifstream in(svg);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text.rfind("<?xml", 0), 0u);
  EXPECT_NE(text.find("</svg>"), std::string::npos);
  std::size_t moves = 0, circles = 0;
  for (std::size_t p = text.find(" d=\""); p < text.size() && text[p] != '/'; ++p) moves += text[p] == 'M';
  for (std::size_t p = 0; (p = text.find("<circle", p)) != std::string::npos; ++p) ++circles;
  EXPECT_EQ(moves, 3u);
  EXPECT_EQ(circles, 2u);
  EXPECT_NE(text.find("#d62728"), std::string::npos);  // the boundary particle
  fs::remove_all(svg.parent_path());
}

TEST(CurveOutput, BadTargetsLeaveNoFile) {
  const CurveSet set = sample();
  EXPECT_THROW(write_curves(set, "curves.obj"), InputError);
  EXPECT_THROW(write_curves(set, "/nonexistent-dir/curves.vtk"), InputError);
  const fs::path svg = scratch("bad.svg");
  SvgOptions o;
  const std::vector<double> odd = {1.0, 2.0, 3.0};
  o.coordinates = odd;
  EXPECT_THROW(write_curves(set, svg, o), InputError);
  EXPECT_FALSE(fs::exists(svg));
  EXPECT_TRUE(fs::is_empty(svg.parent_path()));  // no temporary left either
  fs::remove_all(svg.parent_path());
}

}  // namespace
}  // namespace brink
