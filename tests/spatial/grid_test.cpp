#include "spatial/grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <set>

#include "spatial/grid_build.hpp"

namespace brink {
namespace {

TEST(SparseGrid, StoresOnlyFullCells) {
  // Two droplets 1e6 cell edges apart: a dense grid would need 1e12 cells, the sparse one needs 2.
  const std::vector<Vec<3>> pts{{0.0, 0.0, 0.0}, {0.001, 0.0, 0.0}, {2000.0, 2000.0, 2000.0}};
  SparseGrid<3> grid;
  grid.build(pts, Vec<3>{-1.0, -1.0, -1.0}, 0.002);
  EXPECT_EQ(grid.cell_count(), 2u);
  EXPECT_EQ(grid.point_count(), 3u);
}

TEST(SparseGrid, NeighbourQueryMatchesBruteForce) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 10.0);
  std::vector<Vec<2>> pts(3000);
  for (auto& p : pts) p = {u(rng), u(rng)};
  SparseGrid<2> grid;
  const Vec<2> origin{-0.5, -0.5};
  grid.build(pts, origin, 0.7);
  for (int q = 0; q < 200; ++q) {
    const Vec<2> c{u(rng), u(rng)};
    const double r = 0.1 + 0.01 * q;
    std::set<std::uint32_t> expected, found;
    for (std::uint32_t i = 0; i < pts.size(); ++i)
      if (squared_distance<2>(pts[i], c) <= r * r) expected.insert(i);
    grid.for_each_within(c - origin, r, [&](std::uint32_t s, double d2) {
      EXPECT_NEAR(d2, squared_distance<2>(pts[grid.input_index(s)], c), 1e-9);
      found.insert(grid.input_index(s));
    });
    EXPECT_EQ(found, expected) << "query " << q;
  }
}

TEST(SparseGrid, NeighbourQueryKeepsParticlesOnTheSphereAndOnCellFaces) {
  // An integer lattice with cell edge 2 and integer radii: many particles lie exactly on the query
  // sphere and on cell faces, where the skipped corner cells of the box start.
  std::vector<Vec<3>> pts;
  for (int i = -6; i <= 6; ++i)
    for (int j = -6; j <= 6; ++j)
      for (int k = -6; k <= 6; ++k) pts.push_back({1e5 + i, 1e5 + j, 1e5 + k});
  SparseGrid<3> grid;
  const Vec<3> origin{1e5 - 7.0, 1e5 - 7.0, 1e5 - 7.0};
  grid.build(pts, origin, 2.0);
  for (const double r : {1.0, 2.0, 3.0, 4.0, 5.0})
    for (const Vec<3> c :
         {Vec<3>{1e5, 1e5, 1e5}, Vec<3>{1e5 + 1, 1e5, 1e5 - 1}, Vec<3>{1e5 + 0.5, 1e5 + 1, 1e5}}) {
      std::size_t expected = 0, found = 0;
      for (const auto& p : pts) expected += squared_distance<3>(p - origin, c - origin) <= r * r;
      grid.for_each_within(c - origin, r, [&](std::uint32_t, double) { ++found; });
      EXPECT_EQ(found, expected) << "radius " << r;
    }
}

// Points on a sphere's surface and a far droplet: the cells fill a small part of their box, so the
// grid's table is hashed and its queries walk rows of cells.
std::vector<Vec<3>> shell_points(std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  std::vector<Vec<3>> pts;
  for (int i = 0; i < 4000; ++i) {
    Vec<3> d{g(rng), g(rng), g(rng)};
    const double r = std::sqrt(squared_norm<3>(d));
    pts.push_back((5.0 + u(rng)) / r * d + Vec<3>{10.0, 10.0, 10.0});
  }
  for (int i = 0; i < 50; ++i) pts.push_back({40.0 + u(rng), 40.0 + u(rng), 10.0 + u(rng)});
  return pts;
}

