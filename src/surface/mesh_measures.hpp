// Volume and area of a triangle mesh, summed about its first vertex so that meshes far from the
// origin keep their precision.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include "brink/surface.hpp"
#include "spatial/vec.hpp"

namespace brink::surface {

inline std::array<double, 3> corner_position(const SurfaceMesh& mesh, std::uint32_t v,
                                             const std::array<double, 3>& origin) {
  const double* p = &mesh.vertices[3 * std::size_t(v)];
  return {p[0] - origin[0], p[1] - origin[1], p[2] - origin[2]};
}

// The sine of the triangle's smallest angle (opposite the shortest edge: between the two longer ones);
// 0 for one with a zero-length edge.
inline double smallest_sine(const Vec<3>& a, const Vec<3>& b, const Vec<3>& c) {
  std::array<double, 3> l2 = {squared_norm<3>(a - b), squared_norm<3>(b - c), squared_norm<3>(c - a)};
  std::sort(l2.begin(), l2.end());
  const Vec<3> n = cross(b - a, c - a);
  return l2[1] * l2[2] > 0.0 ? std::sqrt(dot(n, n)) / std::sqrt(l2[1] * l2[2]) : 0.0;
}

// Calls f(p0, p1, p2) with each triangle's corners relative to the mesh's first vertex.
template <class F>
void for_each_triangle(const SurfaceMesh& mesh, F&& f) {
  if (mesh.vertices.empty()) return;
  const std::array<double, 3> o = {mesh.vertices[0], mesh.vertices[1], mesh.vertices[2]};
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
    f(corner_position(mesh, mesh.triangles[3 * t], o), corner_position(mesh, mesh.triangles[3 * t + 1], o),
      corner_position(mesh, mesh.triangles[3 * t + 2], o));
}

// Signed volume: positive when the triangles face outward.
inline double signed_volume(const SurfaceMesh& mesh) {
  double v = 0.0;
  for_each_triangle(mesh, [&](const auto& a, const auto& b, const auto& c) {
    const auto n = cross(b, c);
    v += a[0] * n[0] + a[1] * n[1] + a[2] * n[2];
  });
  return v / 6.0;
}

inline double area(const SurfaceMesh& mesh) {
  double s = 0.0;
  for_each_triangle(mesh, [&](const auto& a, const auto& b, const auto& c) {
    const std::array<double, 3> u = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const std::array<double, 3> w = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const auto n = cross(u, w);
    s += std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  });
  return s / 2.0;
}

}  // namespace brink::surface
