#include "hpr/viewpoints.hpp"

#include <gtest/gtest.h>

#include "spatial/neighbour_cells.hpp"
#include "support/shapes.hpp"

namespace brink {
namespace {

template <int D>
struct Placed {
  SparseGrid<D> grid;
  std::vector<std::uint8_t> duplicate;
  ViewpointSet<D> viewpoints;
};

// True when some particle lies strictly closer than `radius` to the local position `x`.
template <int D>
bool any_closer_than(const SparseGrid<D>& grid, const Vec<D>& x, double radius) {
  bool found = false;
  grid.for_each_within(x, radius, [&](std::uint32_t, double d2) { found |= d2 < radius * radius; });
  return found;
}

template <int D>
Placed<D> place(const std::vector<double>& coords, double rho, bool cavities = true) {
  Placed<D> r;
  std::vector<Vec<D>> pts(coords.size() / D);
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (int k = 0; k < D; ++k) pts[i][k] = coords[i * D + k];
  Vec<D> origin;
  origin.fill(-1000.0 * rho);
  r.grid.build(pts, origin, 2.0 * rho);
  r.duplicate.assign(pts.size(), 0);
  for (std::size_t s = 1; s < pts.size(); ++s)
    r.duplicate[s] = r.grid.local_point(s) == r.grid.local_point(s - 1);
  DetectOptions options;
  options.rho = rho;
  options.cavity_viewpoints = cavities;
  place_viewpoints<D>(r.grid, r.duplicate, options, 2, r.viewpoints);
  return r;
}

TEST(Viewpoints, SingleParticleIsSurroundedByEmptyCellViewpoints) {
  const auto p2 = place<2>({0.3, 0.4}, 1.0);
  EXPECT_EQ(p2.viewpoints.empty_cell_count, 8u);
  EXPECT_EQ(p2.viewpoints.cavity_count, 0u);
  const auto p3 = place<3>({0.3, 0.4, 0.5}, 1.0);
  EXPECT_EQ(p3.viewpoints.empty_cell_count, 26u);
}

TEST(Viewpoints, EmptyCellViewpointsSitAtCentresOfEmptyCellsNextToFullOnes) {
  const auto coords = test::lattice_disk(6.0, 0.5, 0.2);
  const auto p = place<2>(coords, 0.5);
  ASSERT_GT(p.viewpoints.empty_cell_count, 0u);
  const auto offsets = neighbour_offsets<2>();
  EXPECT_EQ(offsets.size(), 8u);
  for (std::size_t v = 0; v < p.viewpoints.empty_cell_count; ++v) {
    const Vec<2>& x = p.viewpoints.local_positions[v];
    const CellCoord<2> cell = p.grid.cell_of_local(x);
    EXPECT_EQ(p.grid.centre_of(cell), x);
    EXPECT_LT(p.grid.find(cell), 0) << "viewpoint in a full cell";
    bool next_to_full = false;
    for (const auto& o : offsets) next_to_full |= p.grid.find({cell[0] + o[0], cell[1] + o[1]}) >= 0;
    EXPECT_TRUE(next_to_full);
    EXPECT_FALSE(any_closer_than<2>(p.grid, x, 0.5))
        << "an empty cell centre is at least rho from any particle";
  }
}

TEST(Viewpoints, RegularLatticeGivesNoCavityViewpointAndNoNaN) {
  // delta_i is zero (up to rounding) everywhere inside a lattice: the authors' script divides by it.
  const auto p = place<3>(test::lattice_ball(8.0, 1.0), 1.0);
  EXPECT_EQ(p.viewpoints.cavity_count, 0u);
  for (const auto& x : p.viewpoints.local_positions)
    for (double c : x) EXPECT_TRUE(std::isfinite(c));
}

TEST(Viewpoints, SphericalHoleGetsCavityViewpointsInsideIt) {
  const double rho = 1.0, hole = 3.5 * rho;
  const auto coords = test::lattice_ball(12.0, 1.0, 0.15, hole);
  const auto p = place<3>(coords, rho);
  ASSERT_GT(p.viewpoints.cavity_count, 0u);
  Vec<3> origin;
  origin.fill(-1000.0 * rho);
  for (std::size_t v = p.viewpoints.empty_cell_count; v < p.viewpoints.local_positions.size(); ++v) {
    const Vec<3>& x = p.viewpoints.local_positions[v];
    EXPECT_EQ(p.viewpoints.kinds[v], ViewpointKind::cavity);
    EXPECT_FALSE(any_closer_than<3>(p.grid, x, 0.95 * rho));
    EXPECT_LT(std::sqrt(squared_norm<3>(x + origin)), hole) << "cavity viewpoint outside the hole";
  }
  EXPECT_EQ(place<3>(coords, rho, false).viewpoints.cavity_count, 0u);
}

// Eq. 3 by brute force over all particles: the cavity viewpoints, in slot order.
template <int D>
std::vector<Vec<D>> cavity_viewpoints_by_brute_force(const Placed<D>& p, double rho) {
  std::vector<Vec<D>> out;
  const auto offsets = neighbour_offsets<D>();
  const auto& g = p.grid;
  for (std::size_t c = 0; c < g.cell_count(); ++c) {
    bool surrounded = true;
    for (const auto& o : offsets) {
      CellCoord<D> n;
      for (int k = 0; k < D; ++k) n[k] = g.cell(c)[k] + o[k];
      surrounded &= g.find(n) >= 0;
    }
    if (!surrounded) continue;
    for (std::uint32_t s = g.cell_begin(c); s < g.cell_end(c); ++s) {
      if (p.duplicate[s]) continue;
      const Vec<D>& x = g.local_point(s);
      Vec<D> sum{};
      double count = 0.0;
      for (std::uint32_t t = 0; t < g.point_count(); ++t)
        if (squared_distance<D>(g.local_point(t), x) <= 4.0 * rho * rho) {
          sum = sum + (g.local_point(t) - x);
          count += 1.0;
        }
      const Vec<D> delta = (-1.0 / count) * sum;
      const double length = std::sqrt(squared_norm<D>(delta));
      if (!(length > cavity_delta_tolerance * rho)) continue;
      const Vec<D> v = x + (rho / length) * delta;
      bool clear = true;
      for (std::uint32_t t = 0; t < g.point_count() && clear; ++t)
        clear = squared_distance<D>(g.local_point(t), v) >= 0.95 * rho * 0.95 * rho;
      if (clear) out.push_back(v);
    }
  }
  return out;
}

// `free_cells`, where given, receives the cells the cover proved free of cavity viewpoints.
template <int D>
void expect_cavities_match_brute_force(const std::vector<double>& coords, double rho,
                                       std::size_t* free_cells = nullptr) {
  const auto p = place<D>(coords, rho);
  if (free_cells) *free_cells = p.viewpoints.cavity_free_cell_count;
  const auto expected = cavity_viewpoints_by_brute_force<D>(p, rho);
  ASSERT_GT(expected.size(), 0u) << "the case must have cavities";
  ASSERT_EQ(p.viewpoints.cavity_count, expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i)
    for (int k = 0; k < D; ++k)
      EXPECT_NEAR(p.viewpoints.local_positions[p.viewpoints.empty_cell_count + i][k], expected[i][k],
                  1e-9 * rho);
}

TEST(Viewpoints, CavityViewpointsMatchABruteForceEq3) {
  // Jittered balls with a hole: many cavity viewpoints, and many near misses of the clearance.
  expect_cavities_match_brute_force<3>(test::lattice_ball(9.0, 1.0, 0.3, 3.2), 1.0);
  expect_cavities_match_brute_force<3>(test::lattice_ball(9.0, 1.0, 0.45, 2.6), 1.1);
  const auto holed_disk = [](double jitter, double hole) {
    std::vector<double> kept;
    const auto all = test::lattice_disk(20.0, 1.0, jitter);
    for (std::size_t i = 0; i + 1 < all.size(); i += 2)
      if (std::hypot(all[i] - 3.0, all[i + 1]) >= hole) kept.insert(kept.end(), {all[i], all[i + 1]});
    return kept;
  };
  expect_cavities_match_brute_force<2>(holed_disk(0.3, 4.0), 1.0);
  expect_cavities_match_brute_force<2>(holed_disk(0.45, 2.5), 0.9);
}

TEST(Viewpoints, CellsProvenFreeOfCavitiesLeaveEq3Unchanged) {
  // Dense particles (a spacing of rho / 2: 64 a cell in 3D, as the Enright frames): most cells are
  // proven free without their neighbour means (cavity_cover.hpp), and the viewpoints round a hole,
  // and the near misses, are still Eq. 3's.
  const auto ball = test::lattice_ball(8.0, 0.5, 0.3, 2.6);
  std::size_t free = 0;
  expect_cavities_match_brute_force<3>(ball, 1.0, &free);
  EXPECT_GT(free, 10u);
  // With a second hole, small enough to give near misses only.
  std::vector<double> two_holes;
  for (std::size_t i = 0; i + 2 < ball.size(); i += 3)
    if (std::hypot(ball[i] + 5.0, ball[i + 1], ball[i + 2]) >= 1.5)
      two_holes.insert(two_holes.end(), {ball[i], ball[i + 1], ball[i + 2]});
  expect_cavities_match_brute_force<3>(two_holes, 1.0, &free);
  EXPECT_GT(free, 0u);
  std::vector<double> disk;
  const auto all = test::lattice_disk(24.0, 0.45, 0.3);
  for (std::size_t i = 0; i + 1 < all.size(); i += 2)
    if (std::hypot(all[i] - 5.0, all[i + 1]) >= 4.0) disk.insert(disk.end(), {all[i], all[i + 1]});
  expect_cavities_match_brute_force<2>(disk, 1.0, &free);
  EXPECT_GT(free, 20u);
  // Sparse particles (a spacing of rho: 8 a cell) are not tried: the nodes would not be covered.
  EXPECT_EQ(place<3>(test::lattice_ball(9.0, 1.0, 0.3, 3.2), 1.0).viewpoints.cavity_free_cell_count, 0u);
}

}  // namespace
}  // namespace brink