TEST(SparseGrid, RowWalksOfAHashedTableMatchBruteForceInSlotOrder) {
  const std::vector<Vec<3>> pts = shell_points(11);
  SparseGrid<3> grid;
  grid.build(pts, Vec<3>{}, 0.4);
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(3.0, 17.0), radius(0.05, 2.5);
  for (int q = 0; q < 300; ++q) {
    // Centres near the shell (most rows of the box hold no cell) and anywhere in its box.
    const Vec<3> c = q % 2 ? Vec<3>{u(rng), u(rng), u(rng)} : pts[(q * 37) % pts.size()];
    const double r = radius(rng);
    std::vector<std::uint32_t> expected, found;
    for (std::uint32_t s = 0; s < grid.point_count(); ++s)
      if (squared_distance<3>(grid.local_point(s), c) <= r * r) expected.push_back(s);
    grid.for_each_within(c, r, [&](std::uint32_t s, double d2) {
      EXPECT_EQ(d2, squared_distance<3>(grid.local_point(s), c));
      found.push_back(s);
    });
    EXPECT_EQ(found, expected) << "query " << q;  // the same particles, in slot order
  }
}

TEST(SparseGrid, RowWalksOfAHashedTableMatchBruteForceIn2D) {
  // A ring and a far droplet: rows are single cells of axis 1, looked up in a one-axis table.
  std::mt19937 rng(16);
  std::uniform_real_distribution<double> angle(0.0, 6.283185307179586), u(-0.05, 0.05);
  std::vector<Vec<2>> pts;
  for (int i = 0; i < 3000; ++i) {
    const double a = angle(rng), r = 6.0 + u(rng);
    pts.push_back({10.0 + r * std::cos(a), 10.0 + r * std::sin(a)});
  }
  pts.push_back({300.0, 10.0});
  SparseGrid<2> grid;
  grid.build(pts, Vec<2>{}, 0.3);
  std::uniform_real_distribution<double> c(3.0, 17.0), radius(0.05, 2.0);
  for (int q = 0; q < 300; ++q) {
    const Vec<2> x{c(rng), c(rng)};
    const double r = radius(rng);
    std::vector<std::uint32_t> expected, found;
    for (std::uint32_t s = 0; s < grid.point_count(); ++s)
      if (squared_distance<2>(grid.local_point(s), x) <= r * r) expected.push_back(s);
    grid.for_each_within(x, r, [&](std::uint32_t s, double) { found.push_back(s); });
    EXPECT_EQ(found, expected) << "query " << q;
  }
}

TEST(SparseGrid, BoxQueryVisitsTheCellsNearTheBoxInSlotOrder) {
  for (const bool hashed : {true, false}) {
    std::vector<Vec<3>> pts = shell_points(13);
    if (!hashed) {  // a filled ball: an array table
      std::mt19937 rng(14);
      std::uniform_real_distribution<double> u(5.0, 15.0);
      pts.assign(6000, Vec<3>{});
      for (auto& p : pts) p = {u(rng), u(rng), u(rng)};
    }
    SparseGrid<3> grid;
    grid.build(pts, Vec<3>{}, 0.4);
    std::mt19937 rng(15);
    std::uniform_real_distribution<double> u(4.0, 16.0), side(0.0, 3.0), radius(0.0, 1.5);
    for (int q = 0; q < 200; ++q) {
      const Vec<3> lo{u(rng), u(rng), u(rng)};
      const Vec<3> hi = lo + Vec<3>{side(rng), side(rng), side(rng)};
      const double r = radius(rng);
      std::vector<std::uint32_t> found;
      grid.for_each_near_box(lo, hi, r, [&](std::uint32_t s) { found.push_back(s); });
      EXPECT_TRUE(std::is_sorted(found.begin(), found.end()));
      EXPECT_EQ(std::adjacent_find(found.begin(), found.end()), found.end()) << "a particle twice";
      std::size_t within = 0, beyond = 0;  // every particle within r of the box is visited
      for (std::uint32_t s = 0; s < grid.point_count(); ++s) {
        double gap2 = 0.0;
        for (int k = 0; k < 3; ++k) {
          const double g = std::max({lo[k] - grid.local_point(s)[k], grid.local_point(s)[k] - hi[k], 0.0});
          gap2 += g * g;
        }
        const bool visited = std::binary_search(found.begin(), found.end(), s);
        if (gap2 <= r * r) {
          ++within;
          EXPECT_TRUE(visited) << "query " << q << " slot " << s;
        } else {
          beyond += visited;
          // Those beyond lie in cells that reach within r of the box: no farther than a cell diagonal.
          if (visited) {
            EXPECT_LE(std::sqrt(gap2), r + 0.4 * std::sqrt(3.0) + 1e-9);
          }
        }
      }
      EXPECT_EQ(found.size(), within + beyond);
    }
  }
}

