// Joining components that nearly touch: two balls a hair apart become one closed ball-like surface
// that CGAL finds free of self-intersections, balls farther apart than the gap stay apart, and three
// balls that all touch each other are joined twice, not three times (no handle).
#include "surface/component_bridge.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "brink/surface.hpp"
#include "cgal_soup.hpp"
#include "surface/mesh_repair.hpp"

namespace brink {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
namespace PMP = CGAL::Polygon_mesh_processing;

// A UV sphere of radius 1 about c (poles on the z axis, a vertex at azimuth 0 on the equator),
// triangles facing out.
void add_sphere(SurfaceMesh& m, double cx, double cy, double cz, double azimuth = 0.0, int slices = 24,
                int stacks = 12) {
  const auto base = static_cast<std::uint32_t>(m.vertex_count());
  m.vertices.insert(m.vertices.end(), {cx, cy, cz + 1.0});
  for (int i = 1; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      const double polar = M_PI * i / stacks, a = azimuth + 2.0 * M_PI * j / slices;
      m.vertices.insert(m.vertices.end(), {cx + std::sin(polar) * std::cos(a),
                                           cy + std::sin(polar) * std::sin(a), cz + std::cos(polar)});
    }
  m.vertices.insert(m.vertices.end(), {cx, cy, cz - 1.0});
  const auto ring = [&](int i, int j) {
    return base + 1 + static_cast<std::uint32_t>((i - 1) * slices + (j % slices));
  };
  const std::uint32_t south = base + 1 + static_cast<std::uint32_t>((stacks - 1) * slices);
  for (int j = 0; j < slices; ++j) {
    m.triangles.insert(m.triangles.end(), {base, ring(1, j), ring(1, j + 1)});
    m.triangles.insert(m.triangles.end(), {south, ring(stacks - 1, j + 1), ring(stacks - 1, j)});
    for (int i = 1; i + 1 < stacks; ++i) {
      m.triangles.insert(m.triangles.end(), {ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
      m.triangles.insert(m.triangles.end(), {ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
    }
  }
}

bool cgal_self_intersects(const SurfaceMesh& m) {
  const test::Soup<Kernel::Point_3> soup = test::cgal_soup<Kernel::Point_3>(m);
  CGAL::Surface_mesh<Kernel::Point_3> mesh;
  PMP::polygon_soup_to_polygon_mesh(soup.points, soup.faces, mesh);
  return PMP::does_self_intersect(mesh);
}

// The mesh a user gets: no unused vertex, then what inspect_mesh and CGAL say.
MeshTopology checked(SurfaceMesh& m) {
  surface::remove_unused_vertices(m);
  const MeshTopology t = inspect_mesh(m);
  EXPECT_TRUE(t.manifold());
  EXPECT_TRUE(t.watertight());
  EXPECT_EQ(t.self_intersecting_pairs, 0);
  EXPECT_FALSE(cgal_self_intersects(m));
  return t;
}

TEST(ComponentBridge, TwoBallsAHairApartBecomeOneBall) {
  SurfaceMesh m;
  add_sphere(m, 0.0, 0.0, 0.0);
  add_sphere(m, 2.01, 0.0, 0.0, M_PI / 24);  // (1, 0, 0) 0.01 from its surface, its nearest vertex 0.13
  const double before = inspect_mesh(m).volume;
  const surface::BridgeStats stats = surface::bridge_touching_components(m, 0.1, 5.0);
  EXPECT_EQ(stats.bridges, 1u);
  EXPECT_EQ(stats.refused, 0u);
  const MeshTopology t = checked(m);
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.euler_characteristic, 2);
  EXPECT_GE(t.min_angle_degrees, 5.0);
  // The tube is short and thin: it adds or removes well under 1 % of the balls' volume.
  EXPECT_NEAR(t.volume, before, 0.01 * before);
}

// A small coarse ball beside a large fine one, in 24 directions, their nearest vertices 0.01 apart:
// the rings differ in size and sit askew, and each join must still close into one ball.
TEST(ComponentBridge, AskewRingsJoinIntoOneBall) {
  int joined = 0, tried = 0;
  for (int slices : {5, 7, 11})
    for (int d = 0; d < 8; ++d) {
      const double polar = 0.4 + 0.3 * d, azimuth = 1.7 * d;
      const double dir[3] = {std::sin(polar) * std::cos(azimuth), std::sin(polar) * std::sin(azimuth),
                             std::cos(polar)};
      SCOPED_TRACE(::testing::Message() << slices << " slices, direction " << d);
      SurfaceMesh m;
      add_sphere(m, 0.0, 0.0, 0.0, 0.0, 40, 20);
      const std::size_t first = m.vertex_count();
      add_sphere(m, 0.0, 0.0, 0.0, 0.3 * d, slices, slices / 2 + 1);
      for (std::size_t i = 3 * first; i < m.vertices.size(); ++i) m.vertices[i] *= 0.3;
      // The small ball's vertex farthest back along dir moved to 0.01 beyond the large one's farthest.
      const auto along = [&](std::size_t v) {
        return m.vertices[3 * v] * dir[0] + m.vertices[3 * v + 1] * dir[1] + m.vertices[3 * v + 2] * dir[2];
      };
      std::size_t hi = 0, lo = first;
      for (std::size_t v = 0; v < m.vertex_count(); ++v) {
        if (v < first && along(v) > along(hi)) hi = v;
        if (v >= first && along(v) < along(lo)) lo = v;
      }
      double shift[3];
      for (int k = 0; k < 3; ++k) shift[k] = m.vertices[3 * hi + k] - m.vertices[3 * lo + k] + 0.01 * dir[k];
      for (std::size_t v = first; v < m.vertex_count(); ++v)
        for (int k = 0; k < 3; ++k) m.vertices[3 * v + k] += shift[k];
      const surface::BridgeStats stats = surface::bridge_touching_components(m, 0.05, 5.0);
      const MeshTopology t = checked(m);
      EXPECT_EQ(t.components, 2u - stats.bridges);
      EXPECT_EQ(t.euler_characteristic, stats.bridges ? 2 : 4);
      joined += static_cast<int>(stats.bridges);
      ++tried;
    }
  std::printf("askew rings: %d of %d pairs joined\n", joined, tried);
  EXPECT_GE(joined, tried / 2);  // a join may be refused (too sharp, crossing), but not most
}

// Twelve small balls round a large one, each 0.01 from it (a splash's droplets at a body): twelve
// joins in one pass, each checked against the mesh and the tubes made before it.
TEST(ComponentBridge, ManyDropletsJoinTheBody) {
  SurfaceMesh m;
  add_sphere(m, 0.0, 0.0, 0.0, 0.0, 40, 20);
  const double r = 0.2;
  for (int i = 0; i < 12; ++i) {
    const double polar = M_PI * (0.5 + i / 2) / 6.0, azimuth = M_PI * (i % 2) + 0.4 * i;
    const double d = 1.0 + r + 0.01;  // the small ball's centre, from the large one's
    const std::size_t first = m.vertex_count();
    add_sphere(m, 0.0, 0.0, 0.0, 0.2 * i, 12, 6);
    for (std::size_t k = 3 * first; k < m.vertices.size(); ++k) m.vertices[k] *= r;
    const double c[3] = {d * std::sin(polar) * std::cos(azimuth), d * std::sin(polar) * std::sin(azimuth),
                         d * std::cos(polar)};
    for (std::size_t v = first; v < m.vertex_count(); ++v)
      for (int k = 0; k < 3; ++k) m.vertices[3 * v + k] += c[k];
  }
  ASSERT_EQ(inspect_mesh(m).components, 13u);
  const surface::BridgeStats stats = surface::bridge_touching_components(m, 0.05, 5.0);
  const MeshTopology t = checked(m);
  EXPECT_EQ(t.components, 13u - stats.bridges);
  EXPECT_EQ(t.euler_characteristic, 2 * static_cast<long long>(t.components));
  std::printf("droplets at a body: %zu of 12 joined\n", stats.bridges);
  EXPECT_GE(stats.bridges, 10u);  // a join may be refused, not most
}

TEST(ComponentBridge, BallsFartherThanTheGapStayApart) {
  SurfaceMesh m;
  add_sphere(m, 0.0, 0.0, 0.0);
  add_sphere(m, 2.3, 0.0, 0.0);
  const SurfaceMesh before = m;
  EXPECT_EQ(surface::bridge_touching_components(m, 0.1, 5.0).bridges, 0u);
  EXPECT_EQ(m.triangles, before.triangles);
  EXPECT_EQ(m.vertices, before.vertices);
}

TEST(ComponentBridge, ThreeBallsThatAllTouchMakeNoHandle) {
  SurfaceMesh m;  // centres on a triangle of side 2.02: each ball 0.02 from the two others
  const double side = 2.02, h = side * std::sqrt(3.0) / 2.0;
  add_sphere(m, 0.0, 0.0, 0.0);
  add_sphere(m, side, 0.0, 0.0, 0.3);
  add_sphere(m, side / 2.0, h, 0.0, 0.7);
  EXPECT_EQ(surface::bridge_touching_components(m, 0.15, 5.0).bridges, 2u);
  const MeshTopology t = checked(m);
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.euler_characteristic, 2);  // three joins would have made a torus (0)
}

}  // namespace
}  // namespace brink
