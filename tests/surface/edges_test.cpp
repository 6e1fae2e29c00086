// edge_table() against one std::sort of every half-edge by (lo, hi, corner): random triangle lists
// over a few vertices, so that edges are shared by 1 to many triangles, both ways round, and some
// triangles repeat a vertex (left out).
#include "surface/edges.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <tuple>
#include <vector>

#include "brink/surface.hpp"

namespace brink {
namespace {

using surface::HalfEdge;

TEST(EdgeTable, MatchesOneSortOfAllHalfEdges) {
  std::mt19937 random(7);
  for (int trial = 0; trial < 200; ++trial) {
    SurfaceMesh mesh;
    const auto vertices = std::uniform_int_distribution<std::uint32_t>(1, 40)(random);
    const int triangles = std::uniform_int_distribution<int>(0, 300)(random);
    std::uniform_int_distribution<std::uint32_t> vertex(0, vertices - 1);
    for (int t = 0; t < 3 * triangles; ++t) mesh.triangles.push_back(vertex(random));
    mesh.vertices.assign(3 * vertices, 0.0);

    std::vector<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>> expected;
    for (std::uint32_t c = 0; c < mesh.triangles.size(); ++c) {
      if (surface::degenerate(mesh, c / 3)) continue;
      const std::uint32_t a = mesh.triangles[c], b = mesh.triangles[surface::next_corner(c)];
      expected.emplace_back(std::min(a, b), std::max(a, b), c);
    }
    std::sort(expected.begin(), expected.end());

    const surface::EdgeTable table = surface::edge_table(mesh);
    ASSERT_EQ(table.half_edges.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
      const HalfEdge& e = table.half_edges[i];
      ASSERT_EQ(std::tuple(e.lo, e.hi, e.corner), expected[i]) << "trial " << trial << ", half-edge " << i;
    }
    // The edges: maximal runs of one (lo, hi), in order, covering every half-edge once.
    std::uint32_t next = 0;
    for (const surface::Edge& edge : table.edges) {
      ASSERT_EQ(edge.begin, next);
      ASSERT_GT(edge.end, edge.begin);
      for (std::uint32_t i = edge.begin; i < edge.end; ++i) {
        EXPECT_EQ(table.half_edges[i].lo, table.half_edges[edge.begin].lo);
        EXPECT_EQ(table.half_edges[i].hi, table.half_edges[edge.begin].hi);
      }
      if (edge.end < table.half_edges.size()) {
        const HalfEdge &last = table.half_edges[edge.end - 1], &after = table.half_edges[edge.end];
        EXPECT_TRUE(last.lo != after.lo || last.hi != after.hi);
      }
      next = edge.end;
    }
    EXPECT_EQ(next, table.half_edges.size());
  }
}

}  // namespace
}  // namespace brink
