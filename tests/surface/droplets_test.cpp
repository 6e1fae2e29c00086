// find_droplets against brute force: every pair of particles tested against the link (2 rho), the
// clusters joined by union-find, and those of at most kDropletMaxParticles holding a boundary particle
// kept, on random frames of large blobs, small clusters and single particles, with the grid's cells at
// rho (where a cell met in a large cluster is skipped whole) and at 3 rho (where it is not).
#include "surface/droplets.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "spatial/grid.hpp"
#include "surface/union_find.hpp"

namespace brink::surface {
namespace {

std::vector<std::vector<std::uint32_t>> brute_force(const std::vector<Vec<3>>& p,
                                                    const std::vector<std::uint8_t>& boundary, double rho) {
  const auto n = static_cast<std::uint32_t>(p.size());
  UnionFind sets(n);
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = i + 1; j < n; ++j)
      if (squared_distance<3>(p[i], p[j]) <= 4.0 * rho * rho) sets.join(i, j);
  std::vector<std::vector<std::uint32_t>> clusters(n);
  for (std::uint32_t i = 0; i < n; ++i) clusters[sets.find(i)].push_back(i);
  std::vector<std::vector<std::uint32_t>> droplets;
  for (const auto& c : clusters)
    if (!c.empty() && c.size() <= kDropletMaxParticles &&
        std::any_of(c.begin(), c.end(), [&](std::uint32_t i) { return boundary[i] != 0; }))
      droplets.push_back(c);
  std::sort(droplets.begin(), droplets.end());
  return droplets;
}

TEST(Droplets, SameClustersAsBruteForce) {
  constexpr double kRho = 1.0;
  for (const unsigned seed : {1u, 2u, 3u, 4u}) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> box(0.0, 60.0), step(-1.2, 1.2), unit(0.0, 1.0);
    std::vector<Vec<3>> p;
    // Blobs: random walks of 20 to 400 particles (some just over the droplet size), spacing under the link.
    for (int b = 0; b < 40; ++b) {
      const int count = b % 4 == 0 ? 21 + b % 3 : 18 + static_cast<int>(unit(rng) * 380);
      Vec<3> x = {box(rng), box(rng), box(rng)};
      for (int i = 0; i < count; ++i) {
        p.push_back(x);
        for (int k = 0; k < 3; ++k) x[k] += step(rng);
      }
    }
    for (int i = 0; i < 300; ++i) p.push_back({box(rng), box(rng), box(rng)});  // loners and pairs
    std::vector<std::uint8_t> boundary(p.size());
    for (auto& b : boundary) b = unit(rng) < 0.5;
    const auto expected = brute_force(p, boundary, kRho);
    ASSERT_GT(expected.size(), 20u);
    for (const double cell : {kRho, 3.0 * kRho}) {
      SparseGrid<3> grid;
      grid.build(std::span<const Vec<3>>(p), Vec<3>{}, cell);
      EXPECT_EQ(find_droplets(grid, boundary, kRho), expected) << "seed " << seed << ", cell " << cell;
    }
  }
}

}  // namespace
}  // namespace brink::surface
