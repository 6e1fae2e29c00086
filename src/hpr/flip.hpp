// The inversions of hidden point removal. Inputs are points relative to the viewpoint, already scaled
// so the neighbourhood is the unit ball (|q| <= 1).
#pragma once

#include <algorithm>
#include <cmath>

#include "brink/options.hpp"
#include "spatial/vec.hpp"

namespace brink {

// Flipped points farther out than this are pulled in to it, along their own direction: a particle
// very close to the viewpoint (|q| tiny, or gamma large) would otherwise flip to infinity, which no
// hull predicate can take (GMP raised SIGFPE). The hull code is exact for coordinates up to 2^400;
// a point this far out is a hull corner either way.
inline constexpr double kMaxFlipRadius = 0x1p400;

// |q|^2 underflows (|q| < 2^-511): q is scaled up by 2^600 first, exactly, and |f| = |q|^(1 - gamma)
// is worked out from logarithms, capped at the clamp radius. Only the zero vector stays at 0 (it
// used to be every q this small, as if the particle were the viewpoint).
template <int D>
inline Vec<D> tiny_exponential_flip(const Vec<D>& q, double gamma) {
  const Vec<D> big = 0x1p600 * q;
  const double r2 = squared_norm<D>(big);
  if (r2 == 0.0) return Vec<D>{};
  const double log2_radius = std::min(400.0, (1.0 - gamma) * (0.5 * std::log2(r2) - 600.0));
  return (std::exp2(log2_radius) / std::sqrt(r2)) * big;
}

// Exponential flip f(q) = q / |q|^gamma, f(0) = 0 (paper, Eq. 2). Maps the unit ball onto |f| >= 1,
// nearer points farther out.
template <int D>
inline Vec<D> exponential_flip(const Vec<D>& q, double gamma) {
  const double r2 = squared_norm<D>(q);
  if (r2 < 0x1p-1022) return tiny_exponential_flip<D>(q, gamma);
  // |q|^-gamma = (|q|^2)^(-gamma/2): one pow, no sqrt.
  const double factor = std::pow(r2, -0.5 * gamma);
  // |f|^2 = factor^2 r2, in an order that overflows only when |f|^2 does (r2 <= 1); an infinite
  // factor fails the test too.
  if (!((factor * r2) * factor <= kMaxFlipRadius * kMaxFlipRadius))
    return (kMaxFlipRadius / std::sqrt(r2)) * q;
  return factor * q;
}

// Spherical flip of Katz et al. 2007: q + 2 (R - |q|) q / |q|, the mirror image in the sphere of
// radius R; f(0) = 0.
template <int D>
inline Vec<D> spherical_flip(const Vec<D>& q, double radius) {
  const double r2 = squared_norm<D>(q);
  if (r2 < 0x1p-1022) {  // |q|^2 underflows: the direction from q scaled up exactly, |f| = 2R - |q|
    const Vec<D> big = 0x1p600 * q;
    const double big_r = std::sqrt(squared_norm<D>(big));
    if (big_r == 0.0) return Vec<D>{};
    return ((2.0 * radius - std::ldexp(big_r, -600)) / big_r) * big;
  }
  return (2.0 * radius / std::sqrt(r2) - 1.0) * q;
}

template <int D>
inline Vec<D> flip(const Vec<D>& q, const DetectOptions& options) {
  return options.flip == FlipKind::exponential ? exponential_flip<D>(q, options.gamma)
                                               : spherical_flip<D>(q, options.spherical_radius);
}

}  // namespace brink
