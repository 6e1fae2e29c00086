// Which components the particles support (component_support.hpp), against a brute-force search for
// each point's nearest vertex, with nearest vertices nearer and farther than half the radius (the
// search's first and second look) and beyond it.
#include "surface/component_support.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "brink/surface.hpp"

namespace brink {
namespace {

TEST(ComponentSupport, CountsEachPointForItsNearestVertexsComponent) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> inside(0.0, 10.0), around(-1.0, 11.0);
  SurfaceMesh mesh;
  for (int i = 0; i < 3 * 700; ++i)
    mesh.vertices.insert(mesh.vertices.end(), {inside(random), inside(random), inside(random)});
  mesh.vertices.insert(mesh.vertices.end(), {5.0, 5.0, 5.0});  // on no triangle: never counted
  constexpr std::size_t kComponents = 5;
  std::vector<std::uint32_t> component;
  for (std::uint32_t t = 0; t < 700; ++t) {
    mesh.triangles.insert(mesh.triangles.end(), {3 * t, 3 * t + 1, 3 * t + 2});
    component.push_back(t % kComponents);
  }
  std::vector<double> points;
  for (int i = 0; i < 3 * 3000; ++i) points.push_back(around(random));
  points.insert(points.end(), {5.0, 5.0, 5.0});
  const double radius = 1.0;

  std::vector<std::size_t> expected(kComponents, 0);
  std::size_t near = 0, far = 0;  // nearest within half the radius, or between half and the whole
  for (std::size_t i = 0; i < points.size() / 3; ++i) {
    double best = radius * radius;
    std::uint32_t best_component = UINT32_MAX;
    for (std::uint32_t t = 0; t < component.size(); ++t)
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t v = mesh.triangles[3 * t + k];
        double d2 = 0.0;
        for (int a = 0; a < 3; ++a) {
          const double d = mesh.vertices[3 * v + a] - points[3 * i + a];
          d2 += d * d;
        }
        if (d2 <= best) best = d2, best_component = component[t];
      }
    if (best_component == UINT32_MAX) continue;
    ++expected[best_component];
    ++(best <= radius * radius / 4 ? near : far);
  }
  EXPECT_GT(near, 300u);  // both looks are exercised
  EXPECT_GT(far, 300u);
  for (const int threads : {1, 3})
    EXPECT_EQ(surface::component_support(mesh, component, kComponents, points, radius, threads), expected)
        << threads << " threads";
}

}  // namespace
}  // namespace brink
