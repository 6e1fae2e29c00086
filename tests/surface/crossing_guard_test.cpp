// The crossing test that sliver removal's cuts and crease collapses pass (CrossingGuard) against
// CGAL's exact self-intersection test over the whole mesh (inspect_mesh), on two unit cubes a tenth
// apart (a thin gap, as between the sides of a sheet) while one corner of the first moves about: the
// guard must refuse exactly the moves that push a face through the other cube's.
#include "surface/crossing_guard.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "brink/surface.hpp"
#include "meshes.hpp"
#include "surface/edit_mesh.hpp"

namespace brink {
namespace {

TEST(CrossingGuard, AgreesWithCgalOnAThinGap) {
  SurfaceMesh m;
  test::add_cube(m, 0, 0, 0);
  test::add_cube(m, 1.1, 0.2, 0.1);
  ASSERT_EQ(inspect_mesh(m).self_intersecting_pairs, 0);
  surface::EditMesh e(m, 1);
  // Cubes of a quarter: the triangles (unit right triangles) meet several each.
  surface::CrossingGuard guard(e, 0.25);
  surface::CrossingGuard unsized(e, 0.0);  // no cell given: cubes from the mesh's box
  const std::uint32_t corner = 1;          // (1, 0, 0), on the first cube's face towards the second
  std::vector<std::uint32_t> around;
  e.triangles_of(corner, around);
  const surface::EditMesh::P3 home = e.position(corner);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> dx(-0.3, 0.45), dyz(-0.2, 0.5);
  int crossing = 0, apart = 0;
  for (int trial = 0; trial < 300; ++trial) {
    e.move(corner, {home[0] + dx(rng), home[1] + dyz(rng), home[2] + dyz(rng)});
    const bool cgal = inspect_mesh(m).self_intersecting_pairs > 0;
    EXPECT_EQ(guard.crosses(around), cgal) << "trial " << trial;
    EXPECT_EQ(unsized.crosses(around), cgal) << "trial " << trial;
    (cgal ? crossing : apart) += 1;
  }
  EXPECT_GT(crossing, 30);  // both kinds of move were tried
  EXPECT_GT(apart, 30);
}

}  // namespace
}  // namespace brink
