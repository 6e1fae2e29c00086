// Regression (issue 15): seven points about 1e-262 apart with rho = 1 came out all boundary, because
// their squared distances underflowed to zero. Offsets finer than rho * 2^-200 are now refused, and
// offsets just above that limit give the labels exact rational arithmetic gives.
#include <CGAL/Exact_rational.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "brink/error.hpp"
#include "brink/exact.hpp"

namespace brink {
namespace {

// The centre and its six neighbours at distance s along the axes.
std::vector<double> octahedron(double s) {
  std::vector<double> xs = {0, 0, 0};
  for (int k = 0; k < 3; ++k)
    for (double sign : {1.0, -1.0}) {
      double p[3] = {0, 0, 0};
      p[k] = sign * s;
      xs.insert(xs.end(), p, p + 3);
    }
  return xs;
}

TEST(ExactUnderflow, OffsetsFinerThanRhoTimes2ToMinus200AreRefused) {
  try {
    exact_boundary(octahedron(1e-262), 3, ExactOptions{.rho = 1.0});
    FAIL() << "accepted offsets of 1e-262 with rho = 1";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("finer than rho * 2^-200"), std::string::npos) << e.what();
  }
}

TEST(ExactUnderflow, OffsetsJustAboveTheLimitMatchExactRationals) {
  const double s = std::ldexp(1.0, -190), rho = 1.0;
  const auto labels = exact_boundary(octahedron(s), 3, ExactOptions{.rho = rho});
  // The centre's Voronoi cell is the cube |x_k| <= s/2; its farthest vertex is at squared distance
  // 3 (s/2)^2, computed here without rounding. The six others have unbounded cells.
  using Q = CGAL::Exact_rational;
  const Q half = Q(s) / Q(2);
  const bool centre_reaches = Q(3) * half * half >= Q(rho) * Q(rho);
  ASSERT_EQ(labels.size(), 7u);
  EXPECT_EQ(labels[0], centre_reaches ? 1 : 0);
  for (std::size_t i = 1; i < 7; ++i) EXPECT_EQ(labels[i], 1) << i;
}

TEST(ExactUnderflow, PowerOfTwoScalingKeepsTheLabels) {
  // The method rescales to rho units internally; the same set at any scale in range is labelled alike.
  const auto reference = exact_boundary(octahedron(0.4), 3, ExactOptions{.rho = 1.0});
  EXPECT_EQ(reference[0], 0);
  for (int e : {-180, -100, 100, 180}) {
    const double f = std::ldexp(1.0, e);
    EXPECT_EQ(exact_boundary(octahedron(0.4 * f), 3, ExactOptions{.rho = f}), reference) << e;
  }
}

}  // namespace
}  // namespace brink
