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

}  // namespace
}  // namespace brink
