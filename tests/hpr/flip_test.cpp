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

// Regression (issue 15): gamma = 1e308 or a particle 1e-300 from the viewpoint flipped to infinity,
// and GMP raised SIGFPE inside the hull. The image stays finite, on q's ray, at the clamp radius.
TEST(ExponentialFlip, OverflowingImagesAreClampedAlongTheirRay) {
  for (const auto& [q, gamma] :
       {std::pair{Vec<3>{1e-300, 0.0, 2e-300}, 1.3}, std::pair{Vec<3>{0.3, 0.1, 0.2}, 1e308},
        std::pair{Vec<3>{5e-324, 0.0, 0.0}, 2.0}}) {
    const Vec<3> f = exponential_flip<3>(q, gamma);
    for (int k = 0; k < 3; ++k) ASSERT_TRUE(std::isfinite(f[k]));
    EXPECT_NEAR(std::sqrt(squared_norm<3>(f)), kMaxFlipRadius, 1e-12 * kMaxFlipRadius);
    for (int k = 0; k < 3; ++k) EXPECT_GE(f[k] * q[k], 0.0);
  }
}

TEST(SphericalFlip, SubnormalOffsetsStayFinite) {
  const Vec<2> f = spherical_flip<2>(Vec<2>{5e-324, 0.0}, 1e6);
  EXPECT_TRUE(std::isfinite(f[0]));
  EXPECT_NEAR(f[0], 2e6, 1e-6);
  EXPECT_EQ(f[1], 0.0);
}

}  // namespace
}  // namespace brink
