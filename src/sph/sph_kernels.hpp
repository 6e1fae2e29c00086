// SPH kernels shared by the four kernel-based detectors, in 2D and 3D. Each takes squared distances
// and gives W(r) and grad_factor(r) = W'(r) / r, so that grad_i W(x_i - x_j) = grad_factor * (x_i - x_j);
// the factor stays finite at r = 0 for all three.
#pragma once

#include <cmath>
#include <numbers>

#include "brink/methods.hpp"

namespace brink::sph {

// Müller et al. 2003: W = s (h^2 - r^2)^3 on r < h, s = 315 / (64 pi h^9) in 3D, 4 / (pi h^8) in 2D.
template <int D>
struct Poly6 {
  static constexpr double support_factor = 1.0;
  double h, h2, sigma;
  explicit Poly6(double h_)
      : h(h_),
        h2(h_ * h_),
        sigma(D == 3 ? 315.0 / (64.0 * std::numbers::pi * std::pow(h_, 9))
                     : 4.0 / (std::numbers::pi * std::pow(h_, 8))) {}
  double support() const { return h; }
  double value(double r2) const {
    if (r2 >= h2) return 0.0;
    const double d = h2 - r2;
    return sigma * d * d * d;
  }
  double grad_factor(double r2) const {
    if (r2 >= h2) return 0.0;
    const double d = h2 - r2;
    return -6.0 * sigma * d * d;
  }
};

// Monaghan 1992, M4 cubic B-spline on q = r / h < 2: f = 1 - 3/2 q^2 + 3/4 q^3 (q < 1),
// 1/4 (2 - q)^3 (q < 2); W = s f with s = 1 / (pi h^3) in 3D, 10 / (7 pi h^2) in 2D.
template <int D>
struct CubicSpline {
  static constexpr double support_factor = 2.0;
  double h, inv_h, sigma;
  explicit CubicSpline(double h_)
      : h(h_),
        inv_h(1.0 / h_),
        sigma(D == 3 ? 1.0 / (std::numbers::pi * h_ * h_ * h_) : 10.0 / (7.0 * std::numbers::pi * h_ * h_)) {}
  double support() const { return 2.0 * h; }
  double value(double r2) const {
    const double q = std::sqrt(r2) * inv_h;
    if (q >= 2.0) return 0.0;
    if (q < 1.0) return sigma * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    const double t = 2.0 - q;
    return sigma * 0.25 * t * t * t;
  }
  double grad_factor(double r2) const {
    // W'(r) / r = s / h^2 * f'(q) / q, written so that q = 0 needs no division.
    const double q = std::sqrt(r2) * inv_h;
    if (q >= 2.0) return 0.0;
    const double c = sigma * inv_h * inv_h;
    if (q < 1.0) return c * (-3.0 + 2.25 * q);
    const double t = 2.0 - q;
    return -c * 0.75 * t * t / q;
  }
};

// Wendland 1995 C2 on q = r / h < 2: W = s (1 - q/2)^4 (2q + 1), s = 21 / (16 pi h^3) in 3D,
// 7 / (4 pi h^2) in 2D.
template <int D>
struct WendlandC2 {
  static constexpr double support_factor = 2.0;
  double h, inv_h, sigma;
  explicit WendlandC2(double h_)
      : h(h_),
        inv_h(1.0 / h_),
        sigma(D == 3 ? 21.0 / (16.0 * std::numbers::pi * h_ * h_ * h_)
                     : 7.0 / (4.0 * std::numbers::pi * h_ * h_)) {}
  double support() const { return 2.0 * h; }
  double value(double r2) const {
    const double q = std::sqrt(r2) * inv_h;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    const double t2 = t * t;
    return sigma * t2 * t2 * (2.0 * q + 1.0);
  }
  double grad_factor(double r2) const {
    // dW/dq = -5 s q (1 - q/2)^3, so W'(r) / r = -5 s (1 - q/2)^3 / h^2.
    const double q = std::sqrt(r2) * inv_h;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return -5.0 * sigma * inv_h * inv_h * t * t * t;
  }
};

// Calls f(kernel) with the kernel object of the chosen kind, so the loops inside f are compiled once
// per kernel instead of switching per pair.
template <int D, class F>
decltype(auto) with_kernel(SphKernel kind, double h, F&& f) {
  switch (kind) {
    case SphKernel::poly6:
      return f(Poly6<D>(h));
    case SphKernel::cubic_spline:
      return f(CubicSpline<D>(h));
    case SphKernel::wendland_c2:
      break;
  }
  return f(WendlandC2<D>(h));
}

}  // namespace brink::sph
