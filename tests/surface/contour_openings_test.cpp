// Marching tetrahedra's count of the cubes it leaves out where the level runs into unsampled (NaN)
// grid (contour_unrefined's `openings`), against the mesh itself: zero exactly when the mesh is closed.
// And the band surface's answer to a frame whose particles lie farther apart than rho inside: an
// error naming rho, not an open mesh.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "brink/detect.hpp"
#include "brink/error.hpp"
#include "brink/surface.hpp"
#include "sampled_solids.hpp"
#include "surface/block_field.hpp"
#include "surface/marching_tetrahedra.hpp"

namespace brink {
namespace {

// The blocks of [-16, 16)^3 cells (blocks of 8), unsampled beyond them, filled with a ball of `radius`
// cells about the origin (negated so that the contour faces out).
SurfaceMesh ball(double radius, std::size_t& openings) {
  std::vector<CellCoord<3>> blocks;
  for (std::int64_t z = -2; z < 2; ++z)
    for (std::int64_t y = -2; y < 2; ++y)
      for (std::int64_t x = -2; x < 2; ++x) blocks.push_back({x, y, z});
  std::sort(blocks.begin(), blocks.end(), cell_before<3>);
  surface::BlockField field(Vec<3>{0.0, 0.0, 0.0}, 1.0, std::move(blocks),
                            std::numeric_limits<double>::quiet_NaN());
  field.fill(1, [&](const Vec<3>& p) { return radius - std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]); });
  return surface::contour_unrefined(field, 0.0, 1, nullptr, surface::kMostRecheckedTriangles, &openings);
}

TEST(ContourOpenings, CountedWhereTheLevelLeavesTheBlocks) {
  for (const double radius : {10.3, 14.6, 16.4, 20.7}) {
    SCOPED_TRACE(testing::Message() << "radius " << radius);
    std::size_t openings = 99;
    const SurfaceMesh mesh = ball(radius, openings);
    ASSERT_GT(mesh.triangle_count(), 0u);
    const MeshTopology t = inspect_mesh(mesh, {.self_intersections = false});
    // Within the blocks (the last cube row reads the blocks' own upper layer) the ball is closed;
    // past them its caps are cut off, each cut cube open.
    EXPECT_EQ(openings == 0, t.boundary_edges == 0)
        << openings << " openings, " << t.boundary_edges << " boundary edges";
    EXPECT_EQ(openings == 0, radius < 15.0);
  }
}

// Two lattice balls of radius 5 (spacing 1), 9.6 apart so that they overlap, at rho 0.6: most
// particles flagged, and the unflagged ones too far apart for the signs beyond the band to close.
TEST(ContourOpenings, RhoBelowTheSpacingIsAnErrorNotAnOpenMesh) {
  test::Solid s;
  for (const double shift : {0.0, 9.6})
    for (int z = 0; z <= 10; ++z)
      for (int y = 0; y <= 10; ++y)
        for (int x = 0; x <= 10; ++x)
          if ((x - 5) * (x - 5) + (y - 5) * (y - 5) + (z - 5) * (z - 5) < 25) s.add(x + shift, y, z, false);
  s.is_boundary = detect_boundary(s.coordinates, 3, {.rho = 0.6}).is_boundary;
  try {
    test::solid_surface(s, {.rho = 0.6});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("would be open"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("rho = 0.6"), std::string::npos) << e.what();
  }
  // At rho 1.5 the same particles make a closed mesh.
  s.is_boundary = detect_boundary(s.coordinates, 3, {.rho = 1.5}).is_boundary;
  const MeshTopology t = inspect_mesh(test::solid_surface(s, {.rho = 1.5}), {.self_intersections = false});
  EXPECT_TRUE(t.closed() && t.manifold());
}

}  // namespace
}  // namespace brink
