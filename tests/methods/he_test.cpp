// He et al. 2012 detector: centre-of-mass offset or low density.
#include <gtest/gtest.h>

#include <cmath>

#include "boundary_cases.hpp"
#include "brink/methods.hpp"
#include "methods/fields.hpp"
#include "sph/sph_kernels.hpp"

namespace brink {
namespace {

HeOptions options(double h = 2.0) {
  HeOptions o;
  o.h = h;
  return o;
}

test::Detector detector(const HeOptions& o) {
  return [o](std::span<const double> c, int dim) { return he_boundary(c, dim, o); };
}

TEST(He, LatticeBall) {
  test::expect_ball(detector(options()), 2, 16.0, 4.0);
  test::expect_ball(detector(options()), 3, 10.0, 4.0);
}

// With h = 2 spacings the face layer sits 0.32 h off its centre of mass with 0.68 of the rest density;
// the next layer 0.10 h and 0.92: only the faces are flagged.
TEST(He, LatticeSlabFlagsTheFaceLayers) {
  test::expect_slab(detector(options()), 2, 1);
  test::expect_slab(detector(options()), 3, 1);
}

TEST(He, IsolatedParticles) {
  test::expect_isolated(detector(options()), 2);
  test::expect_isolated(detector(options()), 3);
}

// A one-particle-thin sheet has every centre of mass on its particle; the density test finds it.
TEST(He, ThinSheetIsCaughtByTheDensityTest) {
  const std::vector<double> block = test::lattice_slab(3, 12, 12);
  std::vector<double> c = block;
  for (int y = 0; y < 12; ++y)
    for (int x = 0; x < 12; ++x) c.insert(c.end(), {double(x), double(y), 40.0});  // far above the block
  const methods::HeFields f = methods::he_fields(c, 3, options());
  const std::size_t sheet_centre = block.size() / 3 + 6 * 12 + 6;
  EXPECT_NEAR(f.offset_h[sheet_centre], 0.0, 1e-12);
  EXPECT_LT(f.density_ratio[sheet_centre], 0.75);
  EXPECT_EQ(he_boundary(c, 3, options())[sheet_centre], 1);
}

// Offsets and densities from the grid against direct sums over all pairs.
TEST(He, FieldsMatchDirectEvaluation) {
  const int dim = 2;
  const double h = 0.6;
  const std::vector<double> c = test::random_cloud(dim, 400, 8.0);
  const std::size_t n = c.size() / dim;
  const sph::CubicSpline<2> w(h);
  HeOptions o = options(h);
  o.reference_density = 2.0;
  const methods::HeFields f = methods::he_fields(c, dim, o);
  for (std::size_t i = 0; i < n; ++i) {
    double weight = 0.0, centre[2] = {0, 0};
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      const double dx = c[j * 2] - c[i * 2], dy = c[j * 2 + 1] - c[i * 2 + 1];
      const double wt = w.value(dx * dx + dy * dy);
      weight += wt;
      centre[0] += wt * c[j * 2];
      centre[1] += wt * c[j * 2 + 1];
    }
    const double density = (weight + w.value(0.0)) / 2.0;
    EXPECT_NEAR(f.density_ratio[i], density, 1e-12 * density) << "particle " << i;
    if (weight == 0.0) continue;
    const double off[2] = {c[i * 2] - centre[0] / weight, c[i * 2 + 1] - centre[1] / weight};
    EXPECT_NEAR(f.offset_h[i], test::norm(off, 2) / h, 1e-9) << "particle " << i;
  }
}

// Deep in a lattice the centre of mass is the particle and the density the rest density.
TEST(He, DeepLatticeParticleIsCentredAtRestDensity) {
  const std::vector<double> c = test::lattice_slab(3, 17, 17);
  const methods::HeFields f = methods::he_fields(c, 3, options());
  const std::size_t mid = test::slab_centre(3, 17, 8);
  EXPECT_NEAR(f.offset_h[mid], 0.0, 1e-12);
  EXPECT_NEAR(f.density_ratio[mid], 1.0, 1e-9);  // the 90th percentile is the full-kernel density
}

}  // namespace
}  // namespace brink
