// The hull corner routine against Qhull on random sets and against an exact brute force (Caratheodory:
// a point is not a corner iff it lies in a segment, triangle or tetrahedron of other points) on
// degenerate sets full of collinear and coplanar points.
#include "hull/hull_corners.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "hpr/flip.hpp"
#include "support/qhull_corners.hpp"

namespace brink {
namespace {

using Exact = CGAL::Exact_predicates_exact_constructions_kernel;

template <int D>
std::set<std::uint32_t> corners_of(const std::vector<Vec<D>>& points) {
  std::vector<std::uint32_t> c;
  hull_corners(std::span<const Vec<D>>(points), c);
  return {c.begin(), c.end()};
}

template <int D>
std::vector<double> flat(const std::vector<Vec<D>>& points) {
  std::vector<double> c;
  for (const auto& p : points) c.insert(c.end(), p.begin(), p.end());
  return c;
}

// Flipped random points of a half ball, as a viewpoint just outside a fluid sees them, plus the origin.
template <int D>
std::vector<Vec<D>> hpr_like_set(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec<D>> pts{Vec<D>{}};
  while (static_cast<int>(pts.size()) < n) {
    Vec<D> q;
    for (int k = 0; k < D; ++k) q[k] = u(rng);
    q[D - 1] = 0.5 * (q[D - 1] + 1.0);
    const double r2 = squared_norm<D>(q);
    if (r2 > 1.0 || r2 < 0.01) continue;
    pts.push_back(exponential_flip<D>(q, 1.3));
  }
  return pts;
}

TEST(HullCorners, MatchesQhullOnRandomSets2D) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const auto pts = hpr_like_set<2>(rng, 5 + trial % 300);
    const auto flat_pts = flat<2>(pts);
    EXPECT_EQ(corners_of<2>(pts), test::qhull_vertices(flat_pts, 2)) << "trial " << trial;
  }
}

TEST(HullCorners, MatchesQhullOnRandomSets3D) {
  std::mt19937 rng(12);
  for (int trial = 0; trial < 200; ++trial) {
    const auto pts = hpr_like_set<3>(rng, 6 + trial % 350);
    const auto flat_pts = flat<3>(pts);
    EXPECT_EQ(corners_of<3>(pts), test::qhull_vertices(flat_pts, 3)) << "trial " << trial;
  }
}

// Exact: is point i in the convex hull of the others?
bool inside_others_2d(const std::vector<Vec<2>>& v, std::size_t i) {
  using P = Exact::Point_2;
  std::vector<P> p;
  for (const auto& x : v) p.emplace_back(x[0], x[1]);
  const std::size_t n = p.size();
  for (std::size_t a = 0; a < n; ++a) {
    if (a == i) continue;
    for (std::size_t b = a + 1; b < n; ++b) {
      if (b == i) continue;
      if (Exact::Segment_2(p[a], p[b]).has_on(p[i])) return true;
      for (std::size_t c = b + 1; c < n; ++c) {
        if (c == i || CGAL::collinear(p[a], p[b], p[c])) continue;
        if (!Exact::Triangle_2(p[a], p[b], p[c]).has_on_unbounded_side(p[i])) return true;
      }
    }
  }
  return false;
}

bool inside_others_3d(const std::vector<Vec<3>>& v, std::size_t i) {
  using P = Exact::Point_3;
  std::vector<P> p;
  for (const auto& x : v) p.emplace_back(x[0], x[1], x[2]);
  const std::size_t n = p.size();
  for (std::size_t a = 0; a < n; ++a) {
    if (a == i) continue;
    for (std::size_t b = a + 1; b < n; ++b) {
      if (b == i) continue;
      if (Exact::Segment_3(p[a], p[b]).has_on(p[i])) return true;
      for (std::size_t c = b + 1; c < n; ++c) {
        if (c == i || CGAL::collinear(p[a], p[b], p[c])) continue;
        if (Exact::Triangle_3(p[a], p[b], p[c]).has_on(p[i])) return true;
        for (std::size_t d = c + 1; d < n; ++d) {
          if (d == i || CGAL::coplanar(p[a], p[b], p[c], p[d])) continue;
          if (!Exact::Tetrahedron_3(p[a], p[b], p[c], p[d]).has_on_unbounded_side(p[i])) return true;
        }
      }
    }
  }
  return false;
}

