// The sheet test (surface/sheets.hpp) on a volume's face sampled more densely than its inside: the face's
// particles outnumber the inside within 2 rho, and the inside lies beside the normal line, not on it.
// Such a particle is no sheet (the 98K bunny: one was, and its envelope made a bump).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "spatial/grid.hpp"
#include "surface/sheets.hpp"

namespace brink {
namespace {

constexpr double kRho = 1.0;

struct Layered {
  std::vector<Vec<3>> points;
  std::vector<std::uint8_t> is_boundary;
  void add(double x, double y, double z, bool boundary) {
    points.push_back({x + 10.0, y + 10.0, z + 10.0});
    is_boundary.push_back(boundary);
  }
};

// A flat layer of boundary particles (spacing 0.3 rho, 15 x 15, at z = 0) and, on `sides` sides of it
// (1: below, 2: both), a ring of 8 interior particles 1.2 rho off the plane and 1.2 rho off the centre's
// normal line: within 2 rho of the centre particle, none within rho.
Layered layer(int sides) {
  Layered l;
  for (int i = -7; i <= 7; ++i)
    for (int j = -7; j <= 7; ++j) l.add(0.3 * i, 0.3 * j, 0.0, true);
  for (int side = 0; side < sides; ++side)
    for (int k = 0; k < 8; ++k) {
      const double a = k * M_PI / 4.0;
      l.add(1.2 * std::cos(a), 1.2 * std::sin(a), side == 0 ? -1.2 : 1.2, false);
    }
  return l;
}

std::uint8_t centre_flag(const Layered& l) {
  SparseGrid<3> grid;
  grid.build(l.points, Vec<3>{}, kRho, 1);
  return surface::sheet_particles(grid, l.is_boundary, kRho, 1)[7 * 15 + 7];  // the particle at (0, 0, 0)
}

TEST(SheetClassification, FaceWithItsInsideBesideTheNormalIsNoSheet) {
  EXPECT_NE(centre_flag(layer(1)), surface::kSheet);
}

TEST(SheetClassification, LayerWithFluidOnBothSidesOrNoneIsASheet) {
  EXPECT_EQ(centre_flag(layer(0)), surface::kSheet);  // a film in the air
  EXPECT_EQ(centre_flag(layer(2)), surface::kSheet);  // a sheet through a volume
}

}  // namespace
}  // namespace brink
