// The band grid and marching squares on analytic fields: loops on the zero level set, oriented with the
// negative side on the left, saddles split by the centre, chains into missing values counted as open,
// and the skipped blocks of a distance field leaving every loop as it was.
#include "curve/band_grid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "curve/marching_squares.hpp"

namespace brink::curve {
namespace {

double shoelace(const std::vector<Vec<2>>& loop) {
  double twice = 0.0;
  for (std::size_t k = 0; k < loop.size(); ++k) {
    const Vec<2>& a = loop[k];
    const Vec<2>& b = loop[(k + 1) % loop.size()];
    twice += a[0] * b[1] - a[1] * b[0];
  }
  return 0.5 * twice;
}

// Nodes within 1 of the circle of radius 2 around (5, 5), cell 0.05.
BandGrid circle_band() {
  std::vector<Vec<2>> ring;
  for (int k = 0; k < 400; ++k)
    ring.push_back({5.0 + 2.0 * std::cos(k * 0.0157), 5.0 + 2.0 * std::sin(k * 0.0157)});
  return band_grid(ring, 1.0, 0.05);
}

double circle(const Vec<2>& x) {
  return std::hypot(x[0] - 5.0, x[1] - 5.0) - 2.0;
}

TEST(BandGrid, CircleIsOneCounterClockwiseLoop) {
  BandGrid grid = circle_band();
  grid.fill(1, circle);
  const Loops loops = contour(grid, 1);
  ASSERT_EQ(loops.loops.size(), 1u);
  EXPECT_EQ(loops.open, 0u);
  // Linear interpolation of the distance to a circle: within cell^2 / (8 R) of it.
  for (const Vec<2>& p : loops.loops[0]) EXPECT_NEAR(circle(p), 0.0, 0.05 * 0.05 / 16 + 1e-6 * 0.05);
  EXPECT_NEAR(shoelace(loops.loops[0]), 4.0 * M_PI, 0.001 * 4.0 * M_PI);
}

TEST(BandGrid, PositiveInsideIsClockwise) {
  BandGrid grid = circle_band();
  grid.fill(1, [](const Vec<2>& x) { return -circle(x); });
  const Loops loops = contour(grid, 1);
  ASSERT_EQ(loops.loops.size(), 1u);
  EXPECT_LT(shoelace(loops.loops[0]), 0.0);
}

// Two disks of radius 1 whose centres are 2 apart touch at one point: the saddle cell there is split
// by the sign of the mean of its corners, so the disks come out as one loop (mean negative) or two.
TEST(BandGrid, SaddleFollowsTheCentre) {
  for (double gap : {-0.01, 0.01}) {
    std::vector<Vec<2>> centres = {{3.0, 3.0}, {5.0 + gap, 3.0}};
    BandGrid grid = band_grid(centres, 2.0, 0.1);
    // min of the two distances, with the touching point between nodes (centre x = 4.0 + gap / 2).
    grid.fill(1, [&](const Vec<2>& x) {
      return std::min(std::hypot(x[0] - 3.0, x[1] - 3.05) - 1.0,
                      std::hypot(x[0] - 5.0 - gap, x[1] - 3.05) - 1.0);
    });
    const Loops loops = contour(grid, 1);
    EXPECT_EQ(loops.loops.size(), gap < 0 ? 1u : 2u) << "gap " << gap;
    for (const auto& loop : loops.loops) EXPECT_GT(shoelace(loop), 0.0);
  }
}

TEST(BandGrid, ChainsIntoMissingValuesAreOpen) {
  BandGrid grid = circle_band();
  grid.fill(
      1, [](const Vec<2>& x) { return x[0] > 6.5 ? std::numeric_limits<double>::quiet_NaN() : circle(x); });
  const Loops loops = contour(grid, 1);
  EXPECT_TRUE(loops.loops.empty());
  EXPECT_EQ(loops.open, 1u);
}

TEST(BandGrid, SkippedBlocksChangeNoLoop) {
  BandGrid full = circle_band(), skipped = circle_band();
  full.fill(2, circle);
  long calls = 0;
  skipped.fill(
      2,
      [&](const Vec<2>& x) {
#pragma omp atomic
        ++calls;
        return circle(x);
      },
      1.5);
  const long nodes = static_cast<long>(full.block_count()) * kTile * kTile;
  EXPECT_LT(calls, nodes);  // some blocks were skipped
  EXPECT_EQ(contour(full, 1).loops, contour(skipped, 1).loops);
}

}  // namespace
}  // namespace brink::curve
