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

// Without --output-format the default follows the data: 2D frames give .vtk curves (the 3D default,
// .ply, holds no curves), and an input of that name is never written over.
TEST(Reconstruct2dCli, OutputDirWithoutAFormatWritesVtkCurves) {
  test::Scratch dir;
  const test::Run r = dir.brink("reconstruct '" + kZalesak + "' '" + kVortex +
                                "' --output-dir curves --rho 0.02 --threads 2 --curve-kernel 1");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* name : {"curves/zalesak_turn1.vtk", "curves/sandim_vortex_frame100.vtk"}) {
    const std::string vtk = test::slurp(dir / name);
    EXPECT_NE(vtk.find("DATASET UNSTRUCTURED_GRID\n"), std::string::npos) << name;
    EXPECT_NE(r.out.find("-> " + std::string(name)), std::string::npos) << r.out;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "curves/zalesak_turn1.ply"));

  std::filesystem::copy_file(kZalesak, dir / "disk.xyz");
  const test::Run again = dir.brink("reconstruct disk.xyz --output-dir . --rho 0.02");  // fine: disk.vtk
  ASSERT_EQ(again.code, 0) << again.err;
  std::filesystem::rename(dir / "disk.xyz", dir / "disk.txt");
  std::filesystem::rename(dir / "disk.vtk", dir / "disk.vtk.bak");
  test::Run converted = dir.brink("detect disk.txt -o disk.vtk --rho 0.02 -q");
  ASSERT_EQ(converted.code, 0) << converted.err;
  const std::string before = test::slurp(dir / "disk.vtk");
  const test::Run over = dir.brink("reconstruct disk.vtk --output-dir . --rho 0.02");
  EXPECT_EQ(over.code, 1);
  EXPECT_NE(over.err.find("disk.vtk"), std::string::npos) << over.err;
  EXPECT_EQ(test::slurp(dir / "disk.vtk"), before);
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
