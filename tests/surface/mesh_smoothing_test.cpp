// Taubin smoothing with the volume correction: each component keeps its volume to round-off, the
// surface of the analytic sphere comes no farther from it, vertex normals follow the smoothed mesh.
#include "brink/mesh_smoothing.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "brink/error.hpp"
#include "brink/surface.hpp"
#include "sampled_solids.hpp"

namespace brink {
namespace {

constexpr double kRho = 1.5;

// Mean and max of |r - R| / rho over the vertices.
std::pair<double, double> radial_error(const SurfaceMesh& m, double r) {
  double mean = 0.0, max = 0.0;
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    const double e =
        std::abs(std::hypot(m.vertices[3 * v], m.vertices[3 * v + 1], m.vertices[3 * v + 2]) - r) / kRho;
    mean += e / static_cast<double>(m.vertex_count());
    max = std::max(max, e);
  }
  return {mean, max};
}

TEST(MeshSmoothing, KeepsEachComponentsVolume) {
  // A ball with a cavity: two components, the cavity's volume negative.
  const test::Solid s = test::sampled_ball(8.0, 3.5);
  const std::vector<double> n = boundary_normals(s.coordinates, 3, s.is_boundary, {.rho = kRho});
  const SurfaceMesh raw = reconstruct_surface(s.coordinates, 3, s.is_boundary, n, {.rho = kRho});
  SurfaceStats stats;
  const SurfaceMesh smoothed = reconstruct_surface(
      s.coordinates, 3, s.is_boundary, n, {.rho = kRho, .vertex_normals = true, .smoothing = 10}, &stats);
  const MeshTopology a = inspect_mesh(raw), b = inspect_mesh(smoothed);
  ASSERT_EQ(a.components, 2u);
  EXPECT_EQ(b.components, 2u);
  EXPECT_TRUE(b.manifold());
  EXPECT_EQ(raw.triangles, smoothed.triangles);  // only the vertices move
  EXPECT_NEAR(b.volume, a.volume, 1e-12 * a.volume);
  EXPECT_NEAR(stats.smoothed_volume_change, 0.0, 1e-12);
  EXPECT_GT(stats.smoothing_largest_move, 0.0);
  EXPECT_EQ(smoothed.normals.size(), smoothed.vertices.size());  // computed after the smoothing
  std::printf("smoothing x10 on the sphere with a cavity: volume %+.3e by Taubin, %+.1e corrected\n",
              stats.taubin_volume_change, stats.smoothed_volume_change);
  EXPECT_LT(std::abs(stats.taubin_volume_change), 0.01);
}

TEST(MeshSmoothing, SphereComesNoFartherFromItself) {
  const test::Solid s = test::sampled_ball(8.0);
  const std::vector<double> n = boundary_normals(s.coordinates, 3, s.is_boundary, {.rho = kRho});
  const SurfaceMesh raw = reconstruct_surface(s.coordinates, 3, s.is_boundary, n, {.rho = kRho});
  SurfaceMesh smoothed = raw;
  const SmoothingStats st = smooth_mesh(smoothed, 10);
  EXPECT_NEAR(st.volume_after, st.volume_before, 1e-12 * st.volume_before);
  const auto [before_mean, before_max] = radial_error(raw, 8.0);
  const auto [after_mean, after_max] = radial_error(smoothed, 8.0);
  std::printf("smoothing x10 on the sphere: |r - R| mean %.4f -> %.4f, max %.4f -> %.4f rho\n", before_mean,
              after_mean, before_max, after_max);
  // The band's mesh of a sphere is close already: the smoothing must not spoil it. Its own ripple
  // (the volume correction moves every vertex along its normal) is about 0.02 rho at the most, which
  // is the floor once the mesh is closer than that (0.018 rho with the planes' normals).
  EXPECT_LE(after_mean, before_mean * 1.1);
  EXPECT_LE(after_max, std::max(before_max * 1.1, 0.025));
}

TEST(MeshSmoothing, ZeroIterationsAndBadInput) {
  const test::Solid s = test::sampled_ball(5.0);
  const std::vector<double> n = boundary_normals(s.coordinates, 3, s.is_boundary, {.rho = kRho});
  SurfaceMesh m = reconstruct_surface(s.coordinates, 3, s.is_boundary, n, {.rho = kRho});
  const std::vector<double> before = m.vertices;
  smooth_mesh(m, 0);
  EXPECT_EQ(m.vertices, before);
  EXPECT_THROW(smooth_mesh(m, -1), InputError);
  EXPECT_THROW(smooth_mesh(m, 1001), InputError);
  EXPECT_THROW(reconstruct_surface(s.coordinates, 3, s.is_boundary, n, {.rho = kRho, .smoothing = -2}),
               InputError);
  m.triangles.push_back(static_cast<std::uint32_t>(m.vertex_count()));
  m.triangles.push_back(0);
  m.triangles.push_back(1);
  EXPECT_THROW(smooth_mesh(m, 1), InputError);
}

}  // namespace
}  // namespace brink
