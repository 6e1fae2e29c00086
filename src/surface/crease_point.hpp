// For sliver removal's collapse of a needle across a crease: where to put the merged vertex so that
// the crease stays (the point nearest the planes of the triangles around, as a quadric error metric
// places it), and how far a point lies from a triangle, to check that the surface stays where it was.
#pragma once

#include <array>
#include <cmath>
#include <span>

#include "surface/mesh_measures.hpp"

namespace brink::surface::crease {

using P3 = std::array<double, 3>;

inline P3 minus(const P3& a, const P3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
inline double dot(const P3& a, const P3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// The squared distance from p to triangle abc (the nearest point by the region of the triangle's
// plane p projects into: a corner, an edge or the inside).
inline double squared_distance(const P3& p, const P3& a, const P3& b, const P3& c) {
  const P3 ab = minus(b, a), ac = minus(c, a), ap = minus(p, a);
  auto at = [&](double s, double t) {
    const P3 q = {a[0] + s * ab[0] + t * ac[0], a[1] + s * ab[1] + t * ac[1], a[2] + s * ab[2] + t * ac[2]};
    const P3 d = minus(p, q);
    return dot(d, d);
  };
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return at(0, 0);
  const P3 bp = minus(p, b);
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return at(1, 0);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return at(d1 / (d1 - d3), 0);
  const P3 cp = minus(p, c);
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return at(0, 1);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return at(0, d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return at(1 - w, w);
  }
  const double denom = 1.0 / (va + vb + vc);
  return at(vb * denom, vc * denom);
}

// The point nearest (least squares, area weighted) the planes of `triangles`, drawn towards `near`
// along the directions the planes leave free (along a crease, or everywhere on a flat star).
inline P3 quadric_point(std::span<const std::array<P3, 3>> triangles, const P3& near) {
  double a[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}, b[3] = {0, 0, 0};
  for (const auto& t : triangles) {
    const P3 n = cross(minus(t[1], t[0]), minus(t[2], t[0]));
    const double l = std::sqrt(dot(n, n));
    if (!(l > 0.0)) continue;
    const P3 u = {n[0] / l, n[1] / l, n[2] / l};
    const double off = dot(u, t[0]);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) a[i][j] += l * u[i] * u[j];
      b[i] += l * u[i] * off;
    }
  }
  const double eps = 1e-3 * (a[0][0] + a[1][1] + a[2][2]);
  if (!(eps > 0.0)) return near;
  for (int i = 0; i < 3; ++i) a[i][i] += eps, b[i] += eps * near[i];
  // Cramer's rule on the symmetric, positive definite 3 x 3.
  auto det = [](const double m[3][3]) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  const double d = det(a);
  if (!(std::abs(d) > 0.0)) return near;
  P3 p;
  for (int k = 0; k < 3; ++k) {
    double m[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m[i][j] = j == k ? b[i] : a[i][j];
    p[k] = det(m) / d;
  }
  return p;
}

}  // namespace brink::surface::crease
