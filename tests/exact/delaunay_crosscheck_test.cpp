// exact_boundary() must agree label for label with CGAL's Delaunay triangulation on random inputs
// (where ties have probability zero).
#include <gtest/gtest.h>

#include "brink/exact.hpp"
#include "exact/delaunay_reference.hpp"
#include "exact/point_sets.hpp"

namespace brink {
namespace {

struct Case {
  int dim;
  std::vector<double> xs;
  double rho;
};

void expect_agrees(const Case& c) {
  ExactOptions o;
  o.rho = c.rho;
  const auto got = exact_boundary(c.xs, c.dim, o);
  const auto want = test::delaunay_boundary(c.xs, c.dim, c.rho, o.tie_tolerance);
  ASSERT_EQ(got.size(), want.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < got.size(); ++i) differ += got[i] != want[i];
  EXPECT_EQ(differ, 0u);
  // Both classes present, so agreement is not vacuous.
  const std::size_t b = test::count_set(want);
  EXPECT_GT(b, 0u);
  EXPECT_LT(b, want.size());
}

TEST(ExactVsDelaunay, UniformDisk) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    // 3000 points in the unit disk: spacing about 0.032; rho of a few spacings mixes both labels, and
    // at 0.2 the blocks are crowded enough to be read through the bins.
    for (double rho : {0.04, 0.06, 0.1, 0.2}) expect_agrees({2, test::uniform_ball(2, 3000, 1.0, seed), rho});
  }
}

TEST(ExactVsDelaunay, UniformBall) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    // 3000 points in the unit ball: spacing about 0.11.
    for (double rho : {0.15, 0.2, 0.3}) expect_agrees({3, test::uniform_ball(3, 3000, 1.0, seed), rho});
  }
}

TEST(ExactVsDelaunay, JitteredLattices) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    for (double rho : {0.8, 1.0, 1.3}) {
      expect_agrees({2, test::jittered_lattice_ball(2, 1.0, 25.0, 0.3, seed), rho});
      expect_agrees({3, test::jittered_lattice_ball(3, 1.0, 8.0, 0.3, seed), rho});
    }
  }
}

TEST(ExactVsDelaunay, FarFromTheOrigin) {
  // The set shifted by 1e6 must get the reference labels of the unshifted set (the reference itself
  // would lose digits far out; the shift moves points by ~1e-10, far from any circumradius tie).
  for (int dim : {2, 3}) {
    const auto xs = test::uniform_ball(dim, 2000, 1.0, 11);
    auto far = xs;
    for (double& x : far) x += 1e6;
    ExactOptions o;
    o.rho = dim == 2 ? 0.06 : 0.2;
    EXPECT_EQ(exact_boundary(far, dim, o), test::delaunay_boundary(xs, dim, o.rho, o.tie_tolerance));
  }
}

}  // namespace
}  // namespace brink
