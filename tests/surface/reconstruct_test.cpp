// Screened Poisson surfaces of solids whose surface is known: distances to it in units of rho, both
// ways, the enclosed volume, and the topology.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "brink/surface.hpp"
#include "mesh_distance.hpp"
#include "sampled_solids.hpp"

namespace brink {
namespace {

constexpr double kRho = 1.5;  // the balls' spacing is 1

SurfaceMesh reconstruct(const test::Solid& s, SurfaceStats* stats = nullptr,
                        SurfaceOptions o = {.rho = kRho, .method = SurfaceMethod::poisson}) {
  const std::vector<double> n = boundary_normals(s.coordinates, 3, s.is_boundary, {.rho = o.rho});
  return reconstruct_surface(s.coordinates, 3, s.is_boundary, n, o, stats);
}

struct Errors {
  double mean = 0.0, max = 0.0;  // units of rho
};

// Errors of points against a surface given by its unsigned distance function.
template <class Distance>
Errors errors(const std::vector<std::array<double, 3>>& points, Distance&& distance) {
  Errors e;
  for (const auto& p : points) {
    const double d = distance(p) / kRho;
    e.mean += d / static_cast<double>(points.size());
    e.max = std::max(e.max, d);
  }
  return e;
}

// Points on the sphere of radius r (Fibonacci, about 4 per unit area).
std::vector<std::array<double, 3>> sphere_points(double r) {
  const int n = static_cast<int>(16.0 * M_PI * r * r);
  std::vector<std::array<double, 3>> p;
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / n, q = std::sqrt(1.0 - z * z),
                 a = M_PI * (3.0 - std::sqrt(5.0)) * i;
    p.push_back({r * q * std::cos(a), r * q * std::sin(a), r * z});
  }
  return p;
}

double radius(const std::array<double, 3>& p) {
  return std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
}

void report(const char* what, const Errors& to, const Errors& from, double volume_error) {
  std::printf("%s: mesh->exact mean %.4f max %.3f rho, exact->mesh mean %.4f max %.3f rho, volume %+.3f%%\n",
              what, to.mean, to.max, from.mean, from.max, 100.0 * volume_error);
}

TEST(Reconstruct, SphereMatchesItsDistance) {
  const double r = 8.0;
  SurfaceStats stats;
  const SurfaceMesh mesh = reconstruct(test::sampled_ball(r), &stats);
  const MeshTopology t = inspect_mesh(mesh);
  EXPECT_TRUE(t.manifold());
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.euler_characteristic, 2);
  const Errors to =
      errors(test::sample_points(mesh, 20000), [&](const auto& p) { return std::abs(radius(p) - r); });
  const test::DistanceStats from = test::distances(sphere_points(r), mesh);
  const double volume = t.volume / (4.0 / 3.0 * M_PI * r * r * r) - 1.0;
  report("sphere", to, {from.mean / kRho, from.max / kRho}, volume);
  // Measured: 0.0058 / 0.037 and 0.0059 / 0.030 rho, volume -0.14%.
  EXPECT_LT(to.mean, 0.012);
  EXPECT_LT(to.max, 0.06);
  EXPECT_LT(from.mean / kRho, 0.012);
  EXPECT_LT(from.max / kRho, 0.06);
  EXPECT_LT(std::abs(volume), 0.005);
}

// A ball with a spherical hole: two closed components, the cavity's facing into the hole, so the
// signed volumes add up to the solid's.
TEST(Reconstruct, CavityIsItsOwnInwardComponent) {
  const double r = 9.0, hole = 4.5;
  const SurfaceMesh mesh = reconstruct(test::sampled_ball(r, hole));
  const MeshTopology t = inspect_mesh(mesh);
  EXPECT_TRUE(t.manifold());
  EXPECT_EQ(t.components, 2u);
  EXPECT_EQ(t.euler_characteristic, 4);
  const double solid = 4.0 / 3.0 * M_PI * (r * r * r - hole * hole * hole);
  EXPECT_NEAR(t.volume / solid, 1.0, 0.01);
  const Errors e = errors(test::sample_points(mesh, 20000), [&](const auto& p) {
    return std::min(std::abs(radius(p) - r), std::abs(radius(p) - hole));
  });
  std::printf("cavity ball: mesh->exact mean %.4f max %.3f rho\n", e.mean, e.max);
  EXPECT_LT(e.mean, 0.02);  // measured 0.010
  EXPECT_LT(e.max, 0.12);   // measured 0.068
}

