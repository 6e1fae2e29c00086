// Boundary normals against the analytic normals of a ball, a ball with a cavity, a disk and a box.
#include "brink/normals.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "brink/error.hpp"
#include "normal_stats.hpp"
#include "spatial/grid.hpp"
#include "spatial/grid_build.hpp"
#include "support/shapes.hpp"
#include "surface/normals_at.hpp"

namespace brink {
namespace {

using test::AngleStats;

void radial(const double* p, double* e, int dim, double sign) {
  const double r = test::length(p, dim);
  for (int k = 0; k < dim; ++k) e[k] = sign * p[k] / r;
}

void report(const char* what, const AngleStats& s) {
  std::printf("%s: %zu normals, mean %.2f deg, max %.2f deg\n", what, s.count, s.mean_deg, s.max_deg);
}

// Unit lattice ball of radius 10, rho = 2 (the datasets' 2 spacings), boundary = the outer unit shell.
// Normals point away from the centre; the lattice's steps tilt them by a few degrees.
TEST(Normals, LatticeBallPointsRadiallyOut) {
  const std::vector<double> c = test::lattice_ball(10.0, 1.0);
  const std::vector<std::uint8_t> flag = test::shell_flags(c, 3, 9.0);
  const std::vector<double> n = boundary_normals(c, 3, flag, {.rho = 2.0});
  const AngleStats s = test::normal_angles(
      c, n, 3, [&](const double* p) { return test::length(p, 3) > 9.0; },
      [](const double* p, double* e) { radial(p, e, 3, 1.0); });
  report("lattice ball", s);
  EXPECT_GT(s.count, 500u);
  EXPECT_LT(s.mean_deg, 2.5);  // measured 1.80
  EXPECT_LT(s.max_deg, 8.0);   // measured 5.50
}

TEST(Normals, JitteredBallPointsRadiallyOut) {
  const std::vector<double> c = test::lattice_ball(10.0, 1.0, 0.3);
  const std::vector<std::uint8_t> flag = test::shell_flags(c, 3, 9.0);
  const std::vector<double> n = boundary_normals(c, 3, flag, {.rho = 2.0});
  const AngleStats s = test::normal_angles(
      c, n, 3, [&](const double* p) { return test::length(p, 3) > 9.0; },
      [](const double* p, double* e) { radial(p, e, 3, 1.0); });
  report("jittered ball", s);
  EXPECT_LT(s.mean_deg, 3.5);  // measured 2.56
  EXPECT_LT(s.max_deg, 12.0);  // measured 8.71
}

// A ball of radius 12 with a spherical hole of radius 6: the cavity's normals point into the hole,
// towards the centre.
TEST(Normals, CavityNormalsPointIntoTheCavity) {
  const std::vector<double> c = test::lattice_ball(12.0, 1.0, 0.2, 6.0);
  const std::vector<std::uint8_t> flag = test::shell_flags(c, 3, 11.0, 7.0);
  const std::vector<double> n = boundary_normals(c, 3, flag, {.rho = 2.0});
  const AngleStats inner = test::normal_angles(
      c, n, 3, [&](const double* p) { return test::length(p, 3) < 7.0; },
      [](const double* p, double* e) { radial(p, e, 3, -1.0); });
  const AngleStats outer = test::normal_angles(
      c, n, 3, [&](const double* p) { return test::length(p, 3) > 11.0; },
      [](const double* p, double* e) { radial(p, e, 3, 1.0); });
  report("cavity", inner);
  report("cavity's outer surface", outer);
  EXPECT_GT(inner.count, 200u);
  EXPECT_LT(inner.mean_deg, 5.0);  // measured 3.50
  EXPECT_LT(inner.max_deg, 14.0);  // measured 9.44
  EXPECT_LT(outer.mean_deg, 3.5);  // measured 2.32
  EXPECT_LT(outer.max_deg, 10.0);  // measured 6.93
}

TEST(Normals, DiskIn2D) {
  const std::vector<double> c = test::lattice_disk(20.0, 1.0, 0.3);
  const std::vector<std::uint8_t> flag = test::shell_flags(c, 2, 19.0);
  const std::vector<double> n = boundary_normals(c, 2, flag, {.rho = 2.0});
  const AngleStats s = test::normal_angles(
      c, n, 2, [&](const double* p) { return test::length(p, 2) > 19.0; },
      [](const double* p, double* e) { radial(p, e, 2, 1.0); });
  report("disk", s);
  EXPECT_GT(s.count, 100u);
  EXPECT_LT(s.mean_deg, 5.5);  // measured 3.78
  EXPECT_LT(s.max_deg, 20.0);  // measured 13.56
}

// Box [0, 19] x [0, 13] x [0, 9] of unit lattice points, every particle on a face flagged.
struct Box {
  static constexpr int size[3] = {20, 14, 10};
  std::vector<double> c;
  std::vector<std::uint8_t> flag;
  Box() {
    for (int z = 0; z < size[2]; ++z)
      for (int y = 0; y < size[1]; ++y)
        for (int x = 0; x < size[0]; ++x) {
          const int p[3] = {x, y, z};
          bool face = false;
          for (int k = 0; k < 3; ++k) face = face || p[k] == 0 || p[k] == size[k] - 1;
          c.insert(c.end(), {double(x), double(y), double(z)});
          flag.push_back(face);
        }
  }
  // Distance from the box's faces, per axis (0 on a face).
  static double depth(const double* p, int k) { return std::min(p[k], size[k] - 1 - p[k]); }
};

// On a face, farther than the kernel's support (3 h = 6) from every other face, the lattice is
// symmetric about the face normal, so the normal is the axis to rounding.
TEST(Normals, BoxFacesAreAxisAligned) {
  const Box box;
  const std::vector<double> n = boundary_normals(box.c, 3, box.flag, {.rho = 2.0});
  std::size_t checked = 0;
  for (std::size_t i = 0; i < box.flag.size(); ++i) {
    const double* p = &box.c[3 * i];
    int face = -1, far = 0;
    for (int k = 0; k < 3; ++k) {
      if (Box::depth(p, k) == 0) face = k;
      far += Box::depth(p, k) >= 6.0;
    }
    if (face < 0 || far != 2) continue;
    const double sign = p[face] == 0 ? -1.0 : 1.0;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(n[3 * i + k], k == face ? sign : 0.0, 1e-12) << i;
    ++checked;
  }
  EXPECT_GT(checked, 20u);
}

// Every boundary normal of a closed volume points out: at edges and corners too it lies between the
// outward normals of the faces that meet there.
TEST(Normals, NoneInwardOnClosedVolumes) {
  const Box box;
  const std::vector<double> n = boundary_normals(box.c, 3, box.flag, {.rho = 2.0});
  for (std::size_t i = 0; i < box.flag.size(); ++i) {
    if (!box.flag[i]) continue;
    const double* p = &box.c[3 * i];
    for (int k = 0; k < 3; ++k) {
      if (Box::depth(p, k) > 0) continue;
      const double outward = p[k] == 0 ? -n[3 * i + k] : n[3 * i + k];
      EXPECT_GT(outward, 0.2) << "particle " << i << " axis " << k;
    }
  }
  const std::vector<double> c = test::lattice_ball(8.0, 1.0, 0.4);
  const std::vector<std::uint8_t> flag = test::shell_flags(c, 3, 6.5);
  const std::vector<double> m = boundary_normals(c, 3, flag, {.rho = 2.0});
  for (std::size_t i = 0; i < flag.size(); ++i)
    if (flag[i]) {
      double dot = 0.0;
      for (int k = 0; k < 3; ++k) dot += m[3 * i + k] * c[3 * i + k];
      EXPECT_GT(dot, 0.0) << i;
    }
}

TEST(Normals, InteriorAndIsolatedParticlesGetZero) {
  std::vector<double> c = test::lattice_ball(6.0, 1.0);
  c.insert(c.end(), {100.0, 0.0, 0.0});  // far from the rest
  std::vector<std::uint8_t> flag = test::shell_flags(c, 3, 5.0);
  ASSERT_EQ(flag.back(), 1);
  const std::vector<double> n = boundary_normals(c, 3, flag, {.rho = 2.0});
  for (std::size_t i = 0; i < flag.size(); ++i) {
    const double len = test::length(&n[3 * i], 3);
    if (!flag[i] || i + 1 == flag.size())
      EXPECT_EQ(len, 0.0) << i;
    else
      EXPECT_NEAR(len, 1.0, 1e-12) << i;
  }
}

// Sums run in the grid's order whatever the thread count, so the normals agree to the bit.
TEST(Normals, ThreadCountChangesNoBit) {
  const std::vector<double> c = test::lattice_ball(9.0, 1.0, 0.45);
  const std::vector<std::uint8_t> flag = test::shell_flags(c, 3, 6.0);
  const std::vector<double> one = boundary_normals(c, 3, flag, {.rho = 2.0, .threads = 1});
  for (int threads : {2, 3, 7}) {
    const std::vector<double> more = boundary_normals(c, 3, flag, {.rho = 2.0, .threads = threads});
    EXPECT_EQ(one, more) << threads << " threads";
  }
}

// boundary_normals_at gives boundary_normals' values at the particles asked for, in their order, to
// the bit: flagged or not (an interior particle's is computed too), and zero for the isolated one.
TEST(Normals, AtAFewParticlesTheSameBits) {
  std::vector<double> c = test::lattice_ball(8.0, 1.0, 0.4);
  c.insert(c.end(), {60.0, 0.0, 0.0});  // no neighbour: zero
  std::vector<std::uint8_t> all(c.size() / 3, 1);
  const NormalOptions o{.rho = 2.0, .h = 1.5, .threads = 2};
  const std::vector<double> every = boundary_normals(c, 3, all, o);
  const std::vector<std::uint32_t> at = {static_cast<std::uint32_t>(all.size() - 1), 7, 1000, 3, 512};
  // Their neighbours found in a grid of another frame and cell (as reconstruct's band grid: cells of
  // rho, its origin below the particles).
  SparseGrid<3> particles;
  const Vec<3> origin = {-13.0, -11.5, -12.25};
  particles.build_with(
      [&](std::size_t i) {
        return Vec<3>{c[3 * i] - origin[0], c[3 * i + 1] - origin[1], c[3 * i + 2] - origin[2]};
      },
      c.size() / 3, Vec<3>{}, o.rho, 2);
  const std::vector<double> some =
      surface::boundary_normals_at(check_points(c, 3, "normals"), at, o, particles, origin);
  ASSERT_EQ(some.size(), 3 * at.size());
  for (std::size_t k = 0; k < at.size(); ++k)
    for (int d = 0; d < 3; ++d) EXPECT_EQ(some[3 * k + d], every[3 * at[k] + d]) << at[k];
  EXPECT_EQ(test::length(&some[0], 3), 0.0);
  EXPECT_NEAR(test::length(&some[3], 3), 1.0, 1e-12);
}

// h is the Gaussian's width: a wider kernel averages over more of the sphere, a narrower one over less;
// both still point out.
// A far copy of the ball (1,000 units up each axis) turns the cell table from an array into a hash,
// and the normals' search from its own row walk into the grid's runs: the first ball's neighbours are
// the same particles in the same order, so its normals must not move by a bit. (The copy's own differ
// in the last bits: its offsets are rounded at 1,000.)
TEST(Normals, HashedCellTableChangesNoBit) {
  const std::vector<double> c = test::lattice_ball(10.0, 1.0, 0.3);
  const std::vector<std::uint8_t> flag = test::shell_flags(c, 3, 9.0);
  std::vector<double> both = c;
  for (const double x : c) both.push_back(x + 1000.0);
  std::vector<std::uint8_t> both_flags = flag;
  both_flags.insert(both_flags.end(), flag.begin(), flag.end());
  // The cells the normals use (half the support, 3 h, with h = rho = 2): an array for the ball, a hash
  // for the two.
  const auto table_is_dense = [](const std::vector<double>& points) {
    SparseGrid<3> grid;
    grid.build(points, Vec<3>{-11.0, -11.0, -11.0}, 3.0);
    return grid.dense_table();
  };
  ASSERT_TRUE(table_is_dense(c));
  ASSERT_FALSE(table_is_dense(both));
  const std::vector<double> alone = boundary_normals(c, 3, flag, {.rho = 2.0});
  const std::vector<double> with_copy = boundary_normals(both, 3, both_flags, {.rho = 2.0});
  ASSERT_EQ(with_copy.size(), 2 * alone.size());
  std::size_t unit = 0;
  for (std::size_t i = 0; i < alone.size(); ++i) {
    ASSERT_EQ(alone[i], with_copy[i]) << "value " << i;
    unit += alone[i] != 0.0;
  }
  EXPECT_GT(unit, 1000u);
}

TEST(Normals, SmoothingLengthAndSupport) {
  const std::vector<double> c = test::lattice_ball(10.0, 1.0, 0.3);
  const std::vector<std::uint8_t> flag = test::shell_flags(c, 3, 9.0);
  for (const NormalOptions o :
       {NormalOptions{.rho = 2.0, .h = 1.5}, NormalOptions{.rho = 2.0, .support = 2.0},
        NormalOptions{.rho = 1.0, .h = 3.0, .support = 2.5}}) {
    const std::vector<double> n = boundary_normals(c, 3, flag, o);
    const AngleStats s = test::normal_angles(
        c, n, 3, [&](const double* p) { return test::length(p, 3) > 9.0; },
        [](const double* p, double* e) { radial(p, e, 3, 1.0); });
    EXPECT_LT(s.mean_deg, 6.0) << o.h << " " << o.support;
  }
}

void expect_input_error(const std::vector<double>& c, int dim, const std::vector<std::uint8_t>& flag,
                        const NormalOptions& o, const char* words) {
  try {
    boundary_normals(c, dim, flag, o);
    ADD_FAILURE() << "no error for " << words;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("normals: ", 0), 0u) << e.what();
  }
}

TEST(Normals, BadInput) {
  const std::vector<double> c = test::lattice_ball(3.0, 1.0);
  const std::vector<std::uint8_t> flag(c.size() / 3, 1);
  expect_input_error(c, 3, flag, {.rho = 0.0}, "rho");
  expect_input_error(c, 3, flag, {.rho = 1.0, .h = -1.0}, "h must");
  expect_input_error(c, 3, flag, {.rho = 1.0, .support = 0.5}, "support");
  expect_input_error(c, 3, flag, {.rho = 1.0, .threads = -2}, "threads");
  expect_input_error(c, 3, std::vector<std::uint8_t>(3, 1), {.rho = 1.0}, "boundary flags");
  expect_input_error(c, 4, flag, {.rho = 1.0}, "dimension");
  std::vector<double> nan = c;
  nan[7] = std::nan("");
  expect_input_error(nan, 3, flag, {.rho = 1.0}, "particle 2");
}

TEST(Normals, EmptyInputGivesNothing) {
  EXPECT_TRUE(boundary_normals({}, 3, {}, {.rho = 1.0}).empty());
}

}  // namespace
}  // namespace brink
