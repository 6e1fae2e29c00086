// Where the handle search may start (near_bends): everywhere on a tube thin enough for a short loop
// round it, nowhere on a torus or a sphere whose loops are long, and on a cube exactly the vertices
// within the reach of an edge along the faces.
#include "surface/handle_sources.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "brink/surface.hpp"
#include "meshes.hpp"
#include "surface/edit_mesh.hpp"

namespace brink {
namespace {

constexpr double kBend = 30.0 * M_PI / 180.0;

// A torus round the z axis (radii major and minor), `around` segments the long way and `across` the
// short way, its triangles facing out.
SurfaceMesh torus(double major, double minor, int around, int across) {
  SurfaceMesh m;
  for (int i = 0; i < around; ++i)
    for (int j = 0; j < across; ++j) {
      const double u = 2.0 * M_PI * i / around, v = 2.0 * M_PI * j / across;
      const double r = major + minor * std::cos(v);
      m.vertices.insert(m.vertices.end(), {r * std::cos(u), r * std::sin(u), minor * std::sin(v)});
    }
  const auto at = [&](int i, int j) {
    return static_cast<std::uint32_t>(((i + around) % around) * across + (j + across) % across);
  };
  for (int i = 0; i < around; ++i)
    for (int j = 0; j < across; ++j) {
      m.triangles.insert(m.triangles.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m.triangles.insert(m.triangles.end(), {at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return m;
}

// The cube [0, n]^3, each face a grid of unit squares split along a diagonal, facing out, welded.
SurfaceMesh grid_cube(int n) {
  SurfaceMesh m;
  for (int axis = 0; axis < 3; ++axis)
    for (const int side : {0, n}) {
      const int a = (axis + 1) % 3, b = (axis + 2) % 3;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          std::array<std::array<double, 3>, 4> q;
          const int di[4] = {0, 1, 1, 0}, dj[4] = {0, 0, 1, 1};
          for (int k = 0; k < 4; ++k) {
            q[k][axis] = side, q[k][a] = i + di[k], q[k][b] = j + dj[k];
          }
          if (side == 0) std::swap(q[1], q[3]);  // (a, b, axis) is right-handed: outward at side n
          const auto base = static_cast<std::uint32_t>(m.vertex_count());
          for (const auto& p : q) m.vertices.insert(m.vertices.end(), p.begin(), p.end());
          m.triangles.insert(m.triangles.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
        }
    }
  test::weld(m);
  return m;
}

std::size_t count(const std::vector<std::uint8_t>& near) {
  return static_cast<std::size_t>(std::count(near.begin(), near.end(), 1));
}

TEST(HandleSources, EveryVertexOfAThinTube) {
  // Minor circumference 2 pi: a loop round the tube under the perimeter of 8.
  SurfaceMesh m = torus(10.0, 1.0, 96, 12);
  ASSERT_EQ(inspect_mesh(m).euler_characteristic, 0);
  surface::EditMesh e(m, 1);
  EXPECT_EQ(count(surface::near_bends(e, 8.0, kBend)), m.vertex_count());
}

TEST(HandleSources, NoVertexOfAThickTorusOrABall) {
  // Every loop round this torus's handle is over 2 pi 20, far beyond the perimeter of 8.
  SurfaceMesh t = torus(100.0, 20.0, 192, 48);
  surface::EditMesh torus_edit(t, 1);
  EXPECT_EQ(count(surface::near_bends(torus_edit, 8.0, kBend)), 0u);
  // A ball of radius 40: a grid cube pushed out onto the sphere.
  SurfaceMesh ball = grid_cube(16);
  for (std::size_t v = 0; v < ball.vertex_count(); ++v) {
    double* p = &ball.vertices[3 * v];
    const double x = p[0] - 8.0, y = p[1] - 8.0, z = p[2] - 8.0, r = std::sqrt(x * x + y * y + z * z);
    p[0] = 40.0 * x / r, p[1] = 40.0 * y / r, p[2] = 40.0 * z / r;
  }
  ASSERT_TRUE(inspect_mesh(ball).manifold());
  surface::EditMesh ball_edit(ball, 1);
  EXPECT_EQ(count(surface::near_bends(ball_edit, 8.0, kBend)), 0u);
}

TEST(HandleSources, CubeVerticesWithinReachOfAnEdge) {
  const int n = 10;
  SurfaceMesh m = grid_cube(n);
  const MeshTopology topology = inspect_mesh(m);
  ASSERT_TRUE(topology.closed() && topology.manifold());
  ASSERT_GT(topology.volume, 0.0);  // facing out
  surface::EditMesh e(m, 1);
  const double reach = 2.5;  // the perimeter over 2 pi
  const std::vector<std::uint8_t> near = surface::near_bends(e, 2.0 * M_PI * reach, kBend);
  std::size_t expected = 0;
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    // Along the face a vertex lies on, the distance to its border (on an edge: zero): the grid's
    // edges run straight to it, so the walk along the edges finds it exactly.
    const double* p = &m.vertices[3 * v];
    double border = INFINITY;
    for (int k = 0; k < 3; ++k)
      if (p[k] != 0.0 && p[k] != n) border = std::min({border, p[k], n - p[k]});
    int on_faces = 0;
    for (int k = 0; k < 3; ++k) on_faces += p[k] == 0.0 || p[k] == n;
    const bool within = on_faces > 1 || border <= reach;
    expected += within;
    EXPECT_EQ(near[v] != 0, within) << "vertex " << v << " at " << p[0] << " " << p[1] << " " << p[2];
  }
  EXPECT_GT(expected, 0u);
  EXPECT_LT(expected, m.vertex_count());
}

}  // namespace
}  // namespace brink