// A lattice box: flat faces are met closely; Screened Poisson rounds the edges and corners, so the
// maximum is larger there.
TEST(Reconstruct, BoxFacesAndRoundedCorners) {
  const std::array<double, 3> size = {15, 11, 9};
  const SurfaceMesh mesh =
      reconstruct(test::lattice_box(16, 12, 10), nullptr, {.rho = 2.0, .method = SurfaceMethod::poisson});
  const MeshTopology t = inspect_mesh(mesh);
  EXPECT_TRUE(t.manifold());
  EXPECT_EQ(t.components, 1u);
  const auto points = test::sample_points(mesh, 20000);
  Errors all, faces;
  std::size_t on_faces = 0;
  for (const auto& p : points) {
    const double d = test::box_distance(p.data(), size) / 2.0;
    all.mean += d / static_cast<double>(points.size());
    all.max = std::max(all.max, d);
    // Farther than 2 rho from every edge: on a face.
    int near = 0;
    for (int k = 0; k < 3; ++k) near += std::min(p[k], size[k] - p[k]) < 4.0;
    if (near <= 1) faces.mean += d, faces.max = std::max(faces.max, d), ++on_faces;
  }
  faces.mean /= static_cast<double>(on_faces);
  const double volume = t.volume / (size[0] * size[1] * size[2]) - 1.0;
  std::printf("box: all mean %.4f max %.3f rho, faces mean %.4f max %.3f rho, volume %+.3f%%\n", all.mean,
              all.max, faces.mean, faces.max, 100.0 * volume);
  // Measured: faces 0.022 / 0.045, all 0.035 / 0.19 rho, volume +1.15% (the faces sit a little
  // outside the outer lattice planes).
  EXPECT_LT(faces.mean, 0.035);
  EXPECT_LT(faces.max, 0.08);
  EXPECT_LT(all.mean, 0.05);
  EXPECT_LT(all.max, 0.3);
  EXPECT_LT(std::abs(volume), 0.02);
}

// The same ball 1e7 spacings from the origin (world coordinates of a large scene): the solver works in
// single precision, and was given the points as they are, which it could not tell apart there (an
// open mesh of the wrong volume); about their centre it gives the ball's mesh, moved.
TEST(Reconstruct, FarFromTheOriginTheSameBall) {
  const double r = 8.0, far = 1e7;
  test::Solid s = test::sampled_ball(r);
  const SurfaceMesh near = reconstruct(s);
  for (std::size_t i = 0; i < s.coordinates.size(); ++i) s.coordinates[i] += far;
  const SurfaceMesh moved = reconstruct(s);
  const MeshTopology a = inspect_mesh(near), b = inspect_mesh(moved);
  EXPECT_TRUE(b.closed() && b.manifold());
  EXPECT_EQ(b.euler_characteristic, 2);
  EXPECT_NEAR(b.volume, a.volume, 1e-6 * a.volume);
  // Moved back, each mesh's vertices lie on the other, within the solver's single precision (the
  // inputs differ by the rounding of x + 1e7; measured 0.0017 and 0.0029 spacings).
  SurfaceMesh back = moved;
  for (double& c : back.vertices) c -= far;
  const auto vertices = [](const SurfaceMesh& m) {
    std::vector<std::array<double, 3>> v(m.vertex_count());
    for (std::size_t i = 0; i < v.size(); ++i)
      v[i] = {m.vertices[3 * i], m.vertices[3 * i + 1], m.vertices[3 * i + 2]};
    return v;
  };
  EXPECT_LT(test::distances(vertices(back), near).max, 0.01);
  EXPECT_LT(test::distances(vertices(near), back).max, 0.01);
}

}  // namespace
}  // namespace brink
