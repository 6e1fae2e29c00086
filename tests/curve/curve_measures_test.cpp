// The spacing estimate, the exact symmetric difference, and particles added back as disks.
#include <gtest/gtest.h>

#include <cmath>

#include "brink/curve.hpp"
#include "brink/error.hpp"
#include "curve_support.hpp"

namespace brink {
namespace {

std::vector<std::uint8_t> rim(const std::vector<double>& xy, double r) {
  std::vector<std::uint8_t> b(xy.size() / 2);
  for (std::size_t i = 0; i < b.size(); ++i) b[i] = std::hypot(xy[2 * i], xy[2 * i + 1]) > r;
  return b;
}

TEST(CurveMeasures, SpacingOfALattice) {
  const test::Oriented2d d = test::lattice_square(30, 0.02);
  EXPECT_NEAR(estimate_spacing(d.xy, d.boundary, 0.03), 0.02, 1e-12);
}

// Jitter 0.5 (the datasets' sampling) moves the triangles, not their mean area: within 1% for 4000
// particles at three seeds.
TEST(CurveMeasures, SpacingOfAJitteredDisk) {
  for (unsigned seed : {1u, 2u, 3u}) {
    const std::vector<double> xy = test::jittered_disk(0.0, 0.0, 1.0, 0.028, 0.5, seed);
    const double s = estimate_spacing(xy, rim(xy, 0.95), 0.056);
    EXPECT_NEAR(s, 0.028, 0.01 * 0.028) << "seed " << seed;
  }
}

TEST(CurveMeasures, SpacingNeedsAnInterior) {
  const test::Oriented2d d = test::lattice_square(2, 0.02);  // four particles, all boundary
  EXPECT_THROW(estimate_spacing(d.xy, d.boundary, 0.03), InputError);
}

CurveSet square(double x0, double y0, double side, bool clockwise = false) {
  Curve c;
  c.points = {{x0, y0}, {x0 + side, y0}, {x0 + side, y0 + side}, {x0, y0 + side}};
  if (clockwise) std::reverse(c.points.begin(), c.points.end());
  c.signed_area = clockwise ? -side * side : side * side;
  CurveSet s;
  s.curves.push_back(c);
  return s;
}

TEST(CurveMeasures, SymmetricDifferenceOfTwoSquares) {
  // Unit squares overlapping in a 0.5 x 0.75 rectangle: 2 - 2 x 0.375.
  EXPECT_DOUBLE_EQ(symmetric_difference_area(square(0, 0, 1), square(0.5, 0.25, 1)), 1.25);
  EXPECT_DOUBLE_EQ(symmetric_difference_area(square(0, 0, 1), square(0, 0, 1, true)), 0.0);
  // A square with a square hole against the full square: the hole.
  CurveSet holed = square(0, 0, 1);
  holed.curves.push_back(square(0.25, 0.25, 0.5, true).curves[0]);
  EXPECT_DOUBLE_EQ(symmetric_difference_area(holed, square(0, 0, 1)), 0.25);
  EXPECT_DOUBLE_EQ(symmetric_difference_area(holed, CurveSet{}), 0.75);
}

// A lone particle far from a disk: it has no normal (a lone droplet), so it comes back as a disk of
// radius max(offset, cell) and has a curve of its own.
TEST(CurveMeasures, LoneParticleIsADroplet) {
  test::Oriented2d d = test::ring_disk(0.0, 0.0, 1.0, 20);
  d.add(2.0, 0.0, true, 0.0, 0.0);
  CurveOptions o;
  o.rho = 0.1;
  const CurveSet set = reconstruct_curves(d.xy, d.boundary, d.normals, o);
  EXPECT_EQ(set.normals_missing, 1u);
  EXPECT_EQ(set.disks, 1u);
  ASSERT_EQ(set.curves.size(), 2u);
  EXPECT_TRUE(test::inside(set, 2.0, 0.0));
  const double r = std::max(set.offset, set.cell_size);
  for (const Curve& c : set.curves) {
    if (std::abs(c.points[0][0] - 2.0) > 0.5) continue;
    // The disk as the grid resolves it: its vertices on the circle (up to the 1e-6 cell by which
    // crossings are kept off the nodes), its area a little under.
    for (const auto& p : c.points) EXPECT_NEAR(std::hypot(p[0] - 2.0, p[1]), r, 2e-6 * set.cell_size);
    EXPECT_GT(c.signed_area, 0.5 * M_PI * r * r);
    EXPECT_LT(c.signed_area, M_PI * r * r);
  }
}

// The paper's offset 0 draws no disks: the curve goes through the centres, a lone particle has none.
TEST(CurveMeasures, NoDisksThroughTheCentres) {
  test::Oriented2d d = test::ring_disk(0.0, 0.0, 1.0, 20);
  d.add(2.0, 0.0, true, 0.0, 0.0);
  CurveOptions o;
  o.rho = 0.1;
  o.offset = 0.0;
  const CurveSet set = reconstruct_curves(d.xy, d.boundary, d.normals, o);
  EXPECT_EQ(set.disks, 0u);
  EXPECT_EQ(set.curves.size(), 1u);
}

}  // namespace
}  // namespace brink
