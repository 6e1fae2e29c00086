// The tube between two loops, on loops of every size pairing, placed aligned, askew, far apart and
// one tiny beside a large one: each loop edge lies on exactly one tube triangle, taken the way the loop
// runs, and each rung on exactly two, taken opposite ways, so that the tube closes the two holes into
// one surface.
#include "surface/loop_tube.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "spatial/vec.hpp"

namespace brink {
namespace {

// A loop of n vertices on a circle of radius r about c in the plane z = c[2], turning
// counter-clockwise seen from +z when `ccw`, starting at angle phase.
void add_loop(std::vector<Vec<3>>& points, std::vector<std::uint32_t>& loop, std::size_t n, double r,
              const Vec<3>& c, double phase, bool ccw) {
  for (std::size_t i = 0; i < n; ++i) {
    const double a =
        phase + (ccw ? 1.0 : -1.0) * 2.0 * M_PI * static_cast<double>(i) / static_cast<double>(n);
    loop.push_back(static_cast<std::uint32_t>(points.size()));
    points.push_back({c[0] + r * std::cos(a), c[1] + r * std::sin(a), c[2]});
  }
}

TEST(LoopTube, EveryLoopEdgeOnceAndEveryRungTwiceOppositeWays) {
  int cases = 0;
  for (std::size_t k : {3u, 4u, 6u, 9u})
    for (std::size_t m : {3u, 5u, 8u, 12u})
      for (double ratio : {0.05, 1.0, 3.0})    // loop b's radius over loop a's
        for (double offset : {0.0, 0.8, 4.0})  // b's centre sideways from a's, in a's radii
          for (double phase : {0.0, 0.37, 2.0}) {
            SCOPED_TRACE(::testing::Message() << k << " x " << m << ", ratio " << ratio << ", offset "
                                              << offset << ", phase " << phase);
            std::vector<Vec<3>> points;
            std::vector<std::uint32_t> a, b;
            // Two holes facing each other across a gap: seen from +z, a turns one way and b the other.
            add_loop(points, a, k, 1.0, {0.0, 0.0, 0.0}, 0.0, true);
            add_loop(points, b, m, ratio, {offset, 0.0, 0.1}, phase, false);
            const std::vector<std::uint32_t> tube =
                surface::loop_tube(a, b, [&](std::uint32_t v) { return points[v]; });
            ASSERT_EQ(tube.size(), 3 * (k + m));
            std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;  // directed edge -> triangles
            for (std::size_t t = 0; t < tube.size(); t += 3)
              for (int e = 0; e < 3; ++e) ++uses[{tube[t + e], tube[t + (e + 1) % 3]}];
            const auto in_a = [&](std::uint32_t v) { return v < k; };
            for (std::size_t i = 0; i < k; ++i) EXPECT_EQ((uses[{a[i], a[(i + 1) % k]}]), 1);
            for (std::size_t j = 0; j < m; ++j) EXPECT_EQ((uses[{b[j], b[(j + 1) % m]}]), 1);
            int rungs = 0;
            for (const auto& [edge, n] : uses) {
              EXPECT_EQ(n, 1) << edge.first << " -> " << edge.second;
              if (in_a(edge.first) == in_a(edge.second)) continue;  // a loop edge
              ++rungs;
              EXPECT_EQ(uses.count({edge.second, edge.first}), 1u) << edge.first << " -> " << edge.second;
            }
            EXPECT_EQ(rungs, static_cast<int>(2 * (k + m)));  // k + m rungs, each both ways
            ++cases;
          }
  EXPECT_EQ(cases, 4 * 4 * 3 * 3 * 3);
}

}  // namespace
}  // namespace brink
