// Droplets under the band surface: small balls of particles detached from a block, flagged by the
// detector, must each come out as a closed sphere of their own (Euler characteristic 2) holding their
// particles, whatever their size, down to a single particle (which has no normal).
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <random>
#include <vector>

#include "brink/detect.hpp"
#include "brink/surface.hpp"
#include "mesh_distance.hpp"
#include "sampled_solids.hpp"
#include "surface/mesh_repair.hpp"
#include "winding_number.hpp"

namespace brink {
namespace {

constexpr double kRho = 1.5;  // the spacing is 1

// A lattice block of 8^3 and, 6 spacings or more away from it and from each other, lattice balls of
// 1, 7 and 19 particles (radius 0, 1 and sqrt 2), jittered by `jitter`; `drop` gives each particle's
// ball (0 for the block).
struct BlockAndDrops {
  test::Solid solid;
  std::vector<int> drop;
};

BlockAndDrops block_and_drops(double jitter) {
  BlockAndDrops b;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  auto add = [&](double x, double y, double z, int drop) {
    b.solid.add(x + u(rng), y + u(rng), z + u(rng), false);
    b.drop.push_back(drop);
  };
  for (int z = 0; z < 8; ++z)
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 8; ++x) add(x, y, z, 0);
  const double centres[3][3] = {{14, 4, 4}, {14, 4, 12}, {4, 14, 4}}, r2[3] = {0, 1, 2};
  for (int d = 0; d < 3; ++d)
    for (int i = -2; i <= 2; ++i)
      for (int j = -2; j <= 2; ++j)
        for (int k = -2; k <= 2; ++k)
          if (i * i + j * j + k * k <= r2[d])
            add(centres[d][0] + i, centres[d][1] + j, centres[d][2] + k, d + 1);
  b.solid.is_boundary = detect_boundary(b.solid.coordinates, 3, {.rho = kRho}).is_boundary;
  return b;
}

TEST(DropletSurface, EachDropletIsAClosedSphereOfItsOwn) {
  for (double jitter : {0.0, 0.1})
    for (std::size_t min_component : {std::size_t{3}, std::size_t{0}}) {
      SCOPED_TRACE(testing::Message() << "jitter " << jitter << ", min_component " << min_component);
      const BlockAndDrops b = block_and_drops(jitter);
      const test::Solid& s = b.solid;
      const SurfaceMesh mesh = test::solid_surface(s, {.rho = kRho, .min_component = min_component});
      const MeshTopology whole = inspect_mesh(mesh);
      EXPECT_TRUE(whole.closed());
      EXPECT_TRUE(whole.manifold());
      ASSERT_EQ(whole.components, 4u);  // the block and its three droplets
      std::size_t count = 0;
      const std::vector<std::uint32_t> component = surface::manifold_components(mesh, count);
      ASSERT_EQ(count, 4u);
      for (std::size_t c = 0; c < count; ++c) {
        SurfaceMesh part = mesh;
        part.triangles.clear();
        for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
          if (component[t] == c)
            part.triangles.insert(part.triangles.end(), &mesh.triangles[3 * t], &mesh.triangles[3 * t + 3]);
        surface::remove_unused_vertices(part);
        const MeshTopology t = inspect_mesh(part);
        EXPECT_TRUE(t.closed() && t.manifold());
        EXPECT_EQ(t.euler_characteristic, 2);  // a sphere: no hole, no handle
        // It holds the particles of one ball (or the block), inside or on it (the surface runs through
        // the boundary particles), and no other ball's.
        int holds = -1;
        for (int d = 0; d < 4; ++d) {
          std::vector<std::array<double, 3>> outside;
          std::size_t ball = 0;
          for (std::size_t i = 0; i < s.is_boundary.size(); ++i) {
            if (b.drop[i] != d) continue;
            ++ball;
            const double* p = &s.coordinates[3 * i];
            if (test::winding_number(part, p) < 0.5) outside.push_back({p[0], p[1], p[2]});
          }
          const double off = outside.empty() ? 0.0 : test::distances(outside, part).max;
          if (outside.size() == ball && off > 1.0) continue;  // another ball's, well away
          EXPECT_EQ(holds, -1) << "component " << c << " holds two balls";
          // The fits round the block's corners, whose particles lie up to half a spacing outside.
          EXPECT_LT(off, 0.6) << "component " << c << ": ball " << d << " partly outside";
          holds = d;
          std::printf("ball %d: %zu of %zu particles outside, by %.2f at most; ", d, outside.size(), ball,
                      off);
        }
        EXPECT_NE(holds, -1) << "component " << c << " holds no particle";
        std::printf(
            "jitter %.1f, min_component %zu: component %zu holds ball %d, %zu triangles, "
            "volume %.2f\n",
            jitter, min_component, c, holds, part.triangle_count(), t.volume);
      }
    }
}

// A frame that is one small cluster at a rho wide enough for the sheet test to take every particle
// too (a 2 x 2 x 3 lattice, all flagged): its particles are the droplet's, whose hull they get, not a
// sheet without spread ("the 0 boundary particles lie on one plane" before).
TEST(DropletSurface, AFrameThatIsOneDropletGetsItsHull) {
  for (const double rho : {2.5, 3.0, 4.0}) {
    SCOPED_TRACE(testing::Message() << "rho " << rho);
    test::Solid s;
    for (int z = 0; z < 3; ++z)
      for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 2; ++x) s.add(x, y, z, true);
    SurfaceStats stats;
    const SurfaceMesh mesh = test::solid_surface(s, {.rho = rho}, &stats);
    const MeshTopology t = inspect_mesh(mesh);
    EXPECT_TRUE(t.closed() && t.manifold());
    EXPECT_EQ(t.components, 1u);
    EXPECT_EQ(t.euler_characteristic, 2);
    for (std::size_t i = 0; i < s.is_boundary.size(); ++i)
      EXPECT_GT(test::winding_number(mesh, &s.coordinates[3 * i]), 0.5) << "particle " << i << " outside";
  }
}

}  // namespace
}  // namespace brink
