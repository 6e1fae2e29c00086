// The SPH kernels: normalisation, support, gradient and the second-moment identity, each checked by
// direct numerical integration.
#include "sph/sph_kernels.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace brink::sph {
namespace {

// Calls f(kernel, name) for the three kernels at smoothing length h.
template <int D, class F>
void for_each_kernel(double h, F&& f) {
  f(Poly6<D>(h), "poly6");
  f(CubicSpline<D>(h), "cubic_spline");
  f(WendlandC2<D>(h), "wendland_c2");
}

// Integral over space of g(r) for a radial integrand, by composite Simpson on [0, support].
template <int D, class G>
double radial_integral(double support, G&& g) {
  const int n = 20000;
  const double dr = support / n;
  double sum = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double r = i * dr;
    const double shell = D == 3 ? 4.0 * std::numbers::pi * r * r : 2.0 * std::numbers::pi * r;
    const double weight = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    sum += weight * shell * g(r);
  }
  return sum * dr / 3.0;
}

template <int D>
void expect_unit_integral() {
  for_each_kernel<D>(0.7, [](const auto& w, const char* name) {
    const double integral = radial_integral<D>(w.support(), [&](double r) { return w.value(r * r); });
    EXPECT_NEAR(integral, 1.0, 1e-9) << name << " in " << D << "D";
  });
}

TEST(SphKernels, IntegrateToOneIn2D) {
  expect_unit_integral<2>();
}
TEST(SphKernels, IntegrateToOneIn3D) {
  expect_unit_integral<3>();
}

// A Cartesian midpoint sum over a fine grid, which does not lean on radial symmetry.
template <int D>
void expect_unit_cartesian_sum() {
  for_each_kernel<D>(1.0, [](const auto& w, const char* name) {
    const double step = w.support() / 40.0;
    const int m = 40;
    double sum = 0.0;
    for (int z = (D == 3 ? -m : 0); z <= (D == 3 ? m : 0); ++z)
      for (int y = -m; y <= m; ++y)
        for (int x = -m; x <= m; ++x) {
          const double r2 = step * step * (x * x + y * y + z * z);
          sum += w.value(r2);
        }
    EXPECT_NEAR(sum * std::pow(step, D), 1.0, 1e-4) << name << " in " << D << "D";
  });
}

TEST(SphKernels, LatticeSumIsOneIn2D) {
  expect_unit_cartesian_sum<2>();
}
TEST(SphKernels, LatticeSumIsOneIn3D) {
  expect_unit_cartesian_sum<3>();
}

template <int D>
void expect_support() {
  for_each_kernel<D>(1.3, [](const auto& w, const char* name) {
    const double s = w.support();
    EXPECT_DOUBLE_EQ(s, w.support_factor * 1.3) << name;
    EXPECT_GT(w.value(0.0), 0.0) << name;
    EXPECT_GT(w.value(0.99 * s * 0.99 * s), 0.0) << name;
    EXPECT_EQ(w.value(s * s), 0.0) << name;
    EXPECT_EQ(w.value(4.0 * s * s), 0.0) << name;
    EXPECT_EQ(w.grad_factor(s * s), 0.0) << name;
    EXPECT_LT(w.grad_factor(0.25 * s * s), 0.0) << name;  // W decreases outward
  });
}

TEST(SphKernels, VanishAtAndBeyondSupport2D) {
  expect_support<2>();
}
TEST(SphKernels, VanishAtAndBeyondSupport3D) {
  expect_support<3>();
}

// grad_factor(r^2) * r must equal dW/dr, here by central differences.
template <int D>
void expect_gradient_matches_derivative() {
  for_each_kernel<D>(0.9, [](const auto& w, const char* name) {
    for (double t : {0.05, 0.3, 0.45, 0.55, 0.8, 0.95}) {
      const double r = t * w.support(), e = 1e-6;
      const double derivative = (w.value((r + e) * (r + e)) - w.value((r - e) * (r - e))) / (2 * e);
      EXPECT_NEAR(w.grad_factor(r * r) * r, derivative, 1e-6 * std::abs(w.value(0.0)))
          << name << " at r = " << r;
    }
  });
}

TEST(SphKernels, GradientIsDerivative2D) {
  expect_gradient_matches_derivative<2>();
}
TEST(SphKernels, GradientIsDerivative3D) {
  expect_gradient_matches_derivative<3>();
}

// -int W'(r) / r x_a x_b dV = delta_ab: the full-kernel value of Marrone's matrix. Radially, the
// trace is -int W'(r) r dV = d.
template <int D>
void expect_second_moment_identity() {
  for_each_kernel<D>(1.1, [](const auto& w, const char* name) {
    const double trace =
        radial_integral<D>(w.support(), [&](double r) { return -w.grad_factor(r * r) * r * r; });
    EXPECT_NEAR(trace, D, 1e-7) << name;
  });
}

TEST(SphKernels, SecondMomentIsIdentity2D) {
  expect_second_moment_identity<2>();
}
TEST(SphKernels, SecondMomentIsIdentity3D) {
  expect_second_moment_identity<3>();
}

TEST(SphKernels, DispatchPicksTheNamedKernel) {
  const double h = 0.8;
  EXPECT_EQ(with_kernel<3>(SphKernel::poly6, h, [](const auto& w) { return w.value(0.0); }),
            Poly6<3>(h).value(0.0));
  EXPECT_EQ(with_kernel<2>(SphKernel::cubic_spline, h, [](const auto& w) { return w.value(0.0); }),
            CubicSpline<2>(h).value(0.0));
  EXPECT_EQ(with_kernel<3>(SphKernel::wendland_c2, h, [](const auto& w) { return w.value(0.0); }),
            WendlandC2<3>(h).value(0.0));
}

}  // namespace
}  // namespace brink::sph
