#include "hpr/flip.hpp"

#include <gtest/gtest.h>

#include <random>

namespace brink {
namespace {

TEST(ExponentialFlip, KeepsDirectionAndMapsRadiusToPowerLaw) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.57, 0.57);
  for (int t = 0; t < 1000; ++t) {
    const Vec<3> q{u(rng), u(rng), u(rng)};
    const double r = std::sqrt(squared_norm<3>(q));
    const Vec<3> f = exponential_flip<3>(q, 1.3);
    const double rf = std::sqrt(squared_norm<3>(f));
    EXPECT_NEAR(rf, std::pow(r, 1.0 - 1.3), 1e-12 * rf);
    // Same direction: f is a positive multiple of q.
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(f[k] / rf, q[k] / r, 1e-12);
  }
}

TEST(ExponentialFlip, OriginStaysAndNearerPointsGoFarther) {
  EXPECT_EQ((exponential_flip<2>(Vec<2>{0.0, 0.0}, 1.3)), (Vec<2>{0.0, 0.0}));
  double previous = 0.0;
  for (double r = 1.0; r > 1e-3; r *= 0.9) {
    const double rf = std::sqrt(squared_norm<2>(exponential_flip<2>(Vec<2>{r * 0.6, r * 0.8}, 1.3)));
    EXPECT_GT(rf, previous);
    previous = rf;
  }
}

TEST(SphericalFlip, MirrorsInTheSphereOfRadiusR) {
  const double R = 3.0;
  for (double r : {0.1, 0.5, 1.0}) {
    const Vec<3> q{0.0, r * 0.6, r * 0.8};
    const Vec<3> f = spherical_flip<3>(q, R);
    EXPECT_NEAR(std::sqrt(squared_norm<3>(f)), 2.0 * R - r, 1e-12);
    EXPECT_GT(f[2], 0.0);
  }
  EXPECT_EQ((spherical_flip<3>(Vec<3>{}, R)), (Vec<3>{}));
}

// Regression (issue 15): gamma = 1e308 flipped neighbours to infinity and GMP raised SIGFPE inside
// the hull; |q| below 2^-511 squared to zero and the particle flipped onto the viewpoint. Every
// image is now finite, on q's ray, at |q|^(1 - gamma) or the clamp radius, whichever is nearer.
TEST(ExponentialFlip, ExtremeOffsetsAndExponentsStayFiniteOnTheirRay) {
  struct Case {
    Vec<3> q;
    double gamma;
    double log2_norm;  // log2 |q|, exact for these q
  };
  for (const Case& c : {Case{{0x1p-1000, 0.0, 0.0}, 1.3, -1000.0}, Case{{0.0, 0.0, 0x1p-1074}, 2.0, -1074.0},
                        Case{{0.0, 0.25, 0.0}, 1e308, -2.0}, Case{{0.0, -0x1p-600, 0.0}, 1.5, -600.0},
                        Case{{0x1p-300, 0.0, 0.0}, 2.0, -300.0}}) {
    const Vec<3> f = exponential_flip<3>(c.q, c.gamma);
    for (int k = 0; k < 3; ++k) ASSERT_TRUE(std::isfinite(f[k]));
    const double expected = std::exp2(std::min(400.0, (1.0 - c.gamma) * c.log2_norm));
    EXPECT_NEAR(std::sqrt(squared_norm<3>(f)) / expected, 1.0, 1e-9) << c.log2_norm << " " << c.gamma;
    for (int k = 0; k < 3; ++k) EXPECT_GE(f[k] * c.q[k], 0.0);
  }
}

TEST(SphericalFlip, SubnormalOffsetsMirrorToTwoR) {
  const Vec<2> f = spherical_flip<2>(Vec<2>{0x1p-1074, 0.0}, 1e6);
  EXPECT_EQ(f[0], 2e6);
  EXPECT_EQ(f[1], 0.0);
}

}  // namespace
}  // namespace brink
