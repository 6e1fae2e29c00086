// estimate_rho against a brute-force k-th neighbour median and the lattice's analytic answer; rho from
// a file's h or radius; planar data; the boundary-fraction warning's thresholds.
#include "brink/sampling.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <string>

#include "brink/error.hpp"

namespace brink {
namespace {

std::vector<double> lattice(int n, int dim, double s) {
  std::vector<double> c;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < (dim == 3 ? n : 1); ++k) {
        c.push_back(s * i);
        c.push_back(s * j);
        if (dim == 3) c.push_back(s * k);
      }
  return c;
}

// 2 x the median over all particles of the distance to the (2 dim)-th nearest other, by brute force.
double brute_force_rho(const std::vector<double>& c, int dim) {
  const std::size_t n = c.size() / dim, k = 2 * static_cast<std::size_t>(dim);
  std::vector<double> kth;
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<double> d2;
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      double s = 0;
      for (int a = 0; a < dim; ++a)
        s += (c[j * dim + a] - c[i * dim + a]) * (c[j * dim + a] - c[i * dim + a]);
      d2.push_back(s);
    }
    std::nth_element(d2.begin(), d2.begin() + static_cast<std::ptrdiff_t>(k - 1), d2.end());
    kth.push_back(std::sqrt(d2[k - 1]));
  }
  std::nth_element(kth.begin(), kth.begin() + static_cast<std::ptrdiff_t>(n / 2), kth.end());
  return 2 * kth[n / 2];
}

TEST(EstimateRho, IsTwiceTheSpacingOfALattice) {
  EXPECT_EQ(estimate_rho(lattice(20, 3, 0.5), 3), 1.0);
  EXPECT_EQ(estimate_rho(lattice(40, 2, 0.25), 2), 0.5);
}

TEST(EstimateRho, EqualsTheBruteForceMedianOnJitteredAndClusteredSets) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (int dim : {2, 3}) {
    std::vector<double> c = lattice(dim == 3 ? 12 : 40, dim, 0.1);
    for (double& v : c) v += 0.1 * u(rng);
    // A dense clump and a far droplet: neither may break the search.
    for (int i = 0; i < 50; ++i)
      for (int a = 0; a < dim; ++a) c.push_back(0.5 + 0.001 * u(rng));
    for (int a = 0; a < dim; ++a) c.push_back(1e4);
    EXPECT_EQ(estimate_rho(c, dim), brute_force_rho(c, dim)) << dim;
  }
}

// Drops of 2 x 2 particles 6 spacings apart: the (2 dim)-th neighbour lies in another drop, and its
// distance would make a rho that merges them; uniform random points pass.
TEST(EstimateRho, RefusesClustersSmallerThanItsNeighbourhood) {
  for (int dim : {2, 3}) {
    std::vector<double> c;
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        for (int k = 0; k < (dim == 3 ? 6 : 1); ++k)
          for (int corner = 0; corner < 4; ++corner) {
            c.push_back(7.0 * i + (corner & 1));
            c.push_back(7.0 * j + ((corner >> 1) & 1));
            if (dim == 3) c.push_back(7.0 * k);
          }
    try {
      estimate_rho(c, dim);
      ADD_FAILURE() << "no error in " << dim << "D";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("clustered"), std::string::npos) << e.what();
    }
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0.0, 10.0);
    std::vector<double> random(static_cast<std::size_t>(dim) * 3000);
    for (double& v : random) v = u(rng);
    EXPECT_NO_THROW(estimate_rho(random, dim)) << dim;
  }
}

TEST(EstimateRho, RefusesWhatItCannotMeasure) {
  EXPECT_THROW(estimate_rho(std::vector<double>(3 * 6, 0.0), 3), InputError);    // 6 particles < 7
  EXPECT_THROW(estimate_rho(std::vector<double>(3 * 100, 1.0), 3), InputError);  // all duplicates
  std::vector<double> nan = lattice(5, 3, 1.0);
  nan[4] = std::nan("");
  EXPECT_THROW(estimate_rho(nan, 3), InputError);
  EXPECT_THROW(estimate_rho(lattice(5, 3, 1.0), 4), InputError);
}

