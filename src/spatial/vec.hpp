// Fixed-size points and the few vector operations the pipeline needs, for D = 2 and D = 3.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>

namespace brink {

template <int D>
using Vec = std::array<double, static_cast<std::size_t>(D)>;

// Element-wise arithmetic, found by unqualified lookup inside namespace brink.

template <std::size_t D>
inline std::array<double, D> operator-(const std::array<double, D>& a, const std::array<double, D>& b) {
  std::array<double, D> r;
  for (std::size_t k = 0; k < D; ++k) r[k] = a[k] - b[k];
  return r;
}

template <std::size_t D>
inline std::array<double, D> operator+(const std::array<double, D>& a, const std::array<double, D>& b) {
  std::array<double, D> r;
  for (std::size_t k = 0; k < D; ++k) r[k] = a[k] + b[k];
  return r;
}

template <std::size_t D>
inline std::array<double, D> operator*(double s, const std::array<double, D>& a) {
  std::array<double, D> r;
  for (std::size_t k = 0; k < D; ++k) r[k] = s * a[k];
  return r;
}

template <int D>
inline double squared_norm(const Vec<D>& a) {
  double s = 0.0;
  for (int k = 0; k < D; ++k) s += a[k] * a[k];
  return s;
}

template <int D>
inline double squared_distance(const Vec<D>& a, const Vec<D>& b) {
  return squared_norm<D>(a - b);
}

template <std::size_t D>
inline double dot(const std::array<double, D>& a, const std::array<double, D>& b) {
  double s = 0.0;
  for (std::size_t k = 0; k < D; ++k) s += a[k] * b[k];
  return s;
}

inline Vec<3> cross(const Vec<3>& a, const Vec<3>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// a scaled to length 1; zero stays zero.
inline Vec<3> unit(const Vec<3>& a) {
  const double l = std::sqrt(dot(a, a));
  return l > 0.0 ? Vec<3>{a[0] / l, a[1] / l, a[2] / l} : Vec<3>{0.0, 0.0, 0.0};
}

}  // namespace brink
