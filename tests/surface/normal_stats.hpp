// Angles between computed normals and the analytic ones of a test shape.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace brink::test {

struct AngleStats {
  std::size_t count = 0;
  double mean_deg = 0.0;
  double max_deg = 0.0;
};

// Angle statistics over the particles where `select` holds; `expected` writes the analytic unit normal
// at a position (dim values).
inline AngleStats normal_angles(const std::vector<double>& c, const std::vector<double>& n, int dim,
                                const std::function<bool(const double*)>& select,
                                const std::function<void(const double*, double*)>& expected) {
  AngleStats s;
  for (std::size_t i = 0; i * dim < c.size(); ++i) {
    const double* p = &c[i * dim];
    if (!select(p)) continue;
    double e[3] = {}, dot = 0.0;
    expected(p, e);
    for (int k = 0; k < dim; ++k) dot += e[k] * n[i * dim + k];
    const double a = std::acos(std::clamp(dot, -1.0, 1.0)) * 180.0 / M_PI;
    ++s.count;
    s.mean_deg += a;
    s.max_deg = std::max(s.max_deg, a);
  }
  if (s.count > 0) s.mean_deg /= static_cast<double>(s.count);
  return s;
}

inline double length(const double* p, int dim) {
  double s = 0.0;
  for (int k = 0; k < dim; ++k) s += p[k] * p[k];
  return std::sqrt(s);
}

// Flags the particles whose distance from the origin is above `outer` or below `inner`.
inline std::vector<std::uint8_t> shell_flags(const std::vector<double>& c, int dim, double outer,
                                             double inner = -1.0) {
  std::vector<std::uint8_t> f(c.size() / dim);
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double r = length(&c[i * dim], dim);
    f[i] = r > outer || r < inner;
  }
  return f;
}

}  // namespace brink::test
