// Zalesak's slotted disk as datasets/zalesak.py makes it (radius 0.15 at (0.5, 0.75), a slot 0.05 wide
// cut from the bottom up to y = 0.85): its exact area, signed distance and a fine polygon, for the
// tests and the benchmark of the 2D curves.
#pragma once

#include <algorithm>
#include <cmath>

#include "brink/curve.hpp"

namespace brink::test {

struct SlottedDisk {
  double cx = 0.5, cy = 0.75, radius = 0.15, slot_width = 0.05, slot_top = 0.85;

  // The disk minus the rectangle |x - cx| < w/2, y < slot_top. The rectangle's part inside the disk
  // is, per x, from the circle's bottom up to slot_top (which lies below the circle's top there).
  double area() const {
    const double a = 0.5 * slot_width, r = radius;
    const double half_chord_integral =
        a * std::sqrt(r * r - a * a) + r * r * std::asin(a / r);  // int_{-a}^{a}
    return M_PI * r * r - (slot_width * (slot_top - cy) + half_chord_integral);
  }

  // Signed distance, negative inside: max(disk, -slot).
  double distance(double x, double y) const {
    const double disk = std::hypot(x - cx, y - cy) - radius;
    const double qx = std::abs(x - cx) - 0.5 * slot_width, qy = y - slot_top;
    const double slot = std::hypot(std::max(qx, 0.0), std::max(qy, 0.0)) + std::min(std::max(qx, qy), 0.0);
    return std::max(disk, -slot);
  }

  // Counter-clockwise: round the circle from the slot's right wall to its left wall, then up the left
  // wall, across the slot's top and down the right wall. `segments` on the full circle.
  CurveSet polygon(int segments) const {
    const double a = 0.5 * slot_width;
    const double yb = cy - std::sqrt(radius * radius - a * a);
    const double t0 = std::atan2(yb - cy, a), t1 = std::atan2(yb - cy, -a) + 2.0 * M_PI;
    Curve c;
    const int n = std::max(8, static_cast<int>(std::ceil(segments * (t1 - t0) / (2.0 * M_PI))));
    for (int k = 0; k <= n; ++k) {
      const double t = t0 + (t1 - t0) * k / n;
      c.points.push_back({cx + radius * std::cos(t), cy + radius * std::sin(t)});
    }
    c.points.push_back({cx - a, slot_top});
    c.points.push_back({cx + a, slot_top});
    double twice = 0.0;
    for (std::size_t k = 0; k < c.points.size(); ++k) {
      const auto& p = c.points[k];
      const auto& q = c.points[(k + 1) % c.points.size()];
      twice += p[0] * q[1] - p[1] * q[0];
    }
    c.signed_area = 0.5 * twice;
    CurveSet set;
    set.curves.push_back(std::move(c));
    return set;
  }
};

}  // namespace brink::test
