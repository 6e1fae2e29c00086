// The band's block grid in 2D and 3D (one template): the coarse-to-fine skip against filling every
// vertex, and lookups against the blocks' own arrays.
#include "band/block_grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace brink::band {
namespace {

// The distance to a sphere (a circle in 2D) of radius 2 around (3, 3, 3); blocks of the vertices
// within 1 of it, at spacing `cell`, in the order the grid asks.
template <int D, int Edge>
BlockGrid<D, Edge> sphere_band(double cell) {
  std::vector<CellCoord<D>> blocks;
  const auto reach = static_cast<std::int64_t>(std::ceil(6.0 / (cell * Edge)));
  CellCoord<D> lo{}, hi, c{};
  hi.fill(reach);
  do {
    Vec<D> centre;
    for (int k = 0; k < D; ++k) centre[k] = (static_cast<double>(c[k]) + 0.5) * Edge * cell;
    double r2 = 0.0;
    for (int k = 0; k < D; ++k) r2 += (centre[k] - 3.0) * (centre[k] - 3.0);
    const double half_diagonal = 0.5 * Edge * cell * std::sqrt(static_cast<double>(D));
    if (std::abs(std::sqrt(r2) - 2.0) <= 1.0 + half_diagonal) blocks.push_back(c);
  } while (next_cell<D>(c, lo, hi));
  std::sort(blocks.begin(), blocks.end(), cell_before<D>);
  return BlockGrid<D, Edge>(Vec<D>{}, cell, std::move(blocks), std::numeric_limits<double>::quiet_NaN());
}

template <int D>
double sphere(const Vec<D>& x) {
  double r2 = 0.0;
  for (int k = 0; k < D; ++k) r2 += (x[k] - 3.0) * (x[k] - 3.0);
  return std::sqrt(r2) - 2.0;
}

template <class Grid>
class BlockGridTest : public ::testing::Test {};
using Grids = ::testing::Types<BlockGrid<2, 16>, BlockGrid<3, 8>>;
TYPED_TEST_SUITE(BlockGridTest, Grids);

// Every vertex of every grid edge that the zero level crosses keeps its computed value, every vertex
// keeps its sign, and fewer values are computed than there are vertices.
TYPED_TEST(BlockGridTest, SkippedCellsKeepEveryCrossing) {
  constexpr int D = TypeParam::dim;
  using Grid = TypeParam;
  Grid full = sphere_band<D, Grid::edge>(0.05), skipped = sphere_band<D, Grid::edge>(0.05);
  ASSERT_GT(full.block_count(), 0u);
  full.fill(2, sphere<D>);
  const std::size_t computed = skipped.fill_blocks(
      2, [](const Vec<D>&, const Vec<D>&) { return sphere<D>; }, 1.0);
  const std::size_t vertices = full.block_count() * Grid::per_block;
  EXPECT_LT(computed, vertices / 2);
  std::size_t crossings = 0;
  for (std::size_t b = 0; b < full.block_count(); ++b) {
    CellCoord<D> first;
    for (int k = 0; k < D; ++k) first[k] = Grid::edge * full.block(b)[k];
    for (int i = 0; i < Grid::per_block; ++i) {
      CellCoord<D> v = first;
      for (int k = 0, r = i; k < D; ++k, r /= Grid::edge) v[k] += r % Grid::edge;
      const double a = full.value_at(v), s = skipped.value_at(v);
      ASSERT_EQ(a < 0.0, s < 0.0);
      for (int k = 0; k < D; ++k) {
        CellCoord<D> w = v;
        ++w[k];
        const double aw = full.value_at(w);
        if (std::isnan(aw) || (a < 0.0) == (aw < 0.0)) continue;
        ++crossings;
        ASSERT_EQ(s, a);
        ASSERT_EQ(skipped.value_at(w), aw);
      }
    }
  }
  EXPECT_GT(crossings, 100u);
}

// A grid made Unfilled holds, once fill_blocks is done, the values of one filled with `outside`
// first, to the bit, with and without the coarse skip: the fill writes every vertex. Its memory is
// dirtied first (a freed grid's values), so a vertex left unwritten would show.
TYPED_TEST(BlockGridTest, UnfilledGridGetsEveryValueFromTheFill) {
  constexpr int D = TypeParam::dim;
  using Grid = TypeParam;
  for (const double lipschitz : {0.0, 1.0}) {
    const Grid reference = sphere_band<D, Grid::edge>(0.05);
    std::vector<CellCoord<D>> blocks;
    for (std::size_t b = 0; b < reference.block_count(); ++b) blocks.push_back(reference.block(b));
    Grid filled(Vec<D>{}, 0.05, blocks, std::numeric_limits<double>::quiet_NaN());
    { Grid dirty(Vec<D>{}, 0.05, blocks, 123.0); }  // freed: its memory may come back below
    Grid unfilled(Vec<D>{}, 0.05, blocks, std::numeric_limits<double>::quiet_NaN(),
                  typename Grid::Unfilled{});
    const auto make = [](const Vec<D>&, const Vec<D>&) { return sphere<D>; };
    EXPECT_EQ(filled.fill_blocks(2, make, lipschitz), unfilled.fill_blocks(3, make, lipschitz));
    for (std::size_t b = 0; b < filled.block_count(); ++b)
      for (int i = 0; i < Grid::per_block; ++i) {
        const double a = filled.values(b)[i], u = unfilled.values(b)[i];
        ASSERT_TRUE(a == u || (std::isnan(a) && std::isnan(u))) << "block " << b << " vertex " << i;
      }
  }
}

// value_at reads the block's array (axis 0 fastest) and gives outside() beyond the blocks.
TYPED_TEST(BlockGridTest, ValueAtReadsTheBlocks) {
  constexpr int D = TypeParam::dim;
  using Grid = TypeParam;
  std::vector<CellCoord<D>> blocks(1);
  blocks[0].fill(-1);
  Grid grid(Vec<D>{}, 0.5, blocks, -7.0);
  // The value of a vertex: its coordinates as digits, so that any mix-up of the axes shows.
  grid.fill(1, [](const Vec<D>& x) {
    double v = 0.0;
    for (int k = D - 1; k >= 0; --k) v = 100.0 * v + 2.0 * x[k];
    return v;
  });
  CellCoord<D> v;
  v.fill(-Grid::edge);
  v[0] = -1;  // the block's last vertex on axis 0, its first on the others
  double expected = 0.0;
  for (int k = D - 1; k >= 0; --k) expected = 100.0 * expected + static_cast<double>(v[k]);
  EXPECT_EQ(grid.value_at(v), expected);
  EXPECT_EQ(grid.values(0)[Grid::edge - 1], expected);
  v[0] = 0;  // the next block's: not sampled
  EXPECT_EQ(grid.value_at(v), -7.0);
  EXPECT_EQ(grid.find(blocks[0]), 0);
}

}  // namespace
}  // namespace brink::band
