#include "hpr/visibility.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/shapes.hpp"

namespace brink {
namespace {

template <int D>
std::vector<std::uint32_t> seen_from(const std::vector<double>& coords, const Vec<D>& viewpoint, double rho) {
  std::vector<Vec<D>> pts(coords.size() / D);
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (int k = 0; k < D; ++k) pts[i][k] = coords[i * D + k];
  SparseGrid<D> grid;
  grid.build(pts, Vec<D>{}, 2.0 * rho);
  const std::vector<std::uint8_t> no_duplicates(pts.size(), 0);
  DetectOptions options;
  options.rho = rho;
  VisibilityScratch<D> scratch;
  std::vector<std::uint32_t> visible;
  visible_from<D>(grid, no_duplicates, viewpoint, options, scratch, visible);
  std::vector<std::uint32_t> inputs;
  for (const auto s : visible) inputs.push_back(grid.input_index(s));
  std::sort(inputs.begin(), inputs.end());
  return inputs;
}

TEST(Visibility, ParticlesAroundAViewpointThatIsNoCornerAreAllSeen) {
  // A viewpoint inside a closed ring: the origin is inside the hull of the images, not a corner. The
  // authors' script drops one real particle here; every ring particle must be reported.
  auto ring = test::ring(1.5, 40);
  for (auto& x : ring) x += 10.0;
  const auto seen = seen_from<2>(ring, Vec<2>{10.0, 10.0}, 1.0);
  EXPECT_EQ(seen.size(), 40u);
  auto shell = test::sphere_shell(1.5, 120);
  for (auto& x : shell) x += 10.0;
  EXPECT_EQ(seen_from<3>(shell, Vec<3>{10.0, 10.0, 10.0}, 1.0).size(), 120u);
}

TEST(Visibility, HiddenParticlesBehindAWallAreNotSeen) {
  // A filled lattice block seen from above: the top row is visible, rows below are not.
  std::vector<double> block;
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 6; ++j) block.insert(block.end(), {10.0 + 0.5 * i, 10.0 + 0.5 * j});
  const auto seen = seen_from<2>(block, Vec<2>{12.0, 13.5}, 0.5);
  ASSERT_FALSE(seen.empty());
  for (const auto i : seen)
    EXPECT_GE(block[2 * i + 1], 12.0 - 1e-12) << "particle " << i << " is under the top rows";
}

TEST(Visibility, ParticleOnTheViewpointTakesItsPlace) {
  // Its image is the origin: reported when the origin is a corner of the hull, not when it lies on the
  // segment between two other images.
  const std::vector<double> corner{5.0, 5.0, 5.5, 5.0, 5.0, 5.5, 5.3, 5.3};
  EXPECT_EQ(seen_from<2>(corner, Vec<2>{5.0, 5.0}, 1.0), (std::vector<std::uint32_t>{0, 1, 2, 3}));
  const std::vector<double> between{5.0, 5.0, 5.5, 5.0, 5.0, 5.5, 4.5, 5.0};
  EXPECT_EQ(seen_from<2>(between, Vec<2>{5.0, 5.0}, 1.0), (std::vector<std::uint32_t>{1, 2, 3}));
}

}  // namespace
}  // namespace brink
