// Closed-form linear algebra on symmetric 2x2 and 3x3 matrices, for Marrone's renormalisation matrix.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "spatial/vec.hpp"

namespace brink::sph {

template <int D>
using Matrix = std::array<std::array<double, D>, D>;

// Smallest eigenvalue of a symmetric matrix (only the upper triangle is read). 3x3: the
// trigonometric solution of the characteristic cubic (Smith 1961), exact up to rounding.
template <int D>
double smallest_eigenvalue(const Matrix<D>& a) {
  if constexpr (D == 2) {
    const double mean = 0.5 * (a[0][0] + a[1][1]);
    const double half = 0.5 * (a[0][0] - a[1][1]);
    return mean - std::hypot(half, a[0][1]);
  } else {
    const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
    const double q = (a[0][0] + a[1][1] + a[2][2]) / 3.0;
    const double d0 = a[0][0] - q, d1 = a[1][1] - q, d2 = a[2][2] - q;
    const double p = std::sqrt((d0 * d0 + d1 * d1 + d2 * d2 + 2.0 * off) / 6.0);
    if (p == 0.0) return q;  // a multiple of the identity
    // det((A - qI) / p) / 2 = cos(3 phi); the eigenvalues are q + 2p cos(phi + 2k pi / 3).
    const double b00 = d0 / p, b11 = d1 / p, b22 = d2 / p;
    const double b01 = a[0][1] / p, b02 = a[0][2] / p, b12 = a[1][2] / p;
    const double det =
        b00 * (b11 * b22 - b12 * b12) - b01 * (b01 * b22 - b12 * b02) + b02 * (b01 * b12 - b11 * b02);
    const double phi = std::acos(std::clamp(0.5 * det, -1.0, 1.0)) / 3.0;
    return q + 2.0 * p * std::cos(phi + 2.0 * std::numbers::pi / 3.0);
  }
}

// x with a x = b for a symmetric, non-singular matrix (upper triangle read), by the adjugate.
template <int D>
Vec<D> solve(const Matrix<D>& a, const Vec<D>& b) {
  if constexpr (D == 2) {
    const double det = a[0][0] * a[1][1] - a[0][1] * a[0][1];
    return {(a[1][1] * b[0] - a[0][1] * b[1]) / det, (a[0][0] * b[1] - a[0][1] * b[0]) / det};
  } else {
    const double c00 = a[1][1] * a[2][2] - a[1][2] * a[1][2];
    const double c01 = a[0][2] * a[1][2] - a[0][1] * a[2][2];
    const double c02 = a[0][1] * a[1][2] - a[0][2] * a[1][1];
    const double c11 = a[0][0] * a[2][2] - a[0][2] * a[0][2];
    const double c12 = a[0][1] * a[0][2] - a[0][0] * a[1][2];
    const double c22 = a[0][0] * a[1][1] - a[0][1] * a[0][1];
    const double det = a[0][0] * c00 + a[0][1] * c01 + a[0][2] * c02;
    return {(c00 * b[0] + c01 * b[1] + c02 * b[2]) / det, (c01 * b[0] + c11 * b[1] + c12 * b[2]) / det,
            (c02 * b[0] + c12 * b[1] + c22 * b[2]) / det};
  }
}

}  // namespace brink::sph