template <int D>
std::set<std::uint32_t> brute_force_corners(const std::vector<Vec<D>>& pts) {
  std::set<std::uint32_t> s;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    bool inside;
    if constexpr (D == 2)
      inside = inside_others_2d(pts, i);
    else
      inside = inside_others_3d(pts, i);
    if (!inside) s.insert(static_cast<std::uint32_t>(i));
  }
  return s;
}

// Distinct points drawn from a tiny integer grid: many triples collinear, many quadruples coplanar.
template <int D>
std::vector<Vec<D>> degenerate_set(std::mt19937& rng, int n, int side) {
  std::uniform_int_distribution<int> u(0, side - 1);
  std::set<Vec<D>> unique;
  while (static_cast<int>(unique.size()) < n) {
    Vec<D> p;
    for (int k = 0; k < D; ++k) p[k] = u(rng);
    unique.insert(p);
  }
  return {unique.begin(), unique.end()};
}

TEST(HullCorners, MatchesExactBruteForceOnDegenerateSets2D) {
  std::mt19937 rng(21);
  for (int trial = 0; trial < 150; ++trial) {
    const auto pts = degenerate_set<2>(rng, 3 + trial % 12, 4);
    EXPECT_EQ(corners_of<2>(pts), brute_force_corners<2>(pts)) << "trial " << trial;
  }
}

TEST(HullCorners, MatchesExactBruteForceOnDegenerateSets3D) {
  std::mt19937 rng(22);
  for (int trial = 0; trial < 150; ++trial) {
    const auto pts = degenerate_set<3>(rng, 4 + trial % 11, 3);
    EXPECT_EQ(corners_of<3>(pts), brute_force_corners<3>(pts)) << "trial " << trial;
  }
}

// Larger 3D degenerate sets, and the images of lattice neighbourhoods (the first frame of every dam
// break), against CGAL's general routine.
TEST(HullCorners, MatchesTheReferenceOnLargerDegenerateAndLatticeSets) {
  std::mt19937 rng(23);
  for (int trial = 0; trial < 100; ++trial) {
    const auto pts3 = degenerate_set<3>(rng, 10 + trial % 100, 5);
    std::vector<std::uint32_t> reference;
    reference_hull_corners(std::span<const Vec<3>>(pts3), reference);
    EXPECT_EQ(corners_of<3>(pts3), std::set<std::uint32_t>(reference.begin(), reference.end())) << trial;
  }
  for (const double offset : {0.0, 0.5, 0.25}) {
    std::vector<Vec<3>> images{Vec<3>{}};
    for (int i = -4; i <= 4; ++i)
      for (int j = -4; j <= 4; ++j)
        for (int k = 1; k <= 4; ++k) {
          const Vec<3> q{0.25 * i + offset * 0.25, 0.25 * j, 0.25 * k - offset * 0.25};
          if (squared_norm<3>(q) <= 1.0) images.push_back(exponential_flip<3>(q, 1.3));
        }
    std::vector<std::uint32_t> reference;
    reference_hull_corners(std::span<const Vec<3>>(images), reference);
    EXPECT_EQ(corners_of<3>(images), std::set<std::uint32_t>(reference.begin(), reference.end())) << offset;
  }
}

