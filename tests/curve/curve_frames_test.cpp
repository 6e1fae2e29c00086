// Real frames through detect (HPR) -> normals -> curves: Zalesak's disk after one turn against the
// analytic slotted disk (the paper's Fig. 10), and the authors' vortex frame 100 and the PySPH dam
// break, where every particle must end up inside the curves.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "brink/curve.hpp"
#include "brink/detect.hpp"
#include "brink/io.hpp"
#include "brink/normals.hpp"
#include "curve_support.hpp"
#include "support/slotted_disk.hpp"

namespace brink {
namespace {

struct Frame {
  std::vector<double> xy;
  DetectResult detected;
  std::vector<double> normals;
};

Frame load(const char* file, double rho) {
  const char* root = std::getenv("BRINK_SOURCE_DIR");
  io::ReadOptions ro;
  ro.dim = 2;
  Frame f;
  f.xy = io::read_particles(std::filesystem::path(root ? root : ".") / file, ro).coordinates;
  DetectOptions d;
  d.rho = rho;
  f.detected = detect_boundary(f.xy, 2, d);
  f.normals = boundary_normals(f.xy, 2, f.detected.is_boundary, {.rho = rho});
  return f;
}

CurveSet curves(const Frame& f, double rho, CurveField field = CurveField::apss, double offset = kCurveAuto) {
  CurveOptions o;
  o.rho = rho;
  o.field = field;
  o.offset = offset;
  return reconstruct_curves(f.xy, f.detected.is_boundary, f.normals, o);
}

// Particles outside every curve, and the farthest of them from a curve. The grid cannot show a pocket
// of fluid smaller than a cell, so a particle may fall outside by up to a cell.
struct Outside {
  std::size_t count = 0;
  double farthest = 0.0;
};
Outside outside(const CurveSet& set, const std::vector<double>& xy) {
  Outside o;
  for (std::size_t i = 0; i < xy.size() / 2; ++i) {
    const double x = xy[2 * i], y = xy[2 * i + 1];
    if (test::inside(set, x, y)) continue;
    ++o.count;
    o.farthest = std::max(o.farthest, test::distance_to_curves(set, x, y));
  }
  return o;
}

constexpr double kZalesakRho = 0.017061755926470475;  // 2 lattice spacings (datasets/zalesak.py)

// Default (apss, the curve half a spacing beyond the boundary particles): measured area +1.66% (no
// loss: the target is a loss of at most 1%), symmetric difference 3.8% of the disk's area.
TEST(CurveFrames, ZalesakAfterOneTurnKeepsItsArea) {
  const Frame f = load("data/zalesak_turn1.xyz", kZalesakRho);
  const CurveSet set = curves(f, kZalesakRho);
  const test::SlottedDisk disk;
  const double reference = disk.area();
  const double change = (set.area() - reference) / reference;
  const double symdiff = symmetric_difference_area(set, disk.polygon(1 << 12)) / reference;
  const test::Deviation d = test::deviation(set, [&](double x, double y) { return disk.distance(x, y); });
  std::printf(
      "zalesak: %zu boundary, spacing %.5f, area %+.2f%%, symmetric difference %.2f%%, distance mean %.3f "
      "max %.3f rho\n",
      f.detected.boundary_count, set.spacing, 100 * change, 100 * symdiff, d.mean / kZalesakRho,
      d.max / kZalesakRho);
  ASSERT_EQ(set.curves.size(), 1u);
  EXPECT_NEAR(set.spacing, 0.008530877963235237, 0.01 * 0.008530877963235237);
  EXPECT_GT(change, -0.01);  // the target: at most 1% lost
  EXPECT_LT(change, 0.025);
  EXPECT_LT(symdiff, 0.05);
  EXPECT_LT(d.mean, 0.15 * kZalesakRho);
  EXPECT_LT(d.max, 0.5 * kZalesakRho);
  EXPECT_EQ(outside(set, f.xy).count, 0u);
}

// The paper's curve through the boundary particles' centres loses what lies between them and the
// disk's edge, about 0.45 spacings all round: measured -9.1% with the RBF, -9.1% with apss.
TEST(CurveFrames, ZalesakThroughTheCentresLosesTheRim) {
  const Frame f = load("data/zalesak_turn1.xyz", kZalesakRho);
  const double reference = test::SlottedDisk{}.area();
  for (CurveField field : {CurveField::rbf, CurveField::apss}) {
    const CurveSet set = curves(f, kZalesakRho, field, 0.0);
    const double change = (set.area() - reference) / reference;
    std::printf("zalesak offset 0 (%s): area %+.2f%%\n", field == CurveField::rbf ? "rbf" : "apss",
                100 * change);
    EXPECT_NEAR(change, -0.091, 0.015);
  }
}

// Frame 100 of the authors' vortex: a spiral whose tail is one particle thick, where normals tell
// nothing. Its curves must hold every particle (the tail's as disks) up to the grid's resolution; the
// tail may leave pinholes, no more.
TEST(CurveFrames, VortexFrameHoldsEveryParticle) {
  const double rho = 0.022105;
  const Frame f = load("data/sandim_vortex_frame100.dat", rho);
  const CurveSet set = curves(f, rho);
  const Outside out = outside(set, f.xy);
  double holes = 0.0;
  for (const Curve& c : set.curves) holes -= std::min(c.signed_area, 0.0);
  std::printf(
      "vortex 100: %zu curves, %zu disks, %zu empty dropped, area %.5f (disk 0.07069), holes %.2g, "
      "%zu particles outside by up to %.2f cells\n",
      set.curves.size(), set.disks, set.empty_dropped, set.area(), holes, out.count,
      out.farthest / set.cell_size);
  EXPECT_LE(out.farthest, set.cell_size);
  EXPECT_LE(out.count, 5u);
  EXPECT_EQ(set.open_dropped, 0u);
  EXPECT_LT(holes, 1e-3 * set.area());
}

// The dam break at 0.4 s: one body of water, every particle inside.
TEST(CurveFrames, DamBreakIsOneBody) {
  const double rho = 0.038973316441317865;
  const Frame f = load("data/dam_break_2d_t0.4.xyz", rho);
  const CurveSet set = curves(f, rho);
  std::printf("dam break: %zu curves, spacing %.5f, area %.4f, N s^2 %.4f\n", set.curves.size(), set.spacing,
              set.area(), static_cast<double>(f.xy.size() / 2) * set.spacing * set.spacing);
  ASSERT_EQ(set.curves.size(), 1u);
  EXPECT_EQ(outside(set, f.xy).count, 0u);
  // Every particle stands for about s^2 of water: the area and the particles' total within 1%.
  EXPECT_NEAR(set.area(), static_cast<double>(f.xy.size() / 2) * set.spacing * set.spacing,
              0.01 * set.area());
}

}  // namespace
}  // namespace brink
