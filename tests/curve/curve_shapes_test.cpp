// Curves of shapes with analytic boundaries: a circle, a square, two disks, an annulus; closed, simple,
// oriented, the same for any thread count.
// GCC 12 warns that CGAL's simplicity test may read an uninitialised traits object; it does not.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "brink/curve.hpp"
#include "curve_support.hpp"

namespace brink {
namespace {

using test::Deviation;

void report(const char* what, const CurveSet& set, const Deviation& d, double rho) {
  std::printf(
      "%s: %zu curves, %zu points, deviation mean %.4f rho, max %.4f rho, signed %.4f rho (%.3f %.3f %.3f "
      "s)\n",
      what, set.curves.size(), set.point_count(), d.mean / rho, d.max / rho, d.mean_signed / rho,
      set.seconds_fit, set.seconds_field, set.seconds_contour);
}

CurveOptions options(double rho, CurveField field, double offset) {
  CurveOptions o;
  o.rho = rho;
  o.field = field;
  o.offset = offset;
  return o;
}

// Every curve: at least 3 points, a simple polygon (CGAL's test), its stored area the shoelace area.
void expect_simple_closed(const CurveSet& set) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  for (const Curve& c : set.curves) {
    ASSERT_GE(c.points.size(), 3u);
    CGAL::Polygon_2<K> p;
    for (const auto& q : c.points) p.push_back(K::Point_2(q[0], q[1]));
    EXPECT_TRUE(p.is_simple());
    EXPECT_NEAR(c.signed_area, test::shoelace(c), 1e-12 * std::abs(c.signed_area) + 1e-15);
  }
}

// 20 rings out to radius 1 (spacing 0.05), rho = 2 spacings, the outer ring flagged with its exact
// normals and the curve through it (offset 0): the circle itself.
TEST(CurveShapes, CircleThroughTheOuterRing) {
  const test::Oriented2d d = test::ring_disk(0.3, -0.2, 1.0, 20);
  const double rho = 0.1;
  for (CurveField field : {CurveField::apss, CurveField::imls, CurveField::rbf}) {
    const CurveSet set = reconstruct_curves(d.xy, d.boundary, d.normals, options(rho, field, 0.0));
    const Deviation dev =
        test::deviation(set, [](double x, double y) { return std::hypot(x - 0.3, y + 0.2) - 1.0; });
    report(field == CurveField::apss   ? "circle apss"
           : field == CurveField::imls ? "circle imls"
                                       : "circle rbf",
           set, dev, rho);
    ASSERT_EQ(set.curves.size(), 1u);
    EXPECT_GT(set.curves[0].signed_area, 0.0);  // counter-clockwise around the fluid
    expect_simple_closed(set);
    EXPECT_NEAR(set.area(), M_PI, 0.01 * M_PI);
    if (field == CurveField::imls) {
      // The tangent lines' mean bulges out by h^2 / (4 R) = 0.025 rho here (measured 0.0248).
      EXPECT_NEAR(dev.mean_signed, 0.025 * rho, 0.002 * rho);
      EXPECT_LT(dev.max, 0.03 * rho);
    } else {  // exact on circles: only the grid's interpolation is left (measured 0.0002 / 0.0007)
      EXPECT_LT(dev.mean, 0.001 * rho);
      EXPECT_LT(dev.max, 0.003 * rho);
    }
  }
}

// The default offset puts the curve half a spacing out: the circle of radius 1 + s/2.
TEST(CurveShapes, CircleHalfASpacingOut) {
  const test::Oriented2d d = test::ring_disk(0.0, 0.0, 1.0, 20);
  const double rho = 0.1;
  CurveOptions o;
  o.rho = rho;
  const CurveSet set = reconstruct_curves(d.xy, d.boundary, d.normals, o);
  std::printf("ring disk spacing estimate %.5f (radial step 0.05)\n", set.spacing);
  EXPECT_NEAR(set.spacing, 0.05, 0.05 * 0.05);
  EXPECT_NEAR(set.offset, 0.5 * set.spacing, 1e-15);
  const double r = 1.0 + set.offset;
  const Deviation dev = test::deviation(set, [&](double x, double y) { return std::hypot(x, y) - r; });
  report("circle apss, offset s/2", set, dev, rho);
  ASSERT_EQ(set.curves.size(), 1u);
  EXPECT_LT(dev.mean, 0.002 * rho);
  EXPECT_LT(dev.max, 0.005 * rho);
}

// A 21 x 21 lattice of spacing 0.1, rho = 0.15: the square [-s/2, 2 + s/2]^2 with its corners rounded
// by the fit over about one kernel radius.
TEST(CurveShapes, SquareAgainstItsDistance) {
  const double s = 0.1, rho = 0.15, lo = -0.05, hi = 2.05;
  const test::Oriented2d d = test::lattice_square(21, s);
  auto square = [&](double x, double y) {
    const double qx = std::abs(x - 1.0) - (hi - 1.0), qy = std::abs(y - 1.0) - (hi - 1.0);
    return std::hypot(std::max(qx, 0.0), std::max(qy, 0.0)) + std::min(std::max(qx, qy), 0.0);
  };
  for (CurveField field : {CurveField::apss, CurveField::imls, CurveField::rbf}) {
    const CurveSet set = reconstruct_curves(d.xy, d.boundary, d.normals, options(rho, field, 0.5 * s));
    const Deviation dev = test::deviation(set, square);
    // Away from the corners (more than 2 rho from them) the sides are straight.
    CurveSet sides = set;
    for (Curve& c : sides.curves)
      std::erase_if(c.points, [&](const auto& p) {
        return std::min(p[0] - lo, hi - p[0]) < 2 * rho && std::min(p[1] - lo, hi - p[1]) < 2 * rho;
      });
    const Deviation side = test::deviation(sides, square);
    report(field == CurveField::apss   ? "square apss"
           : field == CurveField::imls ? "square imls"
                                       : "square rbf",
           set, dev, rho);
    report("  sides only", sides, side, rho);
    ASSERT_EQ(set.curves.size(), 1u);
    expect_simple_closed(set);
    // Measured (mean / max in rho): apss 0.019 / 0.167, sides 0.015; imls 0.054 / 0.263, sides 0.041;
    // rbf 0.009 / 0.083, sides 0.004.
    EXPECT_LT(side.max, 0.05 * rho);
    EXPECT_LT(dev.mean, 0.07 * rho);
    EXPECT_LT(dev.max, 0.3 * rho);
    // The rounded corners: apss and rbf within 0.2%, imls 1.4% over (it bulges at convex corners).
    const double tolerance = field == CurveField::imls ? 0.02 : 0.003;
    EXPECT_NEAR(set.area(), (hi - lo) * (hi - lo), tolerance * (hi - lo) * (hi - lo));
  }
}

// Two disks 0.5 apart (5 rho): one counter-clockwise curve each, each around its own particles.
TEST(CurveShapes, OneCurvePerDroplet) {
  test::Oriented2d d = test::ring_disk(0.0, 0.0, 1.0, 20);
  const test::Oriented2d e = test::ring_disk(2.5, 0.4, 0.6, 12);
  d.xy.insert(d.xy.end(), e.xy.begin(), e.xy.end());
  d.boundary.insert(d.boundary.end(), e.boundary.begin(), e.boundary.end());
  d.normals.insert(d.normals.end(), e.normals.begin(), e.normals.end());
  const CurveSet set = reconstruct_curves(d.xy, d.boundary, d.normals, options(0.1, CurveField::apss, 0.0));
  ASSERT_EQ(set.curves.size(), 2u);
  expect_simple_closed(set);
  for (const Curve& c : set.curves) EXPECT_GT(c.signed_area, 0.0);
  EXPECT_NEAR(set.area(), M_PI * (1.0 + 0.36), 0.01 * M_PI * 1.36);
  // Each curve encloses the centre of exactly one disk.
  for (const auto& centre : {std::array{0.0, 0.0}, std::array{2.5, 0.4}}) {
    int around = 0;
    for (const Curve& c : set.curves) {
      CurveSet one;
      one.curves.push_back(c);
      around += test::inside(one, centre[0], centre[1]);
    }
    EXPECT_EQ(around, 1);
  }
}

// An annulus (radii 0.5 and 1): an outer counter-clockwise curve and a clockwise hole.
TEST(CurveShapes, AnnulusHasAClockwiseHole) {
  const test::Oriented2d d = test::ring_annulus(0.5, 1.0, 10);
  const CurveSet set = reconstruct_curves(d.xy, d.boundary, d.normals, options(0.1, CurveField::apss, 0.0));
  ASSERT_EQ(set.curves.size(), 2u);
  expect_simple_closed(set);
  int holes = 0;
  for (const Curve& c : set.curves) holes += c.is_hole();
  EXPECT_EQ(holes, 1);
  EXPECT_NEAR(set.area(), M_PI * (1.0 - 0.25), 0.01 * M_PI * 0.75);
  const Deviation dev = test::deviation(set, [](double x, double y) {
    const double r = std::hypot(x, y);
    return std::min(std::abs(r - 1.0), std::abs(r - 0.5));
  });
  report("annulus apss", set, dev, 0.1);
  EXPECT_LT(dev.max, 0.005 * 0.1);
}

TEST(CurveShapes, SameCurvesForAnyThreadCount) {
  const std::vector<double> xy = test::jittered_disk(0.0, 0.0, 1.0, 0.05, 0.5, 3);
  test::Oriented2d d;
  for (std::size_t i = 0; i < xy.size() / 2; ++i) {
    const double x = xy[2 * i], y = xy[2 * i + 1], r = std::hypot(x, y);
    d.add(x, y, r > 0.93, x / r, y / r);
  }
  CurveOptions o;
  o.rho = 0.1;
  o.threads = 1;
  const CurveSet one = reconstruct_curves(d.xy, d.boundary, d.normals, o);
  o.threads = 2;
  const CurveSet two = reconstruct_curves(d.xy, d.boundary, d.normals, o);
  ASSERT_EQ(one.curves.size(), two.curves.size());
  for (std::size_t c = 0; c < one.curves.size(); ++c) EXPECT_EQ(one.curves[c].points, two.curves[c].points);
}

}  // namespace
}  // namespace brink
