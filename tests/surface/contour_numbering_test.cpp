// Marching tetrahedra's vertex numbering (number_corners: the corners spread over z layers, each layer
// sorted on its own, packed into 64 bits or kept as pairs when a layer's keys need more than 32 bits):
// checked against the positions themselves. Each triangulation edge the level crosses is one vertex,
// wherever its corners come from, so a mesh of two far-apart balls is the mesh of one ball twice,
// position for position, and neither depends on the thread count.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <vector>

#include "brink/surface.hpp"
#include "surface/block_field.hpp"
#include "surface/marching_tetrahedra.hpp"

namespace brink {
namespace {

constexpr double kRadius = 10.3;  // cells: the level passes between grid vertices, never through one

// The blocks of [-16, 16)^3 cells around each centre (in blocks of 8 cells), filled with a ball of
// kRadius around it, negated so that the contour faces out.
SurfaceMesh balls(const std::vector<std::array<std::int64_t, 3>>& centres, int threads) {
  std::vector<CellCoord<3>> blocks;
  for (const auto& c : centres)
    for (std::int64_t z = -2; z < 2; ++z)
      for (std::int64_t y = -2; y < 2; ++y)
        for (std::int64_t x = -2; x < 2; ++x) blocks.push_back({c[0] / 8 + x, c[1] / 8 + y, c[2] / 8 + z});
  std::sort(blocks.begin(), blocks.end(), cell_before<3>);
  surface::BlockField field(Vec<3>{0.0, 0.0, 0.0}, 1.0, std::move(blocks), -1.0);
  field.fill(threads, [&](const Vec<3>& p) {
    double nearest = 1e300;
    for (const auto& c : centres) {
      const double dx = p[0] - c[0], dy = p[1] - c[1], dz = p[2] - c[2];
      nearest = std::min(nearest, std::sqrt(dx * dx + dy * dy + dz * dz) - kRadius);
    }
    return -nearest;
  });
  return surface::contour_unrefined(field, 0.0, threads);
}

using Position = std::array<double, 3>;

Position vertex(const SurfaceMesh& m, std::uint32_t v) {
  return {m.vertices[3 * v], m.vertices[3 * v + 1], m.vertices[3 * v + 2]};
}

// The triangles as corner positions, shifted by `by` and sorted: a mesh independent of its numbering.
std::vector<std::array<Position, 3>> triangles_by_position(const SurfaceMesh& m, const Position& by) {
  std::vector<std::array<Position, 3>> out;
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    std::array<Position, 3> tri;
    for (int k = 0; k < 3; ++k) {
      tri[k] = vertex(m, m.triangles[3 * t + k]);
      for (int i = 0; i < 3; ++i) tri[k][i] -= by[i];
    }
    out.push_back(tri);
  }
  std::sort(out.begin(), out.end());
  return out;
}

void expect_one_vertex_per_position(const SurfaceMesh& m) {
  std::map<Position, std::uint32_t> seen;
  for (std::uint32_t v = 0; v < m.vertex_count(); ++v)
    EXPECT_TRUE(seen.emplace(vertex(m, v), v).second)
        << "vertex " << v << " repeats vertex " << seen[vertex(m, v)];
}

TEST(ContourNumbering, OneBallIsClosedWithOneVertexPerCrossing) {
  const SurfaceMesh one = balls({{0, 0, 0}}, 1);
  ASSERT_GT(one.triangle_count(), 1000u);
  expect_one_vertex_per_position(one);
  const MeshTopology t = inspect_mesh(one, {.self_intersections = false});
  EXPECT_TRUE(t.manifold());
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.euler_characteristic, 2);
  EXPECT_EQ(t.vertices, one.vertex_count());  // every vertex on a triangle
}

TEST(ContourNumbering, FarApartBallsAreTheSameBallTwice) {
  // 2^15 cells apart on x and y: a layer's keys need 3 + 16 + 16 bits, over the 32 of a packed corner.
  constexpr std::int64_t kFar = std::int64_t{1} << 15;
  const SurfaceMesh one = balls({{0, 0, 0}}, 1);
  const SurfaceMesh near_pair = balls({{0, 0, 0}, {64, 0, 0}}, 1);  // packed corners
  const SurfaceMesh far_pair = balls({{0, 0, 0}, {kFar, kFar, 0}}, 1);
  for (const SurfaceMesh* pair : {&near_pair, &far_pair}) {
    EXPECT_EQ(pair->vertex_count(), 2 * one.vertex_count());
    EXPECT_EQ(pair->triangle_count(), 2 * one.triangle_count());
    expect_one_vertex_per_position(*pair);
    const MeshTopology t = inspect_mesh(*pair, {.self_intersections = false});
    EXPECT_TRUE(t.manifold());
    EXPECT_EQ(t.components, 2u);
    EXPECT_EQ(t.euler_characteristic, 4);
  }
  // The far pair's first ball, triangle for triangle by position, is the ball alone; so is its second,
  // moved back (the positions are exact: small integers plus a crossing's fraction).
  const auto alone = triangles_by_position(one, {0.0, 0.0, 0.0});
  SurfaceMesh first = far_pair, second = far_pair;
  auto keep = [](SurfaceMesh& m, bool low) {
    std::vector<std::uint32_t> kept;
    for (std::size_t t = 0; t < m.triangle_count(); ++t)
      if ((m.vertices[3 * m.triangles[3 * t]] < 1000.0) == low)
        kept.insert(kept.end(), &m.triangles[3 * t], &m.triangles[3 * t + 3]);
    m.triangles = kept;
  };
  keep(first, true), keep(second, false);
  EXPECT_EQ(triangles_by_position(first, {0.0, 0.0, 0.0}), alone);
  const auto moved = triangles_by_position(second, {double(kFar), double(kFar), 0.0});
  ASSERT_EQ(moved.size(), alone.size());
  double worst = 0.0;
  for (std::size_t t = 0; t < moved.size(); ++t)
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < 3; ++i) worst = std::max(worst, std::abs(moved[t][k][i] - alone[t][k][i]));
  EXPECT_LT(worst, 1e-9);
}

TEST(ContourNumbering, ThreadCountDoesNotChangeTheMesh) {
  constexpr std::int64_t kFar = std::int64_t{1} << 15;
  for (const std::vector<std::array<std::int64_t, 3>>& centres :
       {std::vector<std::array<std::int64_t, 3>>{{0, 0, 0}, {40, 8, -24}},
        std::vector<std::array<std::int64_t, 3>>{{0, 0, 0}, {kFar, kFar, 0}}}) {
    const SurfaceMesh one = balls(centres, 1);
    for (const int threads : {2, 3, 7}) {
      const SurfaceMesh m = balls(centres, threads);
      EXPECT_EQ(m.triangles, one.triangles) << threads << " threads";
      EXPECT_EQ(m.vertices, one.vertices) << threads << " threads";
    }
  }
}

}  // namespace
}  // namespace brink
