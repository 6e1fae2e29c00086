#include "spatial/binned_block.hpp"

#include <gtest/gtest.h>

#include <random>
#include <set>

#include "spatial/neighbour_cells.hpp"

namespace brink {
namespace {

// Every block particle within the radius (by the same distance computation as the callers) must lie in
// one of the rows; rows must not overlap.
template <int D>
void expect_rows_cover_ball(const std::vector<Vec<D>>& pts, double cell, double offset, unsigned seed) {
  Vec<D> origin;
  origin.fill(-offset);
  SparseGrid<D> grid;
  grid.build(pts, origin, cell);
  const auto offsets = neighbour_offsets<D>();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  BinnedBlock<D> block;
  HalfCells<D> halves;
  halves.build(grid, 2);
  int checked = 0;
  for (std::size_t c = 0; c < grid.cell_count(); ++c) {
    std::vector<std::int32_t> around;
    for (const auto& o : offsets) {
      CellCoord<D> n;
      for (int k = 0; k < D; ++k) n[k] = grid.cell(c)[k] + o[k];
      around.push_back(grid.find(n));
    }
    block.build(grid, halves, static_cast<std::int32_t>(c), around, offsets);
    // The balls the cavity test asks for: radius one edge (2 rho) around a particle of the cell, and
    // radius 0.95 rho around a candidate up to rho (half an edge) outside it. Both lie in the block.
    for (int q = 0; q < 20; ++q) {
      const bool particle = q < 10;
      Vec<D> centre;
      for (int k = 0; k < D; ++k)
        centre[k] =
            (static_cast<double>(grid.cell(c)[k]) + (particle ? unit(rng) : -0.5 + 2.0 * unit(rng))) * cell;
      const double radius = (particle ? 1.0 : 0.95 * 0.5) * cell;
      std::multiset<std::uint32_t> in_rows;
      std::vector<std::pair<std::uint32_t, std::uint32_t>> rows;
      block.for_each_row(centre, radius, [&](std::uint32_t b, std::uint32_t e) { rows.emplace_back(b, e); });
      for (const auto& [b, e] : rows) {
        ASSERT_LT(b, e);
        for (std::uint32_t j = b; j < e; ++j) in_rows.insert(j);
      }
      EXPECT_EQ(std::set<std::uint32_t>(in_rows.begin(), in_rows.end()).size(), in_rows.size())
          << "overlapping rows";
      // Walk the block by index: every one within the radius must be in a row.
      std::size_t expected = 0, found = 0;
      grid.for_each_within(centre, radius, [&](std::uint32_t, double) { ++expected; });
      for (const std::uint32_t j : in_rows) {
        double d2 = 0.0;
        for (int k = 0; k < D; ++k) d2 += (block.axis(k)[j] - centre[k]) * (block.axis(k)[j] - centre[k]);
        found += d2 <= radius * radius;
      }
      EXPECT_EQ(found, expected) << "cell " << c << " query " << q;
      ++checked;
    }
    if (checked > 2000) break;
  }
}

TEST(BinnedBlock, RowsHoldEveryParticleOfTheBallInRandomSets) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 6.0);
  std::vector<Vec<2>> p2(3000);
  for (auto& p : p2) p = {u(rng), u(rng)};
  expect_rows_cover_ball<2>(p2, 1.0, 0.5, 1);
  std::vector<Vec<3>> p3(4000);
  for (auto& p : p3) p = {u(rng), u(rng), u(rng)};
  expect_rows_cover_ball<3>(p3, 1.0, 0.5, 2);
}

TEST(BinnedBlock, RowsHoldParticlesOnBinEdgesFarFromTheOrigin) {
  // A lattice of half-bin spacing puts particles exactly on bin and cell boundaries; the offset puts
  // the local coordinates far from zero, where the rounding of the bin arithmetic is largest.
  std::vector<Vec<3>> pts;
  for (int i = 0; i < 16; ++i)
    for (int j = 0; j < 16; ++j)
      for (int k = 0; k < 16; ++k) pts.push_back({0.25 * i, 0.25 * j, 0.25 * k});
  expect_rows_cover_ball<3>(pts, 1.0, 0.0, 3);
  expect_rows_cover_ball<3>(pts, 1.0, 3.0e5, 4);
  std::vector<Vec<2>> flat;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) flat.push_back({0.25 * i, 0.25 * j});
  expect_rows_cover_ball<2>(flat, 1.0, 7.0e6, 5);
}

}  // namespace
}  // namespace brink
