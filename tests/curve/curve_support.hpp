// Point sets with analytic boundaries and the checks the 2D curve tests share.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <vector>

#include "brink/curve.hpp"

namespace brink::test {

// Particles, boundary flags and (analytic) normals, 2 values per particle.
struct Oriented2d {
  std::vector<double> xy;
  std::vector<std::uint8_t> boundary;
  std::vector<double> normals;
  void add(double x, double y, bool b = false, double nx = 0.0, double ny = 0.0) {
    xy.insert(xy.end(), {x, y});
    boundary.push_back(b);
    normals.insert(normals.end(), {nx, ny});
  }
};

// The authors' vortex disk layout: `rings` concentric rings out to radius r at even radial steps, each
// with particles about one radial step apart, plus the centre. The outer ring is the boundary, its
// normals radial: the circle of radius r passes through the boundary particles.
inline Oriented2d ring_disk(double cx, double cy, double r, int rings) {
  Oriented2d d;
  const double step = r / rings;
  d.add(cx, cy);
  for (int i = 1; i <= rings; ++i) {
    const double ri = step * i;
    const int n = static_cast<int>(std::round(2.0 * M_PI * ri / step));
    for (int k = 0; k < n; ++k) {
      const double t = 2.0 * M_PI * (k + 0.5 * (i % 2)) / n;
      d.add(cx + ri * std::cos(t), cy + ri * std::sin(t), i == rings, std::cos(t), std::sin(t));
    }
  }
  return d;
}

// An annulus between radii inner and outer: `rings` + 1 concentric rings at even radial steps, each
// with particles about one radial step apart. Both edge rings are the boundary; the outer ring's
// normals point outward, the inner ring's into the hole.
inline Oriented2d ring_annulus(double inner, double outer, int rings) {
  Oriented2d d;
  const double step = (outer - inner) / rings;
  for (int i = 0; i <= rings; ++i) {
    const double r = inner + step * i;
    const int n = static_cast<int>(std::round(2.0 * M_PI * r / step));
    const double sign = i == rings ? 1.0 : -1.0;
    for (int k = 0; k < n; ++k) {
      const double t = 2.0 * M_PI * k / n;
      d.add(r * std::cos(t), r * std::sin(t), i == 0 || i == rings, sign * std::cos(t), sign * std::sin(t));
    }
  }
  return d;
}

// The lattice {0, s, ..., (m-1) s}^2: the outer rows are the boundary, normals along the outward axis
// (diagonal at the corners). The fluid it stands for is the square [-s/2, (m - 1/2) s]^2.
inline Oriented2d lattice_square(int m, double s) {
  Oriented2d d;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) {
      const double nx = i == 0 ? -1.0 : i == m - 1 ? 1.0 : 0.0;
      const double ny = j == 0 ? -1.0 : j == m - 1 ? 1.0 : 0.0;
      const double len = std::hypot(nx, ny);
      d.add(i * s, j * s, len > 0.0, len > 0.0 ? nx / len : 0.0, len > 0.0 ? ny / len : 0.0);
    }
  return d;
}

// Jittered square lattice of spacing s clipped to the disk of radius r (the datasets' sampling: jitter
// applied first, then the test, so the disk's edge stays sharp).
inline std::vector<double> jittered_disk(double cx, double cy, double r, double s, double jitter,
                                         unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.5 * jitter * s, 0.5 * jitter * s);
  std::vector<double> c;
  const int n = static_cast<int>(std::ceil(r / s)) + 1;
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j) {
      const double x = i * s + u(rng), y = j * s + u(rng);
      if (x * x + y * y < r * r) c.insert(c.end(), {cx + x, cy + y});
    }
  return c;
}

// Distances of the curves' vertices to an analytic boundary, given by its signed distance function.
struct Deviation {
  double mean = 0.0, max = 0.0, mean_signed = 0.0;
  std::size_t count = 0;
};
inline Deviation deviation(const CurveSet& set, const std::function<double(double, double)>& distance) {
  Deviation d;
  for (const Curve& c : set.curves)
    for (const auto& p : c.points) {
      const double e = distance(p[0], p[1]);
      d.mean += std::abs(e);
      d.mean_signed += e;
      d.max = std::max(d.max, std::abs(e));
      ++d.count;
    }
  if (d.count > 0) d.mean /= d.count, d.mean_signed /= d.count;
  return d;
}

// Even-odd inside test over all curves (crossing number).
inline bool inside(const CurveSet& set, double x, double y) {
  bool in = false;
  for (const Curve& c : set.curves)
    for (std::size_t k = 0, n = c.points.size(), j = n - 1; k < n; j = k++) {
      const auto& a = c.points[k];
      const auto& b = c.points[j];
      if ((a[1] > y) != (b[1] > y) && x < a[0] + (y - a[1]) * (b[0] - a[0]) / (b[1] - a[1])) in = !in;
    }
  return in;
}

// Distance from (x, y) to the nearest segment of any curve.
inline double distance_to_curves(const CurveSet& set, double x, double y) {
  double best = INFINITY;
  for (const Curve& c : set.curves)
    for (std::size_t k = 0, n = c.points.size(); k < n; ++k) {
      const auto& a = c.points[k];
      const auto& b = c.points[(k + 1) % n];
      const double dx = b[0] - a[0], dy = b[1] - a[1];
      const double t = std::clamp(((x - a[0]) * dx + (y - a[1]) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
      best = std::min(best, std::hypot(x - a[0] - t * dx, y - a[1] - t * dy));
    }
  return best;
}

inline double shoelace(const Curve& c) {
  double twice = 0.0;
  for (std::size_t k = 0, n = c.points.size(); k < n; ++k) {
    const auto& a = c.points[k];
    const auto& b = c.points[(k + 1) % n];
    twice += a[0] * b[1] - a[1] * b[0];
  }
  return 0.5 * twice;
}

}  // namespace brink::test