// A filled ball (an array table: one run a row of cells) or the shell (hashed): for_each_within and
// the runs of for_each_run_within give the particles within the radius in slot order, as brute force.
TEST(SparseGrid, RunsWithinHoldEveryParticleWithinInSlotOrder) {
  for (const bool hashed : {true, false}) {
    std::vector<Vec<3>> pts = shell_points(17);
    if (!hashed) {
      std::mt19937 rng(18);
      std::uniform_real_distribution<double> u(5.0, 15.0);
      pts.assign(6000, Vec<3>{});
      for (auto& p : pts) p = {u(rng), u(rng), u(rng)};
    }
    SparseGrid<3> grid;
    grid.build(pts, Vec<3>{}, 0.4);
    std::mt19937 rng(19);
    std::uniform_real_distribution<double> u(3.0, 17.0), radius(0.05, 2.5);
    for (int q = 0; q < 300; ++q) {
      // Centres on particles (a ball's rows start and end on full cells) and anywhere in the box;
      // a few radii on the cells' faces.
      const Vec<3> c = q % 2 ? Vec<3>{u(rng), u(rng), u(rng)} : pts[(q * 37) % pts.size()];
      const double r = q % 10 == 0 ? 0.4 * (1 + q % 4) : radius(rng);
      std::vector<std::uint32_t> expected, within, from_runs;
      for (std::uint32_t s = 0; s < grid.point_count(); ++s)
        if (squared_distance<3>(grid.local_point(s), c) <= r * r) expected.push_back(s);
      grid.for_each_within(c, r, [&](std::uint32_t s, double) { within.push_back(s); });
      std::uint32_t previous_end = 0;
      grid.for_each_run_within(c, r, [&](std::uint32_t first, std::uint32_t end) {
        EXPECT_LT(first, end) << "an empty run";
        EXPECT_LE(previous_end, first) << "runs out of slot order or overlapping";
        previous_end = end;
        for (std::uint32_t s = first; s < end; ++s)
          if (squared_distance<3>(grid.local_point(s), c) <= r * r) from_runs.push_back(s);
      });
      EXPECT_EQ(within, expected) << (hashed ? "hashed" : "array") << " query " << q;
      EXPECT_EQ(from_runs, expected) << (hashed ? "hashed" : "array") << " query " << q;
    }
  }
}

TEST(SparseGrid, ThreadCountDoesNotChangeTheGrid) {
  // Enough points for the split sort, with duplicates whose order must not depend on the split.
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(0.0, 40.0);
  std::vector<Vec<3>> pts(150000);
  for (auto& p : pts) p = {u(rng), u(rng), u(rng)};
  for (std::size_t i = 0; i < 5000; ++i) pts[pts.size() - 1 - i] = pts[i * 7];
  SparseGrid<3> one, many;
  one.build(pts, Vec<3>{}, 1.5, 1);
  for (const int threads : {2, 3, 4}) {
    many.build(pts, Vec<3>{}, 1.5, threads);
    ASSERT_EQ(many.cell_count(), one.cell_count());
    for (std::size_t c = 0; c < one.cell_count(); ++c) {
      ASSERT_EQ(many.cell(c), one.cell(c));
      ASSERT_EQ(many.cell_begin(c), one.cell_begin(c));
    }
    for (std::uint32_t s = 0; s < one.point_count(); ++s) ASSERT_EQ(many.input_index(s), one.input_index(s));
  }
}

