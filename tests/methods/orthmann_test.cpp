// Orthmann et al. 2013 detector: the SPH surface area a particle carries.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <numeric>

#include "boundary_cases.hpp"
#include "brink/methods.hpp"
#include "methods/fields.hpp"
#include "sph/sph_kernels.hpp"

namespace brink {
namespace {

OrthmannOptions options(double h = 2.0) {
  OrthmannOptions o;
  o.h = h;
  return o;
}

test::Detector detector(const OrthmannOptions& o) {
  return [o](std::span<const double> c, int dim) { return orthmann_boundary(c, dim, o); };
}

TEST(Orthmann, LatticeBall) {
  test::expect_ball(detector(options()), 2, 16.0, 4.0);
  test::expect_ball(detector(options()), 3, 10.0, 4.0);
}

// With h = 2 spacings the two outer layers carry 0.66 and 0.30 of a particle's cross-section and the
// third 0.05: two layers per face are flagged.
TEST(Orthmann, LatticeSlabFlagsTwoLayersPerFace) {
  test::expect_slab(detector(options()), 2, 2);
  test::expect_slab(detector(options()), 3, 2);
}

TEST(Orthmann, IsolatedParticles) {
  test::expect_isolated(detector(options()), 2);
  test::expect_isolated(detector(options()), 3);
}

// On a lattice slab the areas down one face's column add up to the full-kernel second moment
// M = sum_j -W'(r_j) / r_j z_j^2 over the unit lattice (1 up to the lattice error): pairs inside the
// face half cancel, and pairs across the mid-plane at separation m count m times.
template <int D>
void expect_column_identity(double h) {
  const int width = D == 3 ? 17 : 31, layers = 20;
  const std::vector<double> c = test::lattice_slab(D, width, layers);
  OrthmannOptions o = options(h);
  o.reference_density = 1.0;  // the lattice's; too few slab particles have a full kernel
  const methods::OrthmannFields f = methods::orthmann_fields(c, D, o);
  double column = 0.0;
  for (int k = layers / 2; k < layers; ++k) column += f.area[test::slab_centre(D, width, k)];
  const sph::CubicSpline<D> w(h);
  const int m = static_cast<int>(std::ceil(w.support()));
  double moment = 0.0;
  for (int z = -m; z <= m; ++z)
    for (int y = (D == 3 ? -m : 0); y <= (D == 3 ? m : 0); ++y)
      for (int x = -m; x <= m; ++x) moment -= w.grad_factor(double(x * x + y * y + z * z)) * z * z;
  EXPECT_NEAR(column, moment, 1e-9) << D << "D, h = " << h;
  EXPECT_NEAR(moment, 1.0, 1.2e-2) << D << "D, h = " << h;
}

TEST(Orthmann, ColumnAreasSumToTheFaceArea) {
  for (double h : {1.5, 2.0, 3.0}) {
    expect_column_identity<2>(h);
    expect_column_identity<3>(h);
  }
}

// Summed over a lattice ball the areas give the area of the sphere through the outermost particles,
// radius r - 1/2 with r the radius of the ball that has the particles' volume: on a curved surface
// the colour field's fall is weighed where the particles are.
TEST(Orthmann, AreasSumToTheSurfaceThroughTheOuterLayer) {
  for (int dim : {2, 3}) {
    const std::vector<double> c = test::lattice_ball(dim, dim == 3 ? 12.0 : 24.0);
    const double n = double(c.size()) / dim;
    const methods::OrthmannFields f = methods::orthmann_fields(c, dim, options());
    const double volume = n / f.reference_density;
    const double r = (dim == 3 ? std::cbrt(3.0 * volume / (4.0 * std::numbers::pi))
                               : std::sqrt(volume / std::numbers::pi)) -
                     0.5;
    const double surface = dim == 3 ? 4.0 * std::numbers::pi * r * r : 2.0 * std::numbers::pi * r;
    const double total = std::accumulate(f.area.begin(), f.area.end(), 0.0);
    EXPECT_NEAR(total / surface, 1.0, 0.01) << dim << "D";
  }
}

// The area ratio is unit-free: scaling the data and h together leaves it unchanged.
TEST(Orthmann, AreaRatioIsUnitFree) {
  const std::vector<double> c = test::lattice_ball(3, 6.0, 0.2);
  std::vector<double> scaled = c;
  for (double& v : scaled) v *= 250.0;
  const methods::OrthmannFields a = methods::orthmann_fields(c, 3, options(2.0));
  const methods::OrthmannFields b = methods::orthmann_fields(scaled, 3, options(500.0));
  for (std::size_t i = 0; i < a.area.size(); ++i) {
    EXPECT_NEAR(a.area_ratio[i], b.area_ratio[i], 1e-9);
    EXPECT_NEAR(a.area[i] * 250.0 * 250.0, b.area[i], 1e-9 * b.area[i] + 1e-9);
  }
}

}  // namespace
}  // namespace brink
