// inspect_mesh() and the repairs on meshes whose topology is known by construction.
#include <gtest/gtest.h>

#include <vector>

#include "brink/error.hpp"
#include "brink/surface.hpp"
#include "meshes.hpp"
#include "surface/mesh_repair.hpp"

namespace brink {
namespace {

TEST(MeshTopology, CubeIsClosedManifoldSphere) {
  const MeshTopology t = inspect_mesh(test::cube());
  EXPECT_EQ(t.vertices, 8u);
  EXPECT_EQ(t.triangles, 12u);
  EXPECT_EQ(t.edges, 18u);
  EXPECT_TRUE(t.closed());
  EXPECT_TRUE(t.manifold());
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.euler_characteristic, 2);
  EXPECT_NEAR(t.volume, 1.0, 1e-14);
  EXPECT_NEAR(t.area, 6.0, 1e-14);
}

TEST(MeshTopology, HoleFlipAndDegenerateAreSeen) {
  SurfaceMesh open = test::cube();
  open.triangles.resize(open.triangles.size() - 3);
  const MeshTopology a = inspect_mesh(open);
  EXPECT_EQ(a.boundary_edges, 3u);
  EXPECT_FALSE(a.closed());

  SurfaceMesh flipped = test::cube();
  std::swap(flipped.triangles[0], flipped.triangles[1]);
  const MeshTopology b = inspect_mesh(flipped);
  EXPECT_EQ(b.misoriented_edges, 3u);
  EXPECT_EQ(b.boundary_edges, 0u);
  EXPECT_FALSE(b.closed());

  SurfaceMesh degenerate = test::cube();
  degenerate.triangles.insert(degenerate.triangles.end(), {0, 0, 1});
  EXPECT_EQ(inspect_mesh(degenerate).degenerate_triangles, 1u);
  EXPECT_FALSE(inspect_mesh(degenerate).closed());

  SurfaceMesh wrong = test::cube();
  wrong.triangles[4] = 99;
  EXPECT_THROW(inspect_mesh(wrong), InputError);
}

TEST(MeshTopology, TwoCubesOnAnEdgeAreRepaired) {
  SurfaceMesh m;
  test::add_cube(m, 0, 0, 0);
  test::add_cube(m, 1, 1, 0);  // shares the edge x = y = 1, z in [0, 1]
  test::weld(m);
  const MeshTopology before = inspect_mesh(m);
  EXPECT_EQ(before.non_manifold_edges, 1u);
  EXPECT_EQ(before.components, 1u);  // joined through that edge
  EXPECT_FALSE(before.closed());

  const surface::SplitResult split = surface::split_non_manifold(m);
  EXPECT_EQ(split.copies, 2u);  // each end of the edge gets a second vertex
  EXPECT_EQ(split.components, 2u);
  const MeshTopology after = inspect_mesh(m);
  EXPECT_TRUE(after.manifold());
  EXPECT_EQ(after.components, 2u);
  EXPECT_EQ(after.euler_characteristic, 4);
  EXPECT_NEAR(after.volume, 2.0, 1e-14);
}

TEST(MeshTopology, TwoCubesOnAVertexAreRepaired) {
  SurfaceMesh m;
  test::add_cube(m, 0, 0, 0);
  test::add_cube(m, 1, 1, 1);
  test::weld(m);
  const MeshTopology before = inspect_mesh(m);
  EXPECT_TRUE(before.closed());
  EXPECT_EQ(before.non_manifold_vertices, 1u);
  EXPECT_FALSE(before.manifold());
  EXPECT_EQ(surface::split_non_manifold(m).copies, 1u);
  EXPECT_TRUE(inspect_mesh(m).manifold());
}

// A chain of cubes, each touching the next at one corner: closed, consistently oriented, with one
// pinched vertex (two fans) per contact; the count is the same with a triangle taken off the first
// cube's far corner (open: the check that needs no orientation).
TEST(MeshTopology, PinchedVerticesAreCountedOnceWithOrWithoutAHole) {
  for (int cubes = 1; cubes <= 5; ++cubes) {
    SCOPED_TRACE(cubes);
    SurfaceMesh chain;
    for (int i = 0; i < cubes; ++i) test::add_cube(chain, i, i, i);
    test::weld(chain);
    const MeshTopology closed = inspect_mesh(chain);
    EXPECT_TRUE(closed.closed());
    EXPECT_EQ(closed.non_manifold_vertices, static_cast<std::size_t>(cubes - 1));
    EXPECT_EQ(closed.components, static_cast<std::size_t>(cubes));  // triangles join through edges only

    SurfaceMesh open = chain;
    open.triangles.erase(open.triangles.begin(), open.triangles.begin() + 3);  // a face at x = 0
    const MeshTopology holed = inspect_mesh(open);
    EXPECT_FALSE(holed.closed());
    EXPECT_EQ(holed.non_manifold_vertices, static_cast<std::size_t>(cubes - 1));
  }
}

// remove_unused_vertices keeps a mesh whose every vertex is used as it is, and otherwise keeps the used
// ones in their order, each triangle at the same positions.
TEST(MeshTopology, UnusedVerticesGoAndUsedOnesKeepTheirOrder) {
  const SurfaceMesh cube = test::cube();
  SurfaceMesh same = cube;
  surface::remove_unused_vertices(same);
  EXPECT_EQ(same.vertices, cube.vertices);
  EXPECT_EQ(same.triangles, cube.triangles);

  SurfaceMesh spread;  // the cube's vertices with an unused one before each
  for (std::size_t v = 0; v < cube.vertex_count(); ++v) {
    spread.vertices.insert(spread.vertices.end(), {-1.0, -2.0, double(v)});
    spread.vertices.insert(spread.vertices.end(), &cube.vertices[3 * v], &cube.vertices[3 * v + 3]);
  }
  for (const std::uint32_t v : cube.triangles) spread.triangles.push_back(2 * v + 1);
  surface::remove_unused_vertices(spread);
  EXPECT_EQ(spread.vertices, cube.vertices);
  EXPECT_EQ(spread.triangles, cube.triangles);
}

// Four unit cubes in a 2 x 2 block: their shared faces cancel in pairs, and what is left is the block's
// closed surface.
TEST(MeshTopology, FourCubesFuseIntoOneBlock) {
  SurfaceMesh m;
  for (const double x : {0.0, 1.0})
    for (const double y : {0.0, 1.0}) test::add_cube(m, x, y, 0);
  test::weld(m);
  EXPECT_EQ(surface::remove_degenerate_and_doubled(m), 16u);
  EXPECT_EQ(surface::split_non_manifold(m).copies, 0u);
  surface::remove_unused_vertices(m);
  const MeshTopology t = inspect_mesh(m);
  EXPECT_TRUE(t.manifold());
  EXPECT_EQ(t.vertices, 18u);
  EXPECT_EQ(t.euler_characteristic, 2);
  EXPECT_NEAR(t.volume, 4.0, 1e-14);
  EXPECT_NEAR(t.area, 16.0, 1e-14);
}

// closed_manifold() (half-edges alone) agrees with inspect_mesh()'s manifold() on each kind of defect.
TEST(MeshTopology, ClosedManifoldAgreesWithInspectMesh) {
  std::vector<SurfaceMesh> meshes;
  meshes.push_back(test::cube());
  SurfaceMesh open = test::cube();
  open.triangles.resize(open.triangles.size() - 3);
  meshes.push_back(open);
  SurfaceMesh flipped = test::cube();
  std::swap(flipped.triangles[0], flipped.triangles[1]);
  meshes.push_back(flipped);
  SurfaceMesh degenerate = test::cube();
  degenerate.triangles.insert(degenerate.triangles.end(), {0, 0, 1});
  meshes.push_back(degenerate);
  SurfaceMesh on_edge, on_vertex, apart;
  test::add_cube(on_edge, 0, 0, 0);
  test::add_cube(on_edge, 1, 1, 0);
  test::weld(on_edge);
  meshes.push_back(on_edge);
  test::add_cube(on_vertex, 0, 0, 0);
  test::add_cube(on_vertex, 1, 1, 1);
  test::weld(on_vertex);
  meshes.push_back(on_vertex);
  test::add_cube(apart, 0, 0, 0);
  test::add_cube(apart, 3, 0, 0);
  meshes.push_back(apart);
  std::size_t manifold = 0;
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    const bool expected = inspect_mesh(meshes[i], {.self_intersections = false}).manifold();
    EXPECT_EQ(surface::closed_manifold(meshes[i]), expected) << "mesh " << i;
    manifold += expected;
  }
  EXPECT_EQ(manifold, 2u);  // the cube and the two cubes apart
}

