// The CLI's frames are checked once each: positions and the detector's options, counted by the
// library's test hooks and reported at exit under BRINK_TEST_COUNT_CHECKS (src/cli/main.cpp).
#include <gtest/gtest.h>

#include <string>

#include "cli/cli_support.hpp"
#include "support/shapes.hpp"

namespace brink {
namespace {

using test::xyz;

const std::string kCount = "BRINK_TEST_COUNT_CHECKS=1";

// The count line the run printed ("" when none).
std::string counts(const test::Run& r) {
  const std::size_t at = r.err.find("brink: test: ");
  return at == std::string::npos ? "" : r.err.substr(at, r.err.find('\n', at) - at);
}

TEST(CheckOnceCli, EachReconstructFrameIsCheckedOnce) {
  test::Scratch dir;
  const auto ball = test::lattice_ball(4.0, 1.0, 0.2);
  for (int f = 0; f < 3; ++f) dir.write("frame" + std::to_string(f) + ".xyz", xyz(ball, 3.0 * f));
  test::Run r =
      dir.brink("reconstruct frame0.xyz frame1.xyz frame2.xyz --output-dir meshes --rho 1.5", kCount);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(counts(r), "brink: test: 3 position checks, 3 option checks") << r.err;

  // Vertex normals on the mesh too, with another detector.
  r = dir.brink("reconstruct frame0.xyz -o ball.vtp --rho 1.5 --normals --method muller", kCount);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(counts(r), "brink: test: 1 position checks, 1 option checks") << r.err;

  // Without the variable, nothing is said.
  r = dir.brink("reconstruct frame0.xyz -o ball.ply --rho 1.5");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(counts(r), "");
}

// detect with --normals: the detector and the normals share the frame's one check.
TEST(CheckOnceCli, EachDetectFrameWithNormalsIsCheckedOnce) {
  test::Scratch dir;
  dir.write("frame.xyz", xyz(test::lattice_ball(4.0, 1.0, 0.2)));
  test::Run r = dir.brink("detect frame.xyz -o flags.vtu --normals --rho 1.5", kCount);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(counts(r), "brink: test: 1 position checks, 1 option checks") << r.err;
}

TEST(CheckOnceCli, A2dFrameIsCheckedOnce) {
  test::Scratch dir;
  const test::Run r = dir.brink("reconstruct '" + std::string(BRINK_SOURCE_DIR) +
                                    "/data/zalesak_turn1.xyz' -o disk.vtk --rho 0.017061755926470475",
                                kCount);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(counts(r), "brink: test: 1 position checks, 1 option checks") << r.err;
}

}  // namespace
}  // namespace brink
