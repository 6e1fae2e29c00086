// nearest_on_triangle against CGAL's point-triangle distance, on random triangles (thin and
// zero-area ones included) and points in every Voronoi region.
#include "spatial/triangle_nearest.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

namespace brink {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

double cgal_distance2(const Vec<3>& p, const Vec<3>& a, const Vec<3>& b, const Vec<3>& c) {
  const auto point = [](const Vec<3>& x) { return K::Point_3(x[0], x[1], x[2]); };
  return CGAL::to_double(CGAL::squared_distance(point(p), K::Triangle_3(point(a), point(b), point(c))));
}

TEST(TriangleNearest, DistanceIsCgalsAndWeightsGiveThePoint) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto any = [&] { return Vec<3>{u(random), u(random), u(random)}; };
  std::set<TriangleFeature> seen;
  for (int i = 0; i < 20000; ++i) {
    Vec<3> a = any(), b = any(), c = any();
    if (i % 10 == 0) c = a + 0.5 * (b - a);   // no area: c on ab
    if (i % 10 == 1) c = a + 1e-7 * (c - a);  // a needle
    const Vec<3> p = 2.0 * any();
    const TriangleNearest n = nearest_on_triangle(p, a, b, c);
    seen.insert(n.feature);
    const double want = cgal_distance2(p, a, b, c);
    EXPECT_NEAR(squared_distance<3>(p, n.point), want, 1e-12 * (1.0 + want)) << i;
    EXPECT_NEAR(squared_distance_to_triangle(p, a, b, c), want, 1e-12 * (1.0 + want)) << i;
    const Vec<3> back = n.weights[0] * a + n.weights[1] * b + n.weights[2] * c;
    EXPECT_LT(std::sqrt(squared_distance<3>(back, n.point)), 1e-12) << i;
    for (const double w : n.weights) EXPECT_TRUE(w >= -1e-15 && w <= 1.0 + 1e-15) << i;
  }
  EXPECT_EQ(seen.size(), 7u);  // every corner, every edge and the inside were met
}

TEST(TriangleNearest, CornersAndEdgesAreExact) {
  const Vec<3> a{0, 0, 0}, b{4, 0, 0}, c{0, 2, 0};
  EXPECT_EQ(nearest_on_triangle({-1, -1, 3}, a, b, c).point, a);
  EXPECT_EQ(nearest_on_triangle({5, -1, 0}, a, b, c).feature, TriangleFeature::kCornerB);
  const TriangleNearest on_ab = nearest_on_triangle({1, -3, 2}, a, b, c);
  EXPECT_EQ(on_ab.feature, TriangleFeature::kEdgeAB);
  EXPECT_EQ(on_ab.point, (Vec<3>{1, 0, 0}));
  const TriangleNearest inside = nearest_on_triangle({1, 0.5, -7}, a, b, c);
  EXPECT_EQ(inside.feature, TriangleFeature::kInside);
  EXPECT_EQ(inside.point, (Vec<3>{1, 0.5, 0}));
}

}  // namespace
}  // namespace brink
