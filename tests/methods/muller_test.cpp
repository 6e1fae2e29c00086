// Müller et al. 2003 colour-field detector.
#include <gtest/gtest.h>

#include <cmath>

#include "boundary_cases.hpp"
#include "brink/methods.hpp"
#include "methods/fields.hpp"
#include "sph/sph_kernels.hpp"

namespace brink {
namespace {

MullerOptions options(double h = 2.0) {
  MullerOptions o;
  o.h = h;
  return o;
}

test::Detector detector(const MullerOptions& o) {
  return [o](std::span<const double> c, int dim) { return muller_boundary(c, dim, o); };
}

TEST(Muller, LatticeBall) {
  test::expect_ball(detector(options()), 2, 16.0, 2.0);
  test::expect_ball(detector(options()), 3, 10.0, 2.0);
}

// With h = 2 spacings the face layer has |n| h of about 1.0 and the next 0.25 (< 0.323).
TEST(Muller, LatticeSlabFlagsTheFaceLayers) {
  test::expect_slab(detector(options()), 2, 1);
  test::expect_slab(detector(options()), 3, 1);
}

TEST(Muller, IsolatedParticles) {
  test::expect_isolated(detector(options()), 2);
  test::expect_isolated(detector(options()), 3);
}

// Without the isolation rule the bare colour-field test calls an isolated particle interior: its
// gradient is exactly 0.
TEST(Muller, BareTestMissesIsolatedParticles) {
  MullerOptions o = options();
  o.isolated_is_boundary = false;
  const std::vector<double> alone = {0.5, 0.5, 0.5};
  EXPECT_EQ(methods::muller_fields(alone, 3, o).gradient_h[0], 0.0);
  EXPECT_EQ(muller_boundary(alone, 3, o), std::vector<std::uint8_t>{0});
}

// |grad c| h from the grid against a direct sum over all pairs: c = sum_j W_ij / n_j.
TEST(Muller, GradientMatchesDirectEvaluation) {
  const int dim = 3;
  const double h = 1.1;
  const std::vector<double> c = test::random_cloud(dim, 300, 5.0);
  const std::size_t n = c.size() / dim;
  const sph::Poly6<3> w(h);
  std::vector<double> density(n, 0.0);
  auto r2_of = [&](std::size_t i, std::size_t j) {
    double s = 0.0;
    for (int k = 0; k < dim; ++k) s += (c[i * dim + k] - c[j * dim + k]) * (c[i * dim + k] - c[j * dim + k]);
    return s;
  };
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) density[i] += w.value(r2_of(i, j));
  const methods::MullerFields f = methods::muller_fields(c, dim, options(h));
  for (std::size_t i = 0; i < n; ++i) {
    double g[3] = {0, 0, 0};
    for (std::size_t j = 0; j < n; ++j)
      for (int k = 0; k < dim; ++k)
        g[k] += w.grad_factor(r2_of(i, j)) / density[j] * (c[i * dim + k] - c[j * dim + k]);
    EXPECT_NEAR(f.gradient_h[i], test::norm(g, dim) * h, 1e-10) << "particle " << i;
  }
}

// By symmetry the gradient vanishes deep in a lattice.
TEST(Muller, GradientVanishesDeepInALattice) {
  const std::vector<double> c = test::lattice_slab(3, 21, 16);
  const methods::MullerFields f = methods::muller_fields(c, 3, options(4.0));
  EXPECT_NEAR(f.gradient_h[test::slab_centre(3, 21, 8)], 0.0, 1e-12);
  EXPECT_GT(f.gradient_h[test::slab_centre(3, 21, 15)], 1.0);
}

// |n| h is unit-free: scaling the data and h together leaves it, and so the flags, unchanged.
TEST(Muller, ThresholdIsUnitFree) {
  const std::vector<double> c = test::lattice_ball(3, 6.0, 0.2);
  std::vector<double> scaled = c;
  for (double& v : scaled) v *= 1e-3;
  const methods::MullerFields a = methods::muller_fields(c, 3, options(2.0));
  const methods::MullerFields b = methods::muller_fields(scaled, 3, options(2e-3));
  for (std::size_t i = 0; i < a.gradient_h.size(); ++i) EXPECT_NEAR(a.gradient_h[i], b.gradient_h[i], 1e-9);
  EXPECT_EQ(muller_boundary(c, 3, options(2.0)), muller_boundary(scaled, 3, options(2e-3)));
}

}  // namespace
}  // namespace brink
