// The local fits that a PointSetField evaluates: each gathers the Gaussian-weighted oriented points
// around x (in coordinates p = q - x, so x is the origin) and gives the signed distance from x to the
// fitted surface, negative on the side the normals point away from. The same code for 2D (curves)
// and 3D (surfaces).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "spatial/vec.hpp"

namespace brink::implicit {

// Algebraic point set surfaces (Guennebaud & Gross 2007): a sphere (circle in 2D) or plane
// s(p) = u0 + u . p + u4 |p|^2 fitted by weighted least squares to positions and normals together.
// Exact on spheres, where the tangent-plane average of IMLS drifts outward on convex parts and
// inward on concave ones by about h^2 / (4 R).
template <int D>
struct ApssFit {
  double sw = 0.0, pn = 0.0, pp = 0.0;
  Vec<D> mp{}, mn{};

  void add(double w, const Vec<D>& p, const Vec<D>& n, double r2) {
    sw += w;
    mp = mp + w * p;
    mn = mn + w * n;
    double dot = 0.0;
    for (int k = 0; k < D; ++k) dot += p[k] * n[k];
    pn += w * dot;
    pp += w * r2;
  }

  // The closed form of Guennebaud & Gross (2007, Sec. 3.2): u4 from the covariance of positions and
  // normals, then u so that grad s matches the mean normal, then u0 so that s vanishes at the mean
  // position. NaN when no point had weight or the fit has no gradient.
  double distance() const {
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    if (!(sw > 0.0)) return nan;
    const Vec<D> p = (1.0 / sw) * mp, n = (1.0 / sw) * mn;
    const double mpn = pn / sw, mpp = pp / sw;
    double pdotn = 0.0;
    for (int k = 0; k < D; ++k) pdotn += p[k] * n[k];
    const double spread = mpp - squared_norm<D>(p);  // weighted variance of the positions
    const double u4 = spread > 1e-12 * mpp ? 0.5 * (mpn - pdotn) / spread : 0.0;
    const Vec<D> u = n - (2.0 * u4) * p;
    double up = 0.0;
    for (int k = 0; k < D; ++k) up += u[k] * p[k];
    const double u0 = -up - u4 * mpp;
    const double g2 = squared_norm<D>(u);  // |grad s|^2 at x
    if (!(g2 > 0.0)) return nan;
    // Centre c = -u / (2 u4), r^2 = |c|^2 - u0 / u4. The signed distance from x to the sphere, negative
    // on the fluid's side (inside it for u4 > 0, outside for u4 < 0), is |c| - r or r - |c|; both
    // reduce to 2 u0 / (|u| (1 + sqrt(1 - k))) with k = 4 u0 u4 / |u|^2, which has no cancellation and
    // turns into the plane's u0 / |u| as u4 -> 0. k > 1 (no real sphere: the points disagree) is
    // clamped.
    const double k = std::min(1.0, 4.0 * u0 * u4 / g2);
    return 2.0 * u0 / (std::sqrt(g2) * (1.0 + std::sqrt(1.0 - k)));
  }
};

// Implicit moving least squares (Kolluri 2005; Shen et al. 2004): the weighted mean of the signed
// distances (x - q) . n to the points' tangent planes (lines in 2D).
template <int D>
struct ImlsFit {
  double num = 0.0, den = 0.0;

  void add(double w, const Vec<D>& p, const Vec<D>& n, double) {
    double dot = 0.0;  // (x - q) . n with p = q - x
    for (int k = 0; k < D; ++k) dot += -p[k] * n[k];
    num += w * dot;
    den += w;
  }
  double distance() const { return den > 0.0 ? num / den : std::numeric_limits<double>::quiet_NaN(); }
};

}  // namespace brink::implicit