TEST(HullCorners, NearlyCoplanarSetsMatchTheReference) {
  // Points on the faces of a cube and on a sphere, each moved by a few units in the last place: the
  // floating-point plane tests must defer to exact arithmetic whenever their sign is in doubt.
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> ulps(-4, 4);
  const auto nudge = [&](double x) {
    for (int i = ulps(rng); i != 0; i += i > 0 ? -1 : 1) x = std::nextafter(x, i > 0 ? 2.0 : -2.0);
    return x;
  };
  for (int t = 0; t < 150; ++t) {
    std::vector<Vec<3>> pts;
    const double scale = std::pow(10.0, t % 7 - 3);
    for (int i = 0; i < 60 + t; ++i) {
      Vec<3> p{u(rng), u(rng), u(rng)};
      if (t % 2 == 0) {
        p[i % 3] = i % 2 ? 1.0 : -1.0;  // on a cube face
      } else {
        const double r = std::sqrt(squared_norm<3>(p));
        p = (1.0 / r) * p;  // on the unit sphere
      }
      for (auto& c : p) c = nudge(c) * scale;
      pts.push_back(p);
    }
    std::vector<std::uint32_t> reference;
    reference_hull_corners(std::span<const Vec<3>>(pts), reference);
    EXPECT_EQ(corners_of<3>(pts), std::set<std::uint32_t>(reference.begin(), reference.end())) << "set " << t;
  }
}

TEST(HullCorners, ScalesBeyondTheFloatingPointBoundsMatchTheReference) {
  // At 2^-400 or 2^400 the rounding bounds of the fast tests would underflow or overflow, so every
  // sign must come from the exact orientation. Scaling by a power of two is exact, so the corners
  // must also be those of the unscaled set. Every other set is snapped to a grid of 1/4 for exact
  // coplanarities (duplicates removed: which twin is reported is arbitrary).
  std::mt19937 rng(41);
  for (const double scale : {0x1p-400, 0x1p400}) {
    for (int t = 0; t < 20; ++t) {
      auto pts = hpr_like_set<3>(rng, 30 + 10 * t);
      if (t % 2) {
        for (auto& p : pts)
          for (auto& c : p) c = std::round(4.0 * c) / 4.0;
        const std::set<Vec<3>> distinct(pts.begin(), pts.end());
        pts.assign(distinct.begin(), distinct.end());
      }
      auto scaled = pts;
      for (auto& p : scaled)
        for (auto& c : p) c *= scale;
      std::vector<std::uint32_t> reference;
      reference_hull_corners(std::span<const Vec<3>>(scaled), reference);
      const auto got = corners_of<3>(scaled);
      EXPECT_EQ(got, std::set<std::uint32_t>(reference.begin(), reference.end())) << scale << ", set " << t;
      EXPECT_EQ(got, corners_of<3>(pts)) << scale << ", set " << t;
    }
  }
}

TEST(HullCorners, CollinearAndCoplanarSetsGiveTheirLowerDimensionalCorners) {
  // Collinear in 2D: the two ends.
  std::vector<Vec<2>> line;
  for (int i = 0; i < 9; ++i) line.push_back({0.5 * i, 0.25 * i});
  EXPECT_EQ(corners_of<2>(line), (std::set<std::uint32_t>{0, 8}));
  // Coplanar in 3D: the corners of the polygon. A 3x3 square lattice has its 4 corners.
  std::vector<Vec<3>> sheet;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) sheet.push_back({1.0 * i, 1.0 * j, 2.0});
  EXPECT_EQ(corners_of<3>(sheet), (std::set<std::uint32_t>{0, 2, 6, 8}));
  // Cospherical: every point of a regular polygon / an octahedron is a corner.
  std::vector<Vec<3>> octahedron{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0},
                                 {0, 0, 1}, {0, 0, -1}, {0, 0, 0}};
  EXPECT_EQ(corners_of<3>(octahedron), (std::set<std::uint32_t>{0, 1, 2, 3, 4, 5}));
}

TEST(HullCorners, DuplicatesCountOnce) {
  std::vector<Vec<2>> pts{{0, 0}, {1, 0}, {1, 0}, {0, 1}, {0.2, 0.2}};
  const auto c = corners_of<2>(pts);
  EXPECT_EQ(c.size(), 3u);
  EXPECT_TRUE(c.count(0) && c.count(3));
  EXPECT_TRUE(c.count(1) != c.count(2));
}

}  // namespace
}  // namespace brink