io::ParticleData with_attribute(const std::string& name, const std::vector<double>& values) {
  io::ParticleData data;
  data.dim = 3;
  data.coordinates = lattice(20, 3, 0.5);
  const io::AttributeValues a{
      {name, brink::io::AttributeType::float64, 1},
      {reinterpret_cast<const std::byte*>(values.data()), values.size() * sizeof(double)}};
  io::set_attributes(data, std::span<const io::AttributeValues>(&a, 1));
  return data;
}

TEST(RhoFromAttributes, SmoothingLengthIsRhoAndARadiusIsHalfOfIt) {
  std::vector<double> h(8000, 0.026);
  h[3] = 0.03;  // a varying h: the median
  const auto from_h = rho_from_attributes(with_attribute("h", h));
  ASSERT_TRUE(from_h);
  EXPECT_EQ(from_h->rho, 0.026);
  EXPECT_EQ(rho_from_attributes(with_attribute("SmoothingLength", h))->rho, 0.026);
  EXPECT_EQ(rho_from_attributes(with_attribute("radius", std::vector<double>(8000, 0.25)))->rho, 0.5);
  EXPECT_FALSE(rho_from_attributes(with_attribute("mass", h)));
  h[0] = 0;  // not a smoothing length
  EXPECT_FALSE(rho_from_attributes(with_attribute("h", h)));
  // choose_rho falls back to the sampling: the lattice's 2 s.
  EXPECT_EQ(choose_rho(with_attribute("mass", h)).rho, 1.0);
}

TEST(ConstantAxis, FindsTheFlatCoordinate) {
  std::vector<double> c = lattice(4, 3, 1.0);
  EXPECT_EQ(constant_axis(c, 3), -1);
  for (std::size_t i = 2; i < c.size(); i += 3) c[i] = 0.25;
  EXPECT_EQ(constant_axis(c, 3), 2);
  for (std::size_t i = 0; i < c.size(); i += 3) c[i] = -1;
  EXPECT_EQ(constant_axis(c, 3), 0);
  EXPECT_EQ(constant_axis(std::vector<double>{1, 2, 3}, 3), -1);  // one particle
}

TEST(BoundaryFractionWarning, FlagsOnlyImplausibleFractions) {
  EXPECT_NE(boundary_fraction_warning(4169, 4169, 0.0125, "--rho auto").find("below the particle spacing"),
            std::string::npos);
  EXPECT_NE(boundary_fraction_warning(901, 1000, 1, "--rho auto").find("90.1%"), std::string::npos);
  EXPECT_EQ(boundary_fraction_warning(900, 1000, 1, "--rho auto"), "");
  EXPECT_EQ(boundary_fraction_warning(1, 1000, 1, "--rho auto"), "");
  EXPECT_NE(boundary_fraction_warning(0, 1000, 1, "--rho auto").find("far above"), std::string::npos);
  EXPECT_NE(boundary_fraction_warning(9, 10000, 1, "--rho auto").find("far above"), std::string::npos);
  EXPECT_EQ(boundary_fraction_warning(999, 999, 1, "--rho auto"), "");  // small sets: no verdict
  // The caller's own way to ask for the estimate is the one suggested.
  EXPECT_NE(boundary_fraction_warning(0, 1000, 1, "rho='auto'").find("(try rho='auto')"), std::string::npos);
}

TEST(RefusePlanar, NamesTheAxisTheValueAndTheCallersRemedy) {
  std::vector<double> c = lattice(4, 3, 1.0);
  EXPECT_NO_THROW(refuse_planar(c, 3, "x"));
  for (std::size_t i = 1; i < c.size(); i += 3) c[i] = 0.5;
  try {
    refuse_planar(c, 3, "use --dim 2");
    FAIL() << "planar data accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "planar: every particle has y = 0.5, and a 3-D run would flag every particle; use --dim 2");
  }
  EXPECT_NO_THROW(refuse_planar(std::vector<double>{0, 0, 1, 0}, 2, "x"));  // 2-D: nothing to refuse
}

}  // namespace
}  // namespace brink
