// Particle attributes interpolated onto mesh vertices: against a brute-force Shepard sum over every
// particle, constants reproduced exactly, a linear field reproduced at the neighbours' weighted mean
// position (to round-off) and how far that lies from the vertex's own value; bad input refused.
#include "brink/mesh_attributes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "brink/error.hpp"
#include "brink/surface.hpp"
#include "sampled_solids.hpp"

namespace brink {
namespace {

constexpr double kRho = 1.5;

// The M4 cubic spline up to its constant (it cancels in the Shepard quotient), written out anew.
double spline(double r, double h) {
  const double q = r / h;
  if (q >= 2.0) return 0.0;
  if (q < 1.0) return 1.0 - 1.5 * q * q + 0.75 * q * q * q;
  return 0.25 * (2.0 - q) * (2.0 - q) * (2.0 - q);
}

struct Fixture {
  test::Solid ball = test::sampled_ball(6.0);
  SurfaceMesh mesh;
  std::vector<double> velocity, pressure;  // 3 and 1 per particle
  Fixture() {
    const std::vector<double> n = boundary_normals(ball.coordinates, 3, ball.is_boundary, {.rho = kRho});
    mesh = reconstruct_surface(ball.coordinates, 3, ball.is_boundary, n, {.rho = kRho});
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (std::size_t i = 0; i < ball.is_boundary.size(); ++i) {
      for (int k = 0; k < 3; ++k) velocity.push_back(u(rng));
      pressure.push_back(100.0 * u(rng));
    }
  }
  std::size_t particles() const { return ball.is_boundary.size(); }
};

TEST(MeshAttributes, MatchesBruteForceShepardSum) {
  Fixture f;
  const ParticleAttribute attributes[] = {{"velocity", 3, true, f.velocity},
                                          {"pressure", 1, false, f.pressure}};
  const double h = 1.2;
  const InterpolationStats stats =
      interpolate_attributes(f.mesh, f.ball.coordinates, 3, attributes, {.rho = kRho, .h = h});
  ASSERT_EQ(f.mesh.attributes.size(), 2u);
  EXPECT_EQ(f.mesh.attributes[0].name, "velocity");
  EXPECT_EQ(f.mesh.attributes[0].components, 3);
  EXPECT_TRUE(f.mesh.attributes[0].float32);
  EXPECT_FALSE(f.mesh.attributes[1].float32);
  EXPECT_EQ(stats.vertices_without_support, 0u);
  double worst = 0.0;
  for (std::size_t v = 0; v < f.mesh.vertex_count(); v += 7) {
    double sum = 0.0, vel[3] = {}, p = 0.0;
    for (std::size_t j = 0; j < f.particles(); ++j) {
      const double* x = &f.ball.coordinates[3 * j];
      const double* y = &f.mesh.vertices[3 * v];
      const double w = spline(std::hypot(x[0] - y[0], x[1] - y[1], x[2] - y[2]), h);
      sum += w;
      for (int k = 0; k < 3; ++k) vel[k] += w * f.velocity[3 * j + k];
      p += w * f.pressure[j];
    }
    ASSERT_GT(sum, 0.0);
    for (int k = 0; k < 3; ++k)
      worst = std::max(worst, std::abs(f.mesh.attributes[0].values[3 * v + k] - vel[k] / sum));
    worst = std::max(worst, std::abs(f.mesh.attributes[1].values[v] - p / sum) / 100.0);
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(MeshAttributes, ConstantsExactLinearAtTheWeightedMean) {
  Fixture f;
  const std::size_t n = f.particles();
  const double a[3] = {0.3, -1.1, 0.7}, b = 2.5;
  std::vector<double> constant(n, 4.25), linear(n), position(3 * n);
  for (std::size_t j = 0; j < n; ++j) {
    const double* x = &f.ball.coordinates[3 * j];
    linear[j] = b + a[0] * x[0] + a[1] * x[1] + a[2] * x[2];
    for (int k = 0; k < 3; ++k) position[3 * j + k] = x[k];
  }
  const ParticleAttribute attributes[] = {
      {"constant", 1, false, constant}, {"linear", 1, false, linear}, {"position", 3, false, position}};
  interpolate_attributes(f.mesh, f.ball.coordinates, 3, attributes, {.rho = kRho});
  const double slope = std::hypot(a[0], a[1], a[2]);
  double constant_error = 0.0, at_mean = 0.0, at_vertex_mean = 0.0, at_vertex_max = 0.0;
  for (std::size_t v = 0; v < f.mesh.vertex_count(); ++v) {
    constant_error = std::max(constant_error, std::abs(f.mesh.attributes[0].values[v] - 4.25));
    // Shepard weights sum to one: the linear field's interpolant is the field at the weighted mean
    // position of the neighbours, which the interpolated positions give.
    const double* m = &f.mesh.attributes[2].values[3 * v];
    const double* y = &f.mesh.vertices[3 * v];
    const double value = f.mesh.attributes[1].values[v];
    at_mean = std::max(at_mean, std::abs(value - (b + a[0] * m[0] + a[1] * m[1] + a[2] * m[2])));
    const double e = std::abs(value - (b + a[0] * y[0] + a[1] * y[1] + a[2] * y[2])) / (slope * kRho);
    at_vertex_mean += e / static_cast<double>(f.mesh.vertex_count());
    at_vertex_max = std::max(at_vertex_max, e);
  }
  std::printf(
      "linear field on the sphere's mesh (h = rho): |interpolated - field(vertex)| mean %.4f max %.4f "
      "|a| rho; at the weighted mean position %.2g\n",
      at_vertex_mean, at_vertex_max, at_mean);
  EXPECT_LT(constant_error, 1e-12);
  EXPECT_LT(at_mean, 1e-11);
  // At a free surface the neighbours lie on one side: the interpolant is the field some way inside,
  // under one support radius (2h) and clearly not zero.
  EXPECT_GT(at_vertex_mean, 0.05);
  EXPECT_LT(at_vertex_max, 2.0);
}

TEST(MeshAttributes, VertexBeyondTheSupportTakesTheNearestParticle) {
  SurfaceMesh m;
  m.vertices = {10, 0, 0};
  const std::vector<double> points = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const std::vector<double> values = {1, 2, 3};
  const ParticleAttribute a[] = {{"v", 1, false, values}};
  const InterpolationStats s = interpolate_attributes(m, points, 3, a, {.rho = 1.0});
  EXPECT_EQ(s.vertices_without_support, 1u);
  EXPECT_EQ(m.attributes[0].values[0], 2.0);
}

TEST(MeshAttributes, BadInputIsRefused) {
  SurfaceMesh m;
  m.vertices = {0, 0, 0};
  const std::vector<double> points = {0, 0, 0, 1, 0, 0};
  const std::vector<double> two = {1, 2}, three = {1, 2, 3}, nan = {1, NAN};
  const auto run = [&](std::vector<ParticleAttribute> a, double rho = 1.0, int dim = 3) {
    SurfaceMesh copy = m;
    interpolate_attributes(copy, points, dim, a, {.rho = rho});
  };
  EXPECT_THROW(run({{"", 1, false, two}}), InputError);
  EXPECT_THROW(run({{"a", 1, false, three}}), InputError);
  EXPECT_THROW(run({{"a", 0, false, two}}), InputError);
  EXPECT_THROW(run({{"a", 1, false, two}, {"a", 1, false, two}}), InputError);
  EXPECT_THROW(run({{"a", 1, false, nan}}), InputError);
  EXPECT_THROW(run({{"a", 1, false, two}}, 0.0), InputError);
  EXPECT_THROW(run({{"a", 1, false, two}}, 1.0, 2), InputError);
  try {
    run({{"a", 1, false, nan}});
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("particle 1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace brink
