// How close the default band surface comes to analytic surfaces now that its fits take the planes'
// normals (surface/plane_normals.hpp): the normals themselves against the analytic ones, next to the
// colour field's; then the torus's mesh both ways against the exact torus, in units of rho.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "brink/normals.hpp"
#include "brink/surface.hpp"
#include "mesh_distance.hpp"
#include "sampled_solids.hpp"
#include "surface/plane_normals.hpp"

namespace brink {
namespace {

constexpr double kRho = 1.5, kBig = 8.0, kTube = 3.0;

// Signed distance to the torus of the sampled solid, and its outward unit normal.
double torus_distance(const std::array<double, 3>& p) {
  return std::hypot(std::hypot(p[0], p[1]) - kBig, p[2]) - kTube;
}
Vec<3> torus_normal(const Vec<3>& p) {
  const double ring = std::hypot(p[0], p[1]);
  const Vec<3> centre = {kBig * p[0] / ring, kBig * p[1] / ring, 0.0};
  const Vec<3> d = p - centre;
  return (1.0 / std::sqrt(squared_norm<3>(d))) * d;
}

double degrees_between(const Vec<3>& a, const Vec<3>& b) {
  return std::acos(std::clamp(a[0] * b[0] + a[1] * b[1] + a[2] * b[2], -1.0, 1.0)) * 180.0 / M_PI;
}

TEST(PlaneNormals, TorusNormalsCloserThanTheColourFields) {
  const test::Solid s = test::sampled_torus(kBig, kTube);
  const std::vector<double> n = boundary_normals(s.coordinates, 3, s.is_boundary, {.rho = kRho});
  std::vector<Vec<3>> points, given;
  for (std::size_t i = 0; i < s.is_boundary.size(); ++i)
    if (s.is_boundary[i]) {
      points.push_back({s.coordinates[3 * i], s.coordinates[3 * i + 1], s.coordinates[3 * i + 2]});
      given.push_back({n[3 * i], n[3 * i + 1], n[3 * i + 2]});
    }
  const std::vector<Vec<3>> planes = surface::plane_normals(points, given, kRho, 2);
  double field_mean = 0.0, plane_mean = 0.0, plane_max = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec<3> exact = torus_normal(points[i]);
    field_mean += degrees_between(given[i], exact) / static_cast<double>(points.size());
    const double a = degrees_between(planes[i], exact);
    plane_mean += a / static_cast<double>(points.size());
    plane_max = std::max(plane_max, a);
  }
  std::printf("torus normals: colour field mean %.2f deg, planes mean %.2f max %.2f deg (%zu points)\n",
              field_mean, plane_mean, plane_max, points.size());
  EXPECT_LT(plane_mean, 0.5 * field_mean);
  EXPECT_LT(plane_mean, 1.0);
  EXPECT_LT(plane_max, 5.0);
  // The same bits for any thread count.
  EXPECT_EQ(surface::plane_normals(points, given, kRho, 1), planes);
  EXPECT_EQ(surface::plane_normals(points, given, kRho, 3), planes);
}

TEST(BandSurface, TorusWithinTheGridsChordError) {
  const test::Solid s = test::sampled_torus(kBig, kTube);
  const SurfaceMesh mesh = test::solid_surface(s, {.rho = kRho});
  const MeshTopology t = inspect_mesh(mesh);
  EXPECT_TRUE(t.closed() && t.manifold());
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.euler_characteristic, 0);
  double to_mean = 0.0, to_max = 0.0;
  const auto samples = test::sample_points(mesh, 100000);
  for (const auto& p : samples) {
    const double d = std::abs(torus_distance(p)) / kRho;
    to_mean += d / static_cast<double>(samples.size());
    to_max = std::max(to_max, d);
  }
  // The exact torus, sampled evenly in its two angles, to the mesh.
  std::vector<std::array<double, 3>> exact;
  for (int i = 0; i < 400; ++i)
    for (int j = 0; j < 150; ++j) {
      const double u = 2.0 * M_PI * i / 400, v = 2.0 * M_PI * j / 150, ring = kBig + kTube * std::cos(v);
      exact.push_back({ring * std::cos(u), ring * std::sin(u), kTube * std::sin(v)});
    }
  const test::DistanceStats from = test::distances(exact, mesh);
  const double volume = t.volume / (2.0 * M_PI * M_PI * kBig * kTube * kTube) - 1.0;
  std::printf(
      "apss torus: mesh->exact mean %.4f max %.3f rho, exact->mesh mean %.4f max %.3f rho, volume %+.3f%%\n",
      to_mean, to_max, from.mean / kRho, from.max / kRho, 100.0 * volume);
  // Measured 0.0111 / 0.043 and 0.0107 / 0.042 rho, volume -1.1% (the grid's chords over a tube of
  // 2 rho); with the colour field's normals in the fits 0.0142 / 0.054, 0.0135 / 0.053, -1.3%.
  EXPECT_LT(to_mean, 0.013);
  EXPECT_LT(to_max, 0.05);
  EXPECT_LT(from.mean / kRho, 0.013);
  EXPECT_LT(from.max / kRho, 0.05);
  EXPECT_LT(std::abs(volume), 0.015);
}

}  // namespace
}  // namespace brink
