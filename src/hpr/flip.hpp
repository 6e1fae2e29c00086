// The inversions of hidden point removal. Inputs are points relative to the viewpoint, already scaled
// so the neighbourhood is the unit ball (|q| <= 1).
#pragma once

#include <cmath>

#include "brink/options.hpp"
#include "spatial/vec.hpp"

namespace brink {

// Exponential flip f(q) = q / |q|^gamma, f(0) = 0 (paper, Eq. 2). Maps the unit ball onto |f| >= 1,
// nearer points farther out.
template <int D>
inline Vec<D> exponential_flip(const Vec<D>& q, double gamma) {
  const double r2 = squared_norm<D>(q);
  if (r2 == 0.0) return Vec<D>{};
  // |q|^-gamma = (|q|^2)^(-gamma/2): one pow, no sqrt.
  return std::pow(r2, -0.5 * gamma) * q;
}

// Spherical flip of Katz et al. 2007: q + 2 (R - |q|) q / |q|, the mirror image in the sphere of
// radius R; f(0) = 0.
template <int D>
inline Vec<D> spherical_flip(const Vec<D>& q, double radius) {
  const double r = std::sqrt(squared_norm<D>(q));
  if (r == 0.0) return Vec<D>{};
  return (2.0 * radius / r - 1.0) * q;
}

template <int D>
inline Vec<D> flip(const Vec<D>& q, const DetectOptions& options) {
  return options.flip == FlipKind::exponential ? exponential_flip<D>(q, options.gamma)
                                               : spherical_flip<D>(q, options.spherical_radius);
}

}  // namespace brink
