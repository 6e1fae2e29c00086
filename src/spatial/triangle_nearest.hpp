// The point of a triangle nearest to a point, by the Voronoi regions of its corners and edges
// (Ericson, Real-Time Collision Detection, 5.1.5): for distances to meshes (droplets' hulls, the
// particle insertion's nearest triangle, decimation's bound).
#pragma once

#include <algorithm>

#include "spatial/vec.hpp"

namespace brink {

// Which part of the triangle abc holds the nearest point.
enum class TriangleFeature : int { kCornerA, kCornerB, kCornerC, kEdgeAB, kEdgeAC, kEdgeBC, kInside };

struct TriangleNearest {
  Vec<3> point;
  Vec<3> weights;  // barycentric, over a, b, c
  TriangleFeature feature;
};

inline TriangleNearest nearest_on_triangle(const Vec<3>& p, const Vec<3>& a, const Vec<3>& b,
                                           const Vec<3>& c) {
  const auto dot = [](const Vec<3>& u, const Vec<3>& v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; };
  // On segment from -> to at t, as from + t (to - from), so that a point on an edge has the same bits
  // whichever triangle of the edge is asked.
  const auto on = [](const Vec<3>& from, const Vec<3>& to, double t) { return from + t * (to - from); };
  using F = TriangleFeature;
  const Vec<3> ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return {a, {1, 0, 0}, F::kCornerA};
  const Vec<3> bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return {b, {0, 1, 0}, F::kCornerB};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double v = d1 / (d1 - d3);
    return {on(a, b, v), {1 - v, v, 0}, F::kEdgeAB};
  }
  const Vec<3> cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return {c, {0, 0, 1}, F::kCornerC};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double w = d2 / (d2 - d6);
    return {on(a, c, w), {1 - w, 0, w}, F::kEdgeAC};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {on(b, c, w), {0, 1 - w, w}, F::kEdgeBC};
  }
  const double sum = va + vb + vc;
  if (!(sum > 0)) {
    // No area: no Voronoi region of the inside; the nearest point of its three edges.
    const auto along = [&](const Vec<3>& from, const Vec<3>& to) {
      const Vec<3> e = to - from;
      return std::clamp(dot(e, p - from) / std::max(dot(e, e), 1e-300), 0.0, 1.0);
    };
    const double tab = along(a, b), tac = along(a, c), tbc = along(b, c);
    const TriangleNearest candidates[3] = {{on(a, b, tab), {1 - tab, tab, 0}, F::kInside},
                                           {on(a, c, tac), {1 - tac, 0, tac}, F::kInside},
                                           {on(b, c, tbc), {0, 1 - tbc, tbc}, F::kInside}};
    return *std::min_element(std::begin(candidates), std::end(candidates), [&](const auto& x, const auto& y) {
      return squared_distance<3>(p, x.point) < squared_distance<3>(p, y.point);
    });
  }
  const double v = vb / sum, w = vc / sum;
  return {a + v * ab + w * ac, {1 - v - w, v, w}, F::kInside};
}

inline double squared_distance_to_triangle(const Vec<3>& p, const Vec<3>& a, const Vec<3>& b,
                                           const Vec<3>& c) {
  return squared_distance<3>(p, nearest_on_triangle(p, a, b, c).point);
}

}  // namespace brink
