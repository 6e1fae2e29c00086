// The exact test's neighbour lists against a brute-force search: every particle within 2 rho, nearest
// first, ties in slot order, twins once, in small blocks (read whole) and crowded ones (read through the
// bins).
#include "exact/neighbour_block.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <tuple>

#include "spatial/neighbour_cells.hpp"

namespace brink {
namespace {

template <int D>
struct Expected {
  double d2;
  std::uint32_t slot;
};

// Checks every particle's full list (start, then extend until it has all). Counts in `crowded` the
// cells whose blocks were crowded enough for the binned reading, so that callers can see both ran.
template <int D>
void expect_lists_match_brute_force(const std::vector<Vec<D>>& pts, double rho, int& crowded) {
  Vec<D> origin;
  origin.fill(0.0);
  for (const auto& p : pts)
    for (int k = 0; k < D; ++k) origin[k] = std::min(origin[k], p[k]);
  SparseGrid<D> grid;
  grid.build(pts, origin, 2.0 * rho);
  const auto offsets = neighbour_offsets<D>();
  const auto table = neighbour_table<D>(grid, offsets, 2);
  HalfCells<D> halves;
  halves.build(grid, 2, /*keep_slots=*/true);
  const double near2 = 4.0 * rho * rho;
  exact::NeighbourBlock<D> block;
  crowded = 0;
  for (std::size_t c = 0; c < grid.cell_count(); ++c) {
    const std::span<const std::int32_t> around(table.data() + c * offsets.size(), offsets.size());
    block.gather(grid, halves, static_cast<std::int32_t>(c), around, offsets);
    std::size_t gathered = 0;
    for (std::int32_t id : around)
      if (id >= 0) gathered += grid.cell_end(id) - grid.cell_begin(id);
    crowded += gathered + grid.cell_end(c) - grid.cell_begin(c) > 500;
    for (std::uint32_t s = grid.cell_begin(c); s < grid.cell_end(c); ++s) {
      const Vec<D>& p = grid.local_point(s);
      std::vector<Expected<D>> want;
      for (std::uint32_t t = 0; t < grid.point_count(); ++t) {
        double d2 = 0.0;
        for (int k = 0; k < D; ++k) d2 += (grid.local_point(t)[k] - p[k]) * (grid.local_point(t)[k] - p[k]);
        if (d2 > 0.0 && d2 <= near2) want.push_back({d2, t});
      }
      std::sort(want.begin(), want.end(),
                [](const auto& a, const auto& b) { return std::tie(a.d2, a.slot) < std::tie(b.d2, b.slot); });
      // Twins are listed once (one bisector): the first slot of each position.
      std::vector<Expected<D>> distinct;
      for (const auto& w : want)
        if (distinct.empty() || grid.local_point(distinct.back().slot) != grid.local_point(w.slot))
          distinct.push_back(w);
      want = std::move(distinct);
      block.start(p, near2);
      // The first part holds every candidate up to covered2(), and only those.
      const std::size_t first = block.size();
      for (std::size_t i = 0; i < first; ++i) ASSERT_LE(block[i].d2, block.covered2());
      ASSERT_TRUE(first == want.size() || want[first].d2 > block.covered2());
      while (block.extend()) {
      }
      ASSERT_EQ(block.size(), want.size()) << "slot " << s;
      for (std::size_t i = 0; i < want.size(); ++i) {
        ASSERT_EQ(block[i].d2, want[i].d2) << "slot " << s << ", entry " << i;
        for (int k = 0; k < D; ++k) {
          const double rel = grid.local_point(want[i].slot)[k] - p[k];
          ASSERT_EQ(block[i].rel[k], rel) << "slot " << s << ", entry " << i;
        }
      }
    }
  }
}

template <int D>
int crowded_cells_checked(const std::vector<Vec<D>>& pts, double rho) {
  int crowded = 0;
  expect_lists_match_brute_force<D>(pts, rho, crowded);
  return crowded;
}

template <int D>
std::vector<Vec<D>> uniform_box(std::size_t n, double edge, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, edge);
  std::vector<Vec<D>> pts(n);
  for (auto& p : pts)
    for (auto& x : p) x = u(rng);
  return pts;
}

// A lattice: every distance repeats, so the slot tie-break decides the order.
template <int D>
std::vector<Vec<D>> lattice(int per_axis, double offset) {
  std::vector<Vec<D>> pts;
  std::array<int, D> i{};
  while (true) {
    Vec<D> p;
    for (int k = 0; k < D; ++k) p[k] = offset + i[k];
    pts.push_back(p);
    int k = 0;
    while (k < D && i[k] == per_axis - 1) i[k++] = 0;
    if (k == D) break;
    ++i[k];
  }
  return pts;
}

TEST(NeighbourBlock, ListsMatchBruteForceIn3D) {
  // About 1, 8 and 27 particles per rho^3: blocks of ~60, ~1700 and ~5800 particles.
  EXPECT_EQ(crowded_cells_checked<3>(uniform_box<3>(1500, 10.0, 1), 1.0), 0);
  EXPECT_GT(crowded_cells_checked<3>(uniform_box<3>(3000, 5.0, 2), 1.0), 0);
  EXPECT_GT(crowded_cells_checked<3>(uniform_box<3>(3000, 1.0, 3), 0.1), 0);
}

TEST(NeighbourBlock, TwinsAreLeftOutAndNeighbourTwinsListedOnce) {
  // Every particle twice, plus one spot stacked 600 times: a twin is never its twin's neighbour, and
  // a neighbour's twins are listed once (issue 27 #10: k copies of each site grew as k^3).
  for (const double edge : {10.0, 4.0}) {
    auto pts = uniform_box<3>(1200, edge, 6);
    const auto copy = pts;
    pts.insert(pts.end(), copy.begin(), copy.end());
    pts.insert(pts.end(), 600, copy.front());
    EXPECT_GT(crowded_cells_checked<3>(pts, 1.0), 0);  // the stack alone crowds its blocks
  }
}

TEST(NeighbourBlock, ListsMatchBruteForceIn2D) {
  EXPECT_EQ(crowded_cells_checked<2>(uniform_box<2>(2000, 40.0, 4), 1.0), 0);
  EXPECT_GT(crowded_cells_checked<2>(uniform_box<2>(3000, 10.0, 5), 1.0), 0);
}

TEST(NeighbourBlock, LatticeTiesInSlotOrder) {
  // rho = 3 spacings: 6^3 * 27 = 5832 per full block, read through the bins.
  EXPECT_GT(crowded_cells_checked<3>(lattice<3>(14, 0.0), 3.0), 0);
  EXPECT_GT(crowded_cells_checked<2>(lattice<2>(40, 1e5), 4.0), 0);
  EXPECT_EQ(crowded_cells_checked<3>(lattice<3>(10, 0.5), 1.0), 0);
}

}  // namespace
}  // namespace brink