TEST(MeshTopology, DoubledTrianglesCancelOrCollapse) {
  SurfaceMesh m = test::cube();
  m.triangles.insert(m.triangles.end(), {0, 2, 3});           // a copy facing the same way
  m.triangles.insert(m.triangles.end(), {4, 6, 7, 4, 7, 6});  // a fin: two facing opposite ways
  m.triangles.insert(m.triangles.end(), {1, 1, 2});           // degenerate
  EXPECT_EQ(surface::remove_degenerate_and_doubled(m), 4u);
  EXPECT_TRUE(inspect_mesh(m).manifold());
  EXPECT_EQ(m.triangle_count(), 12u);
}

// Two cubes stacked on a face split along different diagonals: the shared square is two quads facing
// opposite ways that no triangle of the other matches, and they cancel as quads.
TEST(MeshTopology, CoincidentQuadsWithOtherDiagonalsCancel) {
  SurfaceMesh m;
  test::add_cube(m, 0, 0, 0);
  test::add_cube(m, 0, 0, 1, true);
  test::weld(m);
  EXPECT_FALSE(inspect_mesh(m).manifold());
  EXPECT_EQ(surface::remove_degenerate_and_doubled(m), 4u);
  surface::remove_unused_vertices(m);
  const MeshTopology t = inspect_mesh(m);
  EXPECT_TRUE(t.manifold());
  EXPECT_EQ(t.vertices, 12u);
  EXPECT_EQ(t.euler_characteristic, 2);
  EXPECT_NEAR(t.volume, 2.0, 1e-14);
}

TEST(MeshTopology, ComponentsKeptAndUnusedVerticesDropped) {
  SurfaceMesh m;
  test::add_cube(m, 0, 0, 0);
  test::add_cube(m, 3, 0, 0);
  std::size_t count = 0;
  const std::vector<std::uint32_t> component = surface::triangle_components(m, count);
  ASSERT_EQ(count, 2u);
  EXPECT_EQ(surface::keep_components(m, component, {0, 1}), 12u);
  surface::remove_unused_vertices(m);
  EXPECT_EQ(m.vertex_count(), 8u);
  EXPECT_EQ(m.vertices[0], 3.0);
  EXPECT_TRUE(inspect_mesh(m).manifold());
}

}  // namespace
}  // namespace brink