TEST(SparseGrid, SlotsAreSortedByCellAndKeepEveryParticle) {
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  std::vector<Vec<3>> pts(500);
  for (auto& p : pts) p = {u(rng), u(rng), u(rng)};
  pts.push_back(pts[17]);  // a duplicate lands next to its twin
  SparseGrid<3> grid;
  grid.build(pts, Vec<3>{-4.0, -4.0, -4.0}, 1.0);
  std::set<std::uint32_t> indices;
  for (std::size_t c = 0; c < grid.cell_count(); ++c)
    for (std::uint32_t s = grid.cell_begin(c); s < grid.cell_end(c); ++s) {
      EXPECT_EQ(grid.cell_of_local(grid.local_point(s)), grid.cell(c));
      indices.insert(grid.input_index(s));
    }
  EXPECT_EQ(indices.size(), pts.size());
  bool twins_adjacent = false;
  for (std::uint32_t s = 1; s < grid.point_count(); ++s)
    twins_adjacent |= grid.local_point(s) == grid.local_point(s - 1);
  EXPECT_TRUE(twins_adjacent);
}

// The slot order by its definition: cells in cell_before() order, inside a cell by position, then by
// input index. Brute force over the cells that floor() gives.
std::vector<std::uint32_t> expected_slot_order(const std::vector<Vec<3>>& pts, const Vec<3>& origin,
                                               double edge) {
  const auto cell = [&](std::uint32_t i) {
    CellCoord<3> c;
    for (int k = 0; k < 3; ++k) c[k] = static_cast<std::int64_t>(std::floor((pts[i][k] - origin[k]) / edge));
    return c;
  };
  std::vector<std::uint32_t> order(pts.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    const auto ca = cell(a), cb = cell(b);
    if (ca != cb) return cell_before<3>(ca, cb);
    return pts[a] != pts[b] ? pts[a] < pts[b] : a < b;
  });
  return order;
}

std::vector<std::uint32_t> slot_order(const SparseGrid<3>& grid) {
  std::vector<std::uint32_t> order(grid.point_count());
  for (std::uint32_t s = 0; s < order.size(); ++s) order[s] = grid.input_index(s);
  return order;
}

TEST(SparseGrid, SlotOrderIsCellThenPositionThenIndex) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  std::vector<Vec<3>> pts(20000);
  for (auto& p : pts) p = {u(rng), u(rng), u(rng)};
  for (std::size_t i = 0; i < 500; ++i) pts[pts.size() - 1 - i] = pts[i * 11];  // twins
  SparseGrid<3> grid;
  grid.build(pts, Vec<3>{-6.0, -6.0, -6.0}, 0.8, 2);
  EXPECT_EQ(slot_order(grid), expected_slot_order(pts, Vec<3>{-6.0, -6.0, -6.0}, 0.8));
  // Cells 2^40 edges apart on every axis: the packed keys would need 123 bits, so the grid sorts the
  // cells themselves.
  std::vector<Vec<3>> far;
  for (int i = 0; i < 3000; ++i) {
    const double spread = (i % 3) * 0x1p40;
    far.push_back({spread + u(rng), -spread + u(rng), spread + u(rng)});
  }
  far.push_back(far[5]);
  grid.build(far, Vec<3>{-0x1p41, -0x1p41, -0x1p41}, 1.0, 2);
  EXPECT_EQ(slot_order(grid), expected_slot_order(far, Vec<3>{-0x1p41, -0x1p41, -0x1p41}, 1.0));
}

