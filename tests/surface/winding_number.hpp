// Whether a point lies inside a closed triangle mesh: its winding number.
#pragma once

#include <cmath>

#include "brink/surface.hpp"

namespace brink::test {

// The winding number of a closed mesh around p: the triangles' solid angles (Van Oosterom & Strackee
// 1983) over 4 pi; 1 inside, 0 outside.
inline double winding_number(const SurfaceMesh& m, const double* p) {
  double total = 0.0;
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    double a[3][3], len[3];
    for (int v = 0; v < 3; ++v) {
      for (int k = 0; k < 3; ++k) a[v][k] = m.vertices[3 * m.triangles[3 * t + v] + k] - p[k];
      len[v] = std::sqrt(a[v][0] * a[v][0] + a[v][1] * a[v][1] + a[v][2] * a[v][2]);
    }
    auto dot = [&](int i, int j) { return a[i][0] * a[j][0] + a[i][1] * a[j][1] + a[i][2] * a[j][2]; };
    const double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
                       a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                       a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    const double den =
        len[0] * len[1] * len[2] + dot(0, 1) * len[2] + dot(0, 2) * len[1] + dot(1, 2) * len[0];
    total += 2.0 * std::atan2(det, den);
  }
  return total / (4.0 * M_PI);
}

}  // namespace brink::test
