// SurfaceOptions::refine_rims on solids whose surface is known exactly: a torus whose tube (radius
// 1 spacing, 2/3 rho) turns faster than the grid's cell resolves must come closer to the exact torus,
// at its vertices and between them, and stay a mesh every checker accepts with the same genus, the
// same for any thread count; a ball, which the grid resolves, must come out as without the pass.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "brink/surface.hpp"
#include "sampled_solids.hpp"

namespace brink {
namespace {

constexpr double kRho = 1.5, kBig = 6.0, kTube = 1.0;

SurfaceMesh surface(const test::Solid& s, bool refine, int threads = 2, SurfaceStats* stats = nullptr) {
  return test::solid_surface(s, {.rho = kRho, .refine_rims = refine, .threads = threads}, stats);
}

double torus_distance(const double* p) {
  return std::abs(std::hypot(std::hypot(p[0], p[1]) - kBig, p[2]) - kTube);
}

// The largest distance to the exact torus of the mesh's vertices and of points spread over each
// triangle (its centroid and the midpoints of its corners and centroid), in rho.
double largest_to_torus(const SurfaceMesh& mesh) {
  double m = 0.0;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const double* c[3];
    for (int k = 0; k < 3; ++k) c[k] = &mesh.vertices[3 * std::size_t(mesh.triangles[3 * t + k])];
    double centroid[3];
    for (int i = 0; i < 3; ++i) centroid[i] = (c[0][i] + c[1][i] + c[2][i]) / 3.0;
    m = std::max(m, torus_distance(centroid));
    for (int k = 0; k < 3; ++k) {
      double half[3];
      for (int i = 0; i < 3; ++i) half[i] = 0.5 * (c[k][i] + centroid[i]);
      m = std::max({m, torus_distance(c[k]), torus_distance(half)});
    }
  }
  return m / kRho;
}

TEST(RimRefinement, ThinTorusComesCloser) {
  const test::Solid torus = test::sampled_torus(kBig, kTube);
  SurfaceStats stats;
  const SurfaceMesh off = surface(torus, false), on = surface(torus, true, 2, &stats);
  const double before = largest_to_torus(off), after = largest_to_torus(on);
  std::printf("thin torus: %zu edges split, triangles %zu -> %zu, max to the exact torus %.3f -> %.3f rho\n",
              stats.refined_edges, off.triangle_count(), on.triangle_count(), before, after);
  // Measured: 0.13 -> 0.06 rho.
  EXPECT_GT(stats.refined_edges, 0u);
  EXPECT_LT(after, 0.7 * before);
  const MeshTopology t = inspect_mesh(on);
  EXPECT_TRUE(t.closed() && t.manifold());  // the splits left no crack
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.euler_characteristic, inspect_mesh(off).euler_characteristic);
  EXPECT_EQ(t.euler_characteristic, 0);
  EXPECT_EQ(t.zero_area_triangles, 0u);
  EXPECT_EQ(t.self_intersecting_pairs, 0);
  EXPECT_GE(t.min_angle_degrees, 5.0);
  for (const int threads : {1, 3}) {
    const SurfaceMesh again = surface(torus, true, threads);
    EXPECT_EQ(again.vertices, on.vertices) << threads << " threads";
    EXPECT_EQ(again.triangles, on.triangles) << threads << " threads";
  }
}

TEST(RimRefinement, BallTheGridResolvesIsLeftAsItIs) {
  const test::Solid ball = test::sampled_ball(8.0);
  SurfaceStats stats;
  const SurfaceMesh on = surface(ball, true, 2, &stats), off = surface(ball, false);
  EXPECT_EQ(stats.refined_edges, 0u);
  EXPECT_EQ(on.vertices, off.vertices);
  EXPECT_EQ(on.triangles, off.triangles);
}

}  // namespace
}  // namespace brink
