// brink reconstruct through the binary: one frame, a sequence with one summary line per frame, the
// colour-field baseline, and bad input exiting 1 without an output file.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "brink/features.hpp"
#include "cli/cli_support.hpp"
#include "support/shapes.hpp"

namespace brink {
namespace {

using test::xyz;

// Runs brink in the scratch folder with $BRINK_POISSON_MODULE set.
test::Run with_module(const test::Scratch& dir, const std::string& module, const std::string& args) {
  return test::run_in(dir.path(), "BRINK_POISSON_MODULE='" + module + "' " + test::brink_line(args));
}

std::size_t lines(const std::string& s) {
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

TEST(ReconstructCli, OneFrameWritesAClosedSurface) {
  test::Scratch dir;
  dir.write("ball.xyz", xyz(test::lattice_ball(5.0, 1.0, 0.2)));
  const test::Run r = dir.brink("reconstruct ball.xyz -o ball.ply --rho 1.5");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("closed manifold, 1 component"), std::string::npos) << r.out;
  EXPECT_EQ(test::slurp(dir / "ball.ply").rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
}

TEST(ReconstructCli, SequenceGivesOneLinePerFrame) {
  test::Scratch dir;
  const auto ball = test::lattice_ball(4.0, 1.0, 0.2);
  for (int f = 0; f < 3; ++f) dir.write("frame" + std::to_string(f) + ".xyz", xyz(ball, 3.0 * f));
  const test::Run r = dir.brink(
      "reconstruct frame0.xyz frame1.xyz frame2.xyz --output-dir meshes --output-format obj "
      "--rho 1.5");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(lines(r.out), 4u) << r.out;  // one per frame and the total
  for (int f = 0; f < 3; ++f)
    EXPECT_TRUE(std::filesystem::exists(dir / ("meshes/frame" + std::to_string(f) + ".obj")));
}

// --normals and a .vtp series: the meshes carry the active Normals array, the folder a .pvd listing
// every frame; each surface method gives them.
TEST(ReconstructCli, NormalsOnVtpMeshesAndTheirSeries) {
  test::Scratch dir;
  const auto ball = test::lattice_ball(4.0, 1.0, 0.2);
  for (int f = 0; f < 2; ++f) dir.write("frame" + std::to_string(f) + ".xyz", xyz(ball, 3.0 * f));
  const test::Run r = dir.brink(
      "reconstruct frame0.xyz frame1.xyz --output-dir meshes --output-format vtp --rho 1.5 --normals");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("vertex normals"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("meshes/frame.pvd: the frames as a ParaView time series"), std::string::npos) << r.out;
  const std::string pvd = test::slurp(dir / "meshes/frame.pvd");
  EXPECT_NE(pvd.find("file=\"frame0.vtp\""), std::string::npos) << pvd;
  EXPECT_NE(pvd.find("file=\"frame1.vtp\""), std::string::npos) << pvd;
  for (const char* how : {"apss", "imls", "colorfield"}) {
    const test::Run m =
        dir.brink(std::string("reconstruct frame0.xyz -o m.vtp --rho 1.5 --normals --surface ") + how);
    ASSERT_EQ(m.code, 0) << how << "\n" << m.err;
    const std::string vtp = test::slurp(dir / "m.vtp");
    EXPECT_NE(vtp.find("<PointData Normals=\"Normals\">"), std::string::npos) << how;
    EXPECT_NE(vtp.find("NumberOfPolys="), std::string::npos) << how;
  }
}

TEST(ReconstructCli, ColourFieldAndTheDefault) {
  test::Scratch dir;
  dir.write("ball.xyz", xyz(test::lattice_ball(4.0, 1.0, 0.2)));
  const test::Run a = dir.brink("reconstruct ball.xyz -o a.stl --rho 1.5 --surface colorfield");
  ASSERT_EQ(a.code, 0) << a.err;
  EXPECT_NE(a.out.find("colour field"), std::string::npos) << a.out;
  const test::Run c = dir.brink("reconstruct ball.xyz -o c.ply --rho 1.5");  // the default
  ASSERT_EQ(c.code, 0) << c.err;
  EXPECT_NE(c.out.find("apss"), std::string::npos) << c.out;
  EXPECT_NE(c.out.find("closed manifold, 1 component"), std::string::npos) << c.out;
}

TEST(ReconstructCli, PoissonWithAnotherDetector) {
  if (!has_feature("open3d")) GTEST_SKIP() << "built without Open3D (BRINK_WITH_OPEN3D=OFF)";
  test::Scratch dir;
  dir.write("ball.xyz", xyz(test::lattice_ball(4.0, 1.0, 0.2)));
  const test::Run b =
      dir.brink("reconstruct ball.xyz -o b.vtk --rho 1.5 --method exact --surface poisson --depth 5");
  ASSERT_EQ(b.code, 0) << b.err;
  EXPECT_NE(b.out.find("Poisson depth 5"), std::string::npos) << b.out;
}

TEST(ReconstructCli, BadInputExitsOneAndWritesNothing) {
  test::Scratch dir;
  dir.write("ball.xyz", xyz(test::lattice_ball(4.0, 1.0, 0.2)));
  dir.write("disk.xyz", "0 0\n1 0\n0 1\n1 1\n");
  const auto before = dir.files();
  struct Case {
    std::string args, words;
  };
  for (const Case& c :
       {Case{"disk.xyz -o d.ply --rho 1", "2D data gives curves"},  // a mesh format
        Case{"ball.xyz -o b.ply --rho 0.2", "are boundary particles"},
        Case{"ball.xyz -o b.png --rho 1.5", "unknown surface extension"},
        Case{"ball.xyz -o b.ply --rho 1.5 --depth 20", "depth"},
        Case{"ball.xyz ball.xyz -o b.ply --rho 1.5", "--output-dir"},
        Case{"ball.xyz -o b.stl --rho 1.5 --normals", "STL holds facet normals only"},
        Case{"ball.xyz -o b.stl --rho 1.5 --interpolate-attributes a", "STL cannot hold"},
        Case{"ball.xyz -o b.obj --rho 1.5 --interpolate-attributes a", "OBJ cannot hold"},
        Case{"ball.xyz -o b.vtp --rho 1.5 --interpolate-attributes a", "no particle attribute 'a'"},
        Case{"disk.xyz -o d.svg --rho 1 --normals", "--normals is for 3D meshes"}}) {
    const test::Run r = dir.brink("reconstruct " + c.args);
    EXPECT_EQ(r.code, 1) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.words), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(dir.files(), before) << c.args;
  }
}

// A Poisson plug-in that is missing or will not load is the installation's fault: exit 1 with what is
// missing and how to get it, and no surface is written.
TEST(ReconstructCli, MissingPoissonModuleSaysWhatIsMissing) {
  if (!has_feature("open3d"))
    GTEST_SKIP() << "built without Open3D (BRINK_WITH_OPEN3D=OFF): no module to miss";
  test::Scratch dir;
  dir.write("ball.xyz", xyz(test::lattice_ball(4.0, 1.0, 0.2)));
  dir.write("fake.so", "not a shared object\n");
  for (const std::string module : {"missing.so", "fake.so"}) {
    const test::Run r =
        with_module(dir, module, "reconstruct ball.xyz -o ball.ply --rho 1.5 --surface poisson");
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_NE(r.err.find("surface: Screened Poisson needs brink's plug-in libbrink_open3d.so"),
              std::string::npos)
        << r.err;
    EXPECT_NE(r.err.find("set BRINK_POISSON_MODULE"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(module), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "ball.ply"));
    // The band surface (the default) needs no module.
    EXPECT_EQ(with_module(dir, module, "reconstruct ball.xyz -o band.ply --rho 1.5").code, 0);
  }
}

TEST(DetectCli, NormalsNeedAnAttributeFormat) {
  test::Scratch dir;
  dir.write("ball.xyz", xyz(test::lattice_ball(4.0, 1.0, 0.2)));
  const test::Run r = dir.brink("detect ball.xyz -o flags.txt --rho 1.5 --normals");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("--normals needs a .csv, .ply, .vtk, .vtu or .vtp output"), std::string::npos)
      << r.err;
  EXPECT_EQ(dir.brink("detect ball.xyz -o flags.ply --rho 1.5 --normals").code, 0);
}

}  // namespace
}  // namespace brink
