// SPH number densities: the grid-based sums against brute force, the lattice density, and the
// reference (rest) density taken from the data.
#include <gtest/gtest.h>

#include <cmath>

#include "lattice.hpp"
#include "methods/fields.hpp"
#include "sph/density.hpp"
#include "sph/sph_kernels.hpp"

namespace brink::methods {
namespace {

constexpr SphKernel kKernels[] = {SphKernel::poly6, SphKernel::cubic_spline, SphKernel::wendland_c2};

// sum_j W(x_i - x_j) over every pair, without the grid.
template <int D>
std::vector<double> brute_force_density(const std::vector<double>& c, double h, SphKernel kind) {
  const std::size_t n = c.size() / D;
  std::vector<double> out(n, 0.0);
  sph::with_kernel<D>(kind, h, [&](const auto& w) {
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) {
        double r2 = 0.0;
        for (int k = 0; k < D; ++k) r2 += (c[i * D + k] - c[j * D + k]) * (c[i * D + k] - c[j * D + k]);
        out[i] += w.value(r2);
      }
    return 0;
  });
  return out;
}

template <int D>
void expect_matches_brute_force() {
  const std::vector<double> c = test::random_cloud(D, 400, 6.0);
  for (SphKernel kind : kKernels) {
    const std::vector<double> grid = sph_number_density(c, D, 0.9, kind);
    const std::vector<double> direct = brute_force_density<D>(c, 0.9, kind);
    ASSERT_EQ(grid.size(), direct.size());
    for (std::size_t i = 0; i < grid.size(); ++i)
      EXPECT_NEAR(grid[i], direct[i], 1e-12 * direct[i]) << "particle " << i << ", kernel " << int(kind);
  }
}

TEST(NumberDensity, MatchesBruteForce2D) {
  expect_matches_brute_force<2>();
}
TEST(NumberDensity, MatchesBruteForce3D) {
  expect_matches_brute_force<3>();
}

// Deep in a unit lattice the sum is a quadrature of a kernel that integrates to 1, so the density is 1
// up to the kernel's discretisation error: below 0.6% once the support spans 3 spacings, below 0.15%
// at 4.
TEST(NumberDensity, InteriorLatticeDensityIsLatticeDensity) {
  struct Case {
    SphKernel kernel;
    double h, tolerance;
  };
  const Case cases[] = {{SphKernel::poly6, 3.0, 6e-3},        {SphKernel::poly6, 4.0, 1.5e-3},
                        {SphKernel::cubic_spline, 1.5, 6e-3}, {SphKernel::cubic_spline, 2.0, 1.5e-3},
                        {SphKernel::wendland_c2, 1.5, 6e-3},  {SphKernel::wendland_c2, 2.0, 1.5e-3}};
  for (int dim : {2, 3}) {
    const std::vector<double> ball = test::lattice_ball(dim, dim == 3 ? 8.0 : 14.0);
    std::size_t centre = 0;
    while (test::norm(&ball[centre * dim], dim) > 0.0) ++centre;
    for (const Case& k : cases) {
      const std::vector<double> n = sph_number_density(ball, dim, k.h, k.kernel);
      EXPECT_NEAR(n[centre], 1.0, k.tolerance) << dim << "D, kernel " << int(k.kernel) << ", h " << k.h;
    }
  }
}

// Scaling every length by s scales a density by s^-d; a shift far from zero changes nothing.
TEST(NumberDensity, ScalesWithLengthAndIgnoresShift) {
  const std::vector<double> c = test::random_cloud(3, 300, 5.0);
  const std::vector<double> base = sph_number_density(c, 3, 1.0, SphKernel::cubic_spline);
  std::vector<double> scaled = c, shifted = c;
  for (double& v : scaled) v *= 4.0;
  for (double& v : shifted) v += 1e5;
  const std::vector<double> s = sph_number_density(scaled, 3, 4.0, SphKernel::cubic_spline);
  const std::vector<double> t = sph_number_density(shifted, 3, 1.0, SphKernel::cubic_spline);
  for (std::size_t i = 0; i < base.size(); ++i) {
    EXPECT_NEAR(s[i] * 64.0, base[i], 1e-12 * base[i]);
    EXPECT_NEAR(t[i], base[i], 1e-9 * base[i]);
  }
}

TEST(ReferenceDensity, IsTheNearestRankPercentile) {
  const std::vector<double> v = {5, 3, 9, 1, 7, 2, 8, 4, 10, 6};
  EXPECT_EQ(sph::reference_density(v, 0.9, 0.0), 9.0);
  EXPECT_EQ(sph::reference_density(v, 1.0, 0.0), 10.0);
  EXPECT_EQ(sph::reference_density(v, 0.05, 0.0), 1.0);
  EXPECT_EQ(sph::reference_density(v, 0.5, 0.0), 5.0);
  EXPECT_EQ(sph::reference_density(v, 0.9, 2.5), 2.5);  // a given density wins
  EXPECT_EQ(sph::reference_density({}, 0.9, 0.0), 0.0);
}

}  // namespace
}  // namespace brink::methods
