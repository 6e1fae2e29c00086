// brink reconstruct on 2D frames: closed curves as VTK, VTP or SVG, one summary line per frame, and
// mesh-only extensions refused without an output file.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "cli/cli_support.hpp"

namespace brink {
namespace {

const std::string kZalesak = std::string(BRINK_SOURCE_DIR) + "/data/zalesak_turn1.xyz";
const std::string kVortex = std::string(BRINK_SOURCE_DIR) + "/data/sandim_vortex_frame100.dat";

TEST(Reconstruct2dCli, ZalesakGivesOneClosedCurve) {
  test::Scratch dir;
  const test::Run r =
      dir.brink("reconstruct '" + kZalesak + "' -o disk.vtk --rho 0.017061755926470475 --threads 2");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("798 particles"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 curve (0 holes)"), std::string::npos) << r.out;
  const std::string vtk = test::slurp(dir / "disk.vtk");
  EXPECT_EQ(vtk.rfind("# vtk DataFile Version", 0), 0u);
  EXPECT_NE(vtk.find("DATASET UNSTRUCTURED_GRID\n"), std::string::npos);  // what meshio reads
  EXPECT_NE(vtk.find("CELL_TYPES "), std::string::npos);
}

TEST(Reconstruct2dCli, SequenceAsSvgAndVtp) {
  test::Scratch dir;
  for (const char* format : {"svg", "vtp"}) {
    const test::Run r =
        dir.brink("reconstruct '" + kZalesak + "' '" + kVortex + "' --output-dir curves --output-format " +
                  format + " --rho 0.02 --threads 2");
    ASSERT_EQ(r.code, 0) << r.err;
    // One line per frame and the total; .vtp curves also make a .pvd time series, which says so.
    const bool series = std::string(format) == "vtp";
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), series ? 4 : 3) << r.out;
    EXPECT_TRUE(std::filesystem::exists(dir / (std::string("curves/zalesak_turn1.") + format)));
    EXPECT_TRUE(std::filesystem::exists(dir / (std::string("curves/sandim_vortex_frame100.") + format)));
    EXPECT_EQ(std::filesystem::exists(dir / "curves/zalesak_turn.pvd"), series);
  }
}

TEST(Reconstruct2dCli, PaperFieldThroughTheCentres) {
  test::Scratch dir;
  const test::Run r =
      dir.brink("reconstruct '" + kZalesak +
                "' -o disk.svg --rho 0.017061755926470475 --curve-field rbf --offset 0 --threads 2");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("rbf curves"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("offset 0;"), std::string::npos) << r.out;
}

TEST(Reconstruct2dCli, MeshExtensionsAreRefusedForCurves) {
  test::Scratch dir;
  const test::Run r = dir.brink("reconstruct '" + kZalesak + "' -o disk.ply --rho 0.017");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("2D data gives curves"), std::string::npos) << r.err;
  EXPECT_TRUE(dir.files().empty());
}

TEST(Reconstruct2dCli, BadCurveOptionsExitOne) {
  test::Scratch dir;
  test::Run r = dir.brink("reconstruct '" + kZalesak + "' -o disk.vtk --rho 0.017 --offset 0.5");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("|offset| must be below rho"), std::string::npos) << r.err;
  r = dir.brink("reconstruct '" + kZalesak + "' -o disk.vtk --rho 0.017 --curve-field spline");
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(dir.files().empty());
}

}  // namespace
}  // namespace brink
