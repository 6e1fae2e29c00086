// The colour-field baseline: marching tetrahedra give a closed manifold surface, which lies outside
// the particles (the level 0.5 of the normalised field is reached beyond the outer layer).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "brink/surface.hpp"
#include "sampled_solids.hpp"

namespace brink {
namespace {

TEST(ColorField, BallIsClosedAndJustOutside) {
  const double r = 8.0;
  const test::Solid ball = test::sampled_ball(r);
  SurfaceStats stats;
  const SurfaceMesh mesh = colorfield_surface(ball.coordinates, 3, {.rho = 1.5}, &stats);
  const MeshTopology t = inspect_mesh(mesh);
  EXPECT_TRUE(t.manifold());
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.euler_characteristic, 2);
  double mean = 0.0, lo = 1e300, hi = 0.0;
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    const double* p = &mesh.vertices[3 * v];
    const double d = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) - r;
    mean += d / static_cast<double>(mesh.vertex_count());
    lo = std::min(lo, d), hi = std::max(hi, d);
  }
  std::printf("colour field: radius - r in [%.3f, %.3f], mean %.3f (units of the spacing); volume %.4g\n", lo,
              hi, mean, t.volume);
  EXPECT_GT(lo, -0.5);
  EXPECT_LT(hi, 1.5);
  EXPECT_GT(t.volume, 4.0 / 3.0 * M_PI * r * r * r);
}

// The field of one particle is a ball: a single closed component even for an isolated droplet.
TEST(ColorField, OneParticleIsOneDroplet) {
  const std::vector<double> c = {0.5, -2.0, 7.0, 100.0, 0.0, 0.0};
  const MeshTopology t = inspect_mesh(colorfield_surface(c, 3, {.rho = 1.0, .iso = 0.3, .cell_size = 0.25}));
  EXPECT_TRUE(t.manifold());
  EXPECT_EQ(t.components, 2u);
}

TEST(ColorField, ThreadCountChangesNoBit) {
  const test::Solid ball = test::sampled_ball(5.0);
  const SurfaceMesh one = colorfield_surface(ball.coordinates, 3, {.rho = 1.5, .threads = 1});
  const SurfaceMesh two = colorfield_surface(ball.coordinates, 3, {.rho = 1.5, .threads = 3});
  EXPECT_EQ(one.vertices, two.vertices);
  EXPECT_EQ(one.triangles, two.triangles);
}

}  // namespace
}  // namespace brink
