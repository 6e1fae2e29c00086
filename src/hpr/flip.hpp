// The inversions of hidden point removal. Inputs are points relative to the viewpoint, already scaled
// so the neighbourhood is the unit ball (|q| <= 1).
#pragma once

#include <cmath>

#include "brink/options.hpp"
#include "spatial/vec.hpp"

namespace brink {

// Flipped points farther out than this are pulled in to it, along their own direction: a particle
// very close to the viewpoint (|q| tiny, or gamma large) would otherwise flip to infinity, which no
// hull predicate can take (GMP raised SIGFPE). The hull code is exact for coordinates up to 2^400;
// a point this far out is a hull corner either way.
inline constexpr double kMaxFlipRadius = 0x1p400;

// Exponential flip f(q) = q / |q|^gamma, f(0) = 0 (paper, Eq. 2). Maps the unit ball onto |f| >= 1,
// nearer points farther out.
template <int D>
inline Vec<D> exponential_flip(const Vec<D>& q, double gamma) {
  const double r2 = squared_norm<D>(q);
  if (r2 == 0.0) return Vec<D>{};
  // |q|^-gamma = (|q|^2)^(-gamma/2): one pow, no sqrt.
  const double factor = std::pow(r2, -0.5 * gamma);
  // |f|^2 = factor^2 r2; written so that an infinite factor fails the test too.
  if (!(factor * factor * r2 <= kMaxFlipRadius * kMaxFlipRadius)) return (kMaxFlipRadius / std::sqrt(r2)) * q;
  return factor * q;
}

// Spherical flip of Katz et al. 2007: q + 2 (R - |q|) q / |q|, the mirror image in the sphere of
// radius R; f(0) = 0.
template <int D>
inline Vec<D> spherical_flip(const Vec<D>& q, double radius) {
  const double r = std::sqrt(squared_norm<D>(q));
  if (r == 0.0) return Vec<D>{};
  const double factor = 2.0 * radius / r - 1.0;
  if (std::isfinite(factor)) return factor * q;
  return (2.0 * radius - r) * ((1.0 / r) * q);  // r subnormal: |f| = 2R - r is still finite
}

template <int D>
inline Vec<D> flip(const Vec<D>& q, const DetectOptions& options) {
  return options.flip == FlipKind::exponential ? exponential_flip<D>(q, options.gamma)
                                               : spherical_flip<D>(q, options.spherical_radius);
}

}  // namespace brink
