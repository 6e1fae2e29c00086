// plane_normals' interior side (surface/plane_normals.hpp): each normal turned away from the interior
// particles within twice the radius, by the sign of their offsets' sum along it. The pass sums in
// lanes and falls back to the serial sum when the sign is not sure; here its normals must be those
// of the rule itself, summed one by one in the grid's slot order, to the bit, on a lattice where many
// sums are rounding noise around zero (the fallback's case) and on jittered points, with each build
// of the sums.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "spatial/grid.hpp"
#include "surface/plane_normals.hpp"

namespace brink {
namespace {

constexpr double kRadius = 1.0;  // the planes' radius; the interior side reads twice it

struct Frame {
  std::vector<Vec<3>> all;              // every particle
  std::vector<std::uint8_t> boundary;   // by index of `all`
  std::vector<Vec<3>> points, normals;  // the boundary particles and their given normals
};

// A cube of n^3 particles at `spacing` (jittered by `jitter` spacings). Every fourth particle on each
// axis is a boundary particle: farther apart than the planes' radius, so each keeps its given normal
// (fewer than 5 points in its plane), one along the lattice's axes or diagonals, and deep inside the
// cube the interior particles lie symmetrically on both sides of its plane.
Frame lattice_cube(int n, double spacing, double jitter, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter * spacing, jitter * spacing);
  Frame f;
  const Vec<3> axes[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {-1, 0, 0}, {0.6, 0.8, 0}, {0, -0.6, 0.8}};
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const Vec<3> p = {0.3 + i * spacing + u(rng), 0.3 + j * spacing + u(rng), 0.3 + k * spacing + u(rng)};
        const bool flagged = i % 4 == 2 && j % 4 == 2 && k % 4 == 2;
        f.all.push_back(p);
        f.boundary.push_back(flagged);
        if (!flagged) continue;
        f.points.push_back(p);
        f.normals.push_back(axes[f.points.size() % 6]);
      }
  return f;
}

// The rule as documented, the sum taken one by one in slot order.
std::vector<Vec<3>> serial_rule(const Frame& f, const SparseGrid<3>& grid, std::vector<Vec<3>> planes,
                                int* near_zero) {
  for (std::size_t i = 0; i < f.points.size(); ++i) {
    Vec<3>& n = planes[i];
    double along = 0.0, size = 0.0;
    int count = 0;
    grid.for_each_within(f.points[i], 2.0 * kRadius, [&](std::uint32_t s, double) {
      if (f.boundary[grid.input_index(s)]) return;
      const Vec<3> d = grid.local_point(s) - f.points[i];
      const double t = d[0] * n[0] + d[1] * n[1] + d[2] * n[2];
      along += t;
      size += std::abs(t);
      ++count;
    });
    *near_zero += count >= 3 && std::abs(along) <= 1e-13 * size;
    if (count < 3)
      n = f.normals[i];
    else if (along > 0.0)
      n = -1.0 * n;
  }
  return planes;
}

void expect_serial_rule(const Frame& f, bool expect_near_zero) {
  SparseGrid<3> grid;
  grid.build(f.all, Vec<3>{}, kRadius, 1);
  // The planes alone (the first pass), then the side as the rule says.
  const std::vector<Vec<3>> planes = surface::plane_normals(f.points, f.normals, kRadius, 1);
  int near_zero = 0;
  const std::vector<Vec<3>> expected = serial_rule(f, grid, planes, &near_zero);
  if (expect_near_zero) {
    EXPECT_GT(near_zero, 0) << "no sum at rounding level: the fallback is not tested";
  }
  for (const int threads : {1, 2, 3})
    EXPECT_EQ(surface::plane_normals(f.points, f.normals, kRadius, threads, &grid, f.boundary), expected)
        << threads << " threads";
}

TEST(PlaneNormalsSide, LatticeSumsAtRoundingLevelTakeTheSerialSign) {
  expect_serial_rule(lattice_cube(12, 0.35, 0.0, 1), true);
}

TEST(PlaneNormalsSide, JitteredPointsTakeTheSerialSign) {
  expect_serial_rule(lattice_cube(14, 0.3, 0.3, 2), false);
}

// The sums run in the build asked for: CTest runs this suite again with BRINK_PORTABLE_VECTORS set
// (surface_tests.PlaneNormalsSide.baseline), so that the baseline build meets the serial rule too on a
// processor that would take the AVX2 one.
TEST(PlaneNormalsSide, SumsInTheBuildAskedFor) {
  const std::string build = surface::interior_side_build();
  if (std::getenv("BRINK_PORTABLE_VECTORS") != nullptr) {
    EXPECT_EQ(build, "baseline");
  } else {
#if defined(__x86_64__) && defined(__GNUC__)
    EXPECT_EQ(build, __builtin_cpu_supports("avx2") ? "avx2" : "baseline");
#else
    EXPECT_EQ(build, "baseline");
#endif
  }
}

// PlaneNormals reads a point's given normal only where need_given() says: elsewhere the plane and the
// interior decide, so any given normal there (NaN, or the opposite one) gives plane_normals' result.
TEST(PlaneNormalsSide, GivenNormalsAreReadOnlyWhereNeeded) {
  Frame f;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  for (int i = -7; i <= 7; ++i)
    for (int j = -7; j <= 7; ++j)
      for (int k = -7; k <= 7; ++k) {
        const Vec<3> p = {0.5 * i + u(rng), 0.5 * j + u(rng), 0.5 * k + u(rng)};
        const double r = std::sqrt(squared_norm<3>(p));
        if (r > 3.4) continue;
        // The shell, and a few lone ones inside it (no plane there: they need the given normal).
        const bool flagged = r > 3.0 || (i == 0 && j == 0 && k % 5 == 0);
        f.all.push_back(p);
        f.boundary.push_back(flagged);
        if (!flagged) continue;
        f.points.push_back(p);
        f.normals.push_back(r > 0.0 ? (1.0 / r) * p : Vec<3>{0, 0, 1});
      }
  SparseGrid<3> grid;
  grid.build(f.all, Vec<3>{}, kRadius, 1);
  const std::vector<Vec<3>> expected =
      surface::plane_normals(f.points, f.normals, kRadius, 2, &grid, f.boundary);
  const surface::PlaneNormals planes(f.points, kRadius, 2, &grid, f.boundary, Vec<3>{});
  std::size_t needed = 0;
  std::vector<Vec<3>> poisoned = f.normals, opposite = f.normals;
  for (std::size_t i = 0; i < f.points.size(); ++i) {
    needed += planes.need_given()[i];
    if (!planes.need_given()[i]) poisoned[i] = {NAN, NAN, NAN}, opposite[i] = -1.0 * f.normals[i];
  }
  EXPECT_GT(needed, 0u);                    // the lone ones inside
  EXPECT_LT(needed, f.points.size() / 10);  // the shell's planes and sides decide the rest
  EXPECT_EQ(planes.finish(f.normals), expected);
  EXPECT_EQ(planes.finish(poisoned), expected);
  EXPECT_EQ(planes.finish(opposite), expected);
}

}  // namespace
}  // namespace brink
