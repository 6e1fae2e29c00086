// Marrone et al. 2010 detector: eigenvalue of the renormalisation matrix and the scan region.
#include <gtest/gtest.h>

#include <cmath>

#include "boundary_cases.hpp"
#include "brink/methods.hpp"
#include "methods/fields.hpp"
#include "sph/small_matrix.hpp"
#include "sph/sph_kernels.hpp"

namespace brink {
namespace {

MarroneOptions options(double h = 2.0) {
  MarroneOptions o;
  o.h = h;
  return o;
}

test::Detector detector(const MarroneOptions& o) {
  return [o](std::span<const double> c, int dim) { return marrone_boundary(c, dim, o); };
}

TEST(Marrone, LatticeBall) {
  test::expect_ball(detector(options()), 2, 16.0, 4.0);
  test::expect_ball(detector(options()), 3, 10.0, 4.0);
}

TEST(Marrone, LatticeSlabFlagsTheFaceLayers) {
  test::expect_slab(detector(options()), 2, 1);
  test::expect_slab(detector(options()), 3, 1);
}

// With h = 4 spacings the second and third layers have lambda near 0.54 and 0.64, in (0.2, 0.75];
// the scan region finds the layers above them, so they stay interior.
TEST(Marrone, ScanRegionClearsTheUndecidedLayers) {
  for (int dim : {2, 3}) {
    const std::vector<double> c = test::lattice_slab(dim, 19, 14);
    MarroneOptions o = options(4.0);
    o.reference_density = 1.0;
    const methods::MarroneFields f = methods::marrone_fields(c, dim, o);
    for (int k : {12, 11}) {
      const std::size_t i = test::slab_centre(dim, 19, k);
      EXPECT_GT(f.lambda[i], 0.2) << dim << "D layer " << k;
      EXPECT_LE(f.lambda[i], 0.75) << dim << "D layer " << k;
      EXPECT_EQ(f.flag[i], 0) << dim << "D layer " << k;
    }
    EXPECT_EQ(f.flag[test::slab_centre(dim, 19, 13)], 1);
  }
}

TEST(Marrone, IsolatedParticles) {
  test::expect_isolated(detector(options()), 2);
  test::expect_isolated(detector(options()), 3);
}

// lambda is 1 with a full kernel, 1/2 on a flat face (the kernel cut in half) and 0 alone; the face
// normal points out of the slab.
TEST(Marrone, EigenvalueInsideOnAFaceAndAlone) {
  for (int dim : {2, 3}) {
    const int width = dim == 3 ? 17 : 31, layers = 16;
    const std::vector<double> c = test::lattice_slab(dim, width, layers);
    MarroneOptions o = options();
    o.reference_density = 1.0;
    o.lambda_interior = 0.6;  // scan the face layer, so its normal is computed
    const methods::MarroneFields f = methods::marrone_fields(c, dim, o);
    EXPECT_NEAR(f.lambda[test::slab_centre(dim, width, layers / 2)], 1.0, 2e-3) << dim << "D";
    const std::size_t top = test::slab_centre(dim, width, layers - 1);
    EXPECT_NEAR(f.lambda[top], 0.5, 2e-3) << dim << "D";
    for (int k = 0; k < dim - 1; ++k) EXPECT_NEAR(f.normal[top * dim + k], 0.0, 1e-9);
    EXPECT_NEAR(f.normal[top * dim + dim - 1], 1.0, 1e-9);
    const std::vector<double> alone(dim, 3.0);
    EXPECT_EQ(methods::marrone_fields(alone, dim, options()).lambda[0], 0.0);
  }
}

// lambda from the grid against the smallest eigenvalue of the matrix summed over all pairs.
TEST(Marrone, EigenvalueMatchesDirectEvaluation) {
  const int dim = 3;
  const double h = 0.7;
  const std::vector<double> c = test::random_cloud(dim, 300, 5.0);
  const std::size_t n = c.size() / dim;
  MarroneOptions o = options(h);
  o.reference_density = 3.0;
  const methods::MarroneFields f = methods::marrone_fields(c, dim, o);
  const sph::WendlandC2<3> w(h);
  for (std::size_t i = 0; i < n; ++i) {
    sph::Matrix<3> b{};
    for (std::size_t j = 0; j < n; ++j) {
      double r[3], r2 = 0.0;
      for (int k = 0; k < 3; ++k) {
        r[k] = c[i * 3 + k] - c[j * 3 + k];
        r2 += r[k] * r[k];
      }
      for (int a = 0; a < 3; ++a)
        for (int e = 0; e < 3; ++e) b[a][e] -= w.grad_factor(r2) * r[a] * r[e] / 3.0;
    }
    EXPECT_NEAR(f.lambda[i], sph::smallest_eigenvalue<3>(b), 1e-10) << "particle " << i;
  }
}

}  // namespace
}  // namespace brink