TEST(SparseGrid, EveryInputFormBuildsTheSameGrid) {
  // Points as an array, as interleaved coordinates read in place, and computed on the fly (here
  // halved, exactly, from doubled copies) must give the same cells, slots and local positions.
  std::mt19937 rng(10);
  std::uniform_real_distribution<double> u(0.0, 30.0);
  std::vector<Vec<3>> pts(40000);
  for (auto& p : pts) p = {u(rng), u(rng), u(rng)};
  for (std::size_t i = 0; i < 1000; ++i) pts[pts.size() - 1 - i] = pts[i * 3];
  std::vector<double> interleaved, doubled;
  for (const auto& p : pts)
    for (const double x : p) interleaved.push_back(x), doubled.push_back(2.0 * x);
  const Vec<3> origin{-1.0, -2.0, -0.5};
  SparseGrid<3> from_array, in_place, computed;
  from_array.build(pts, origin, 1.3, 2);
  in_place.build(std::span<const double>(interleaved), origin, 1.3, 2);
  computed.build_with(
      [&](std::size_t i) {
        return Vec<3>{0.5 * doubled[3 * i], 0.5 * doubled[3 * i + 1], 0.5 * doubled[3 * i + 2]};
      },
      pts.size(), origin, 1.3, 2);
  for (const SparseGrid<3>* grid : {&in_place, &computed}) {
    ASSERT_EQ(grid->cell_count(), from_array.cell_count());
    for (std::size_t c = 0; c < from_array.cell_count(); ++c) {
      ASSERT_EQ(grid->cell(c), from_array.cell(c));
      ASSERT_EQ(grid->cell_begin(c), from_array.cell_begin(c));
    }
    for (std::uint32_t s = 0; s < from_array.point_count(); ++s) {
      ASSERT_EQ(grid->input_index(s), from_array.input_index(s));
      ASSERT_EQ(grid->local_point(s), from_array.local_point(s));
    }
  }
}

// The table is an array over the cells' box when they fill it, a hash otherwise: both must answer
// like a plain map, also for cells outside the box and for negative coordinates.
template <int D>
void expect_table_matches_map(const std::vector<CellCoord<D>>& cells, std::int64_t reach) {
  CellTable<D> table;
  table.build(cells);
  std::map<CellCoord<D>, std::int32_t> expected;
  for (std::size_t i = 0; i < cells.size(); ++i) expected[cells[i]] = static_cast<std::int32_t>(i);
  for (const auto& [cell, index] : expected) EXPECT_EQ(table.find(cell), index);
  std::mt19937 rng(static_cast<unsigned>(cells.size()));
  std::uniform_int_distribution<std::int64_t> u(-reach, reach);
  for (int q = 0; q < 20000; ++q) {
    CellCoord<D> c;
    for (auto& v : c) v = u(rng);
    const auto it = expected.find(c);
    EXPECT_EQ(table.find(c), it == expected.end() ? -1 : it->second);
  }
}

TEST(CellTable, ArrayAndHashAnswerLikeAMap) {
  std::vector<CellCoord<3>> compact, scattered;
  for (std::int64_t i = -4; i < 5; ++i)
    for (std::int64_t j = -3; j < 4; ++j)
      for (std::int64_t k = 0; k < 6; ++k)
        if ((i + j + k) % 5 != 0) compact.push_back({i, j, k});  // fills most of its box: array
  std::mt19937 rng(9);
  std::uniform_int_distribution<std::int64_t> far(-1000000, 1000000);
  for (int n = 0; n < 300; ++n) scattered.push_back({far(rng) % 7, far(rng), far(rng)});  // hash
  std::sort(scattered.begin(), scattered.end());
  scattered.erase(std::unique(scattered.begin(), scattered.end()), scattered.end());
  expect_table_matches_map<3>(compact, 8);
  expect_table_matches_map<3>(scattered, 8);
  for (std::size_t i = 0; i < scattered.size(); i += 10) {
    CellTable<3> table;
    table.build(scattered);
    EXPECT_EQ(table.find(scattered[i]), static_cast<std::int32_t>(i));
  }
  std::vector<CellCoord<2>> line;
  for (std::int64_t i = -50; i < 50; ++i) line.push_back({i, 3});
  expect_table_matches_map<2>(line, 60);
  expect_table_matches_map<2>({}, 3);
}

}  // namespace
}  // namespace brink
