// The pull's parts (particle_pull.cpp) against independent answers: the crossing test against every
// pair of triangles by CGAL's exact predicates, and the exposure test on a lattice block whose
// surface particles are known.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "brink/surface.hpp"
#include "meshes.hpp"
#include "spatial/grid.hpp"
#include "surface/crossing_triangles.hpp"
#include "surface/pull_points.hpp"
#include "surface/triangle_crossing.hpp"

namespace brink {
namespace {

// Every triangle that crosses another (triangles_cross), over all pairs.
std::vector<std::uint8_t> brute_force_crossings(const SurfaceMesh& m) {
  const auto position = [&](std::uint32_t v) {
    return std::array<double, 3>{m.vertices[3 * v], m.vertices[3 * v + 1], m.vertices[3 * v + 2]};
  };
  std::vector<std::uint8_t> out(m.triangle_count(), 0);
  for (std::uint32_t a = 0; a < m.triangle_count(); ++a)
    for (std::uint32_t b = a + 1; b < m.triangle_count(); ++b) {
      if (surface::triangles_cross(&m.triangles[3 * a], &m.triangles[3 * b], position)) out[a] = out[b] = 1;
    }
  return out;
}

// A 4 x 4 layer of unit cubes a tenth apart and one cube three times larger beside them (its
// triangles' bounding spheres the largest), with corners moved at random so that faces pass through
// their neighbours' or stop short of them.
TEST(PullParts, CrossingTrianglesAgreeWithEveryPair) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> jitter(-0.35, 0.35);
  int crossing = 0, total = 0;
  for (int trial = 0; trial < 40; ++trial) {
    SurfaceMesh m;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) test::add_cube(m, 1.1 * i, 1.1 * j, 0.0, (i + j) % 2 == 1);
    const std::size_t big = m.vertex_count();
    test::add_cube(m, 0.0, 0.0, 0.0);
    for (std::size_t v = big; v < m.vertex_count(); ++v)
      m.vertices[3 * v] = 3.0 * m.vertices[3 * v], m.vertices[3 * v + 1] = 3.0 * m.vertices[3 * v + 1],
                     m.vertices[3 * v + 2] = 1.15 + 3.0 * m.vertices[3 * v + 2];
    for (std::size_t v = 0; v < big; ++v)
      if (rng() % 3 == 0)
        for (int k = 0; k < 3; ++k) m.vertices[3 * v + k] += jitter(rng);
    const std::vector<std::uint8_t> expected = brute_force_crossings(m);
    // All, half, and few enough (under a quarter) that only the triangles near them are searched.
    std::vector<std::uint32_t> all(m.triangle_count()), odd, few;
    for (std::uint32_t t = 0; t < m.triangle_count(); ++t) {
      all[t] = t;
      if (t % 2 == 1) odd.push_back(t);
      if (t % 7 == 3) few.push_back(t);
    }
    const auto position = [&](std::uint32_t v) {
      return std::array<double, 3>{m.vertices[3 * v], m.vertices[3 * v + 1], m.vertices[3 * v + 2]};
    };
    for (const int threads : {1, 3}) {
      std::vector<std::uint8_t> found(all.size(), 0), some(odd.size(), 0), near(few.size(), 0);
      std::vector<std::uint32_t> partner(all.size(), UINT32_MAX), near_partner(few.size(), UINT32_MAX);
      surface::mark_crossing_triangles(m, all, found, threads, partner);
      EXPECT_EQ(found, expected) << "trial " << trial << ", " << threads << " threads";
      surface::mark_crossing_triangles(m, odd, some, threads);
      for (std::size_t k = 0; k < odd.size(); ++k) EXPECT_EQ(some[k], expected[odd[k]]) << "trial " << trial;
      surface::mark_crossing_triangles(m, few, near, threads, near_partner);
      for (std::size_t k = 0; k < few.size(); ++k) {
        EXPECT_EQ(near[k], expected[few[k]]) << "trial " << trial;
        // The partner is one that crosses it, and the same one whatever else is tested.
        EXPECT_EQ(near_partner[k], partner[few[k]]) << "trial " << trial;
      }
      for (std::uint32_t t = 0; t < all.size(); ++t)
        if (found[t])
          EXPECT_TRUE(surface::triangles_cross(&m.triangles[3 * t], &m.triangles[3 * partner[t]], position));
        else
          EXPECT_EQ(partner[t], UINT32_MAX);
    }
    for (const std::uint8_t c : expected) crossing += c, ++total;
  }
  // The trials must hold both answers in numbers, or the comparison proves little.
  EXPECT_GT(crossing, total / 20);
  EXPECT_LT(crossing, total / 2);
}

// A 6 x 6 x 6 lattice of unit spacing: the exposure test within 1.5 spacings about the outward normal.
TEST(PullParts, ExposedOnTheSurfaceOnly) {
  std::vector<Vec<3>> points;
  for (int z = 0; z < 6; ++z)
    for (int y = 0; y < 6; ++y)
      for (int x = 0; x < 6; ++x) points.push_back({double(x), double(y), double(z)});
  const Vec<3> up = {0.0, 0.0, 1.0};
  auto exposed = [&](const std::vector<Vec<3>>& p, const Vec<3>& at, const Vec<3>& outward) {
    SparseGrid<3> grid;
    grid.build(std::span<const Vec<3>>(p), Vec<3>{-1.0, -1.0, -1.0}, 1.5);
    const Vec<3> local = {at[0] + 1.0, at[1] + 1.0, at[2] + 1.0};
    return surface::exposed(grid, local, outward, 1.5);
  };
  EXPECT_TRUE(exposed(points, {2, 3, 5}, up));                     // on the top face
  EXPECT_TRUE(exposed(points, {5, 5, 5}, {0.577, 0.577, 0.577}));  // a corner
  EXPECT_FALSE(exposed(points, {2, 3, 4}, up));                    // a layer under it
  EXPECT_FALSE(exposed(points, {2, 3, 5}, {1.0, 0.0, 0.0}));       // the face's own neighbours, sideways
  // A particle 0.4 above the face, off to one side: in the cone (within 60 degrees) it covers the
  // one under it; farther out (70 degrees) it does not.
  std::vector<Vec<3>> more = points;
  more.push_back({2.0 + 0.4 * std::tan(0.9), 3.0, 5.4});  // 51.6 degrees off the normal
  EXPECT_FALSE(exposed(more, {2, 3, 5}, up));
  more.back() = {2.0 + 0.4 * std::tan(1.22), 3.0, 5.4};  // 69.9 degrees off
  EXPECT_TRUE(exposed(more, {2, 3, 5}, up));
}

}  // namespace
}  // namespace brink
