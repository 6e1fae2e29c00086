// The narrow-band surfaces (apss, imls) of solids whose surface is known: distances to it in units of
// rho both ways, the enclosed volume, the topology, and the invariants of the band (thread count, the
// coarse-to-fine skip).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "brink/error.hpp"
#include "brink/surface.hpp"
#include "implicit/point_set_field.hpp"
#include "mesh_distance.hpp"
#include "sampled_solids.hpp"
#include "spatial/grid.hpp"
#include "surface/implicit_surface.hpp"

namespace brink {
namespace {

constexpr double kRho = 1.5;  // the balls' spacing is 1

SurfaceMesh band(const test::Solid& s, SurfaceOptions o = {.rho = kRho}) {
  return test::solid_surface(s, o);
}

double radius(const std::array<double, 3>& p) {
  return std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
}

// Mean and max of |distance| / rho over points.
template <class Distance>
std::pair<double, double> errors(const std::vector<std::array<double, 3>>& points, Distance&& distance) {
  double mean = 0.0, max = 0.0;
  for (const auto& p : points) {
    const double d = std::abs(distance(p)) / kRho;
    mean += d / static_cast<double>(points.size());
    max = std::max(max, d);
  }
  return {mean, max};
}

// Points on the sphere of radius r, about 4 per unit area.
std::vector<std::array<double, 3>> sphere_points(double r) {
  test::Solid s;
  test::add_sphere(s, r, 0.5);
  std::vector<std::array<double, 3>> p;
  for (std::size_t i = 0; i < s.coordinates.size(); i += 3)
    p.push_back({s.coordinates[i], s.coordinates[i + 1], s.coordinates[i + 2]});
  return p;
}

TEST(BandSurface, ApssSphereMatchesItsDistance) {
  const double r = 8.0;
  const SurfaceMesh mesh = band(test::sampled_ball(r));
  const MeshTopology t = inspect_mesh(mesh);
  EXPECT_TRUE(t.manifold());
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.euler_characteristic, 2);
  const auto [to_mean, to_max] =
      errors(test::sample_points(mesh, 20000), [&](const auto& p) { return radius(p) - r; });
  const test::DistanceStats from = test::distances(sphere_points(r), mesh);
  const double volume = t.volume / (4.0 / 3.0 * M_PI * r * r * r) - 1.0;
  std::printf(
      "apss sphere: mesh->exact mean %.4f max %.3f rho, exact->mesh mean %.4f max %.3f rho, volume %+.3f%%\n",
      to_mean, to_max, from.mean / kRho, from.max / kRho, 100.0 * volume);
  // Measured: 0.0079 / 0.031 and 0.0087 / 0.029 rho, volume -0.44%. APSS fits spheres exactly; what
  // is left is the grid's: flat triangles across cells of 0.5 rho cut the sphere's chords, c^2 / (8 R)
  // = 0.006 rho inside.
  EXPECT_LT(to_mean, 0.012);
  EXPECT_LT(to_max, 0.05);
  EXPECT_LT(from.mean / kRho, 0.012);
  EXPECT_LT(from.max / kRho, 0.05);
  EXPECT_LT(std::abs(volume), 0.007);
}

// IMLS averages tangent planes: on a sphere of radius R it lies about h^2 / (4R) outside, with h the
// Gaussian's width (0.75 here: 0.018 spacings). Measured 0.026.
TEST(BandSurface, ImlsSphereBulgesByItsKnownBias) {
  const double r = 8.0, h = 0.5 * kRho;
  const SurfaceMesh mesh = band(test::sampled_ball(r), {.rho = kRho, .method = SurfaceMethod::imls});
  const MeshTopology t = inspect_mesh(mesh);
  EXPECT_TRUE(t.manifold());
  EXPECT_EQ(t.components, 1u);
  double mean = 0.0;
  const auto points = test::sample_points(mesh, 20000);
  for (const auto& p : points) mean += (radius(p) - r) / static_cast<double>(points.size());
  std::printf("imls sphere: mean signed distance %.4f (h^2 / 4R = %.4f)\n", mean, h * h / (4.0 * r));
  EXPECT_GT(mean, 0.5 * h * h / (4.0 * r));
  EXPECT_LT(mean, 2.0 * h * h / (4.0 * r));
}

// A ball with a spherical hole: two closed components, the cavity's facing into the hole.
TEST(BandSurface, CavityIsItsOwnInwardComponent) {
  const double r = 9.0, hole = 4.5;
  const SurfaceMesh mesh = band(test::sampled_ball(r, hole));
  const MeshTopology t = inspect_mesh(mesh);
  EXPECT_TRUE(t.manifold());
  EXPECT_EQ(t.components, 2u);
  EXPECT_EQ(t.euler_characteristic, 4);
  const double solid = 4.0 / 3.0 * M_PI * (r * r * r - hole * hole * hole);
  EXPECT_NEAR(t.volume / solid, 1.0, 0.005);
  const auto [mean, max] = errors(test::sample_points(mesh, 20000), [&](const auto& p) {
    return std::min(std::abs(radius(p) - r), std::abs(radius(p) - hole));
  });
  std::printf("apss cavity ball: mesh->exact mean %.4f max %.3f rho\n", mean, max);
  EXPECT_LT(mean, 0.015);  // measured 0.0084
  EXPECT_LT(max, 0.08);    // measured 0.045
}

// Distance from p to the surface of the box [0, a] x [0, b] x [0, c].
double box_distance(const std::array<double, 3>& p, const double size[3]) {
  double outside = 0.0, inside = 1e300;
  for (int k = 0; k < 3; ++k) {
    const double g = std::max(-p[k], p[k] - size[k]);
    if (g > 0) outside += g * g;
    inside = std::min(inside, -g);
  }
  return outside > 0 ? std::sqrt(outside) : inside;
}

// A lattice box: flat faces are met exactly (the fitted spheres of a plane are planes); edges and
// corners are rounded over about one kernel width.
TEST(BandSurface, BoxFacesAndRoundedEdges) {
  const double size[3] = {15, 11, 9}, rho = 2.0;
  const SurfaceMesh mesh = band(test::lattice_box(16, 12, 10), {.rho = rho});
  const MeshTopology t = inspect_mesh(mesh);
  EXPECT_TRUE(t.manifold());
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.euler_characteristic, 2);
  const auto points = test::sample_points(mesh, 20000);
  double faces_mean = 0.0, faces_max = 0.0, all_max = 0.0;
  std::size_t on_faces = 0;
  for (const auto& p : points) {
    const double d = std::abs(box_distance(p, size)) / rho;
    all_max = std::max(all_max, d);
    int near = 0;  // edges within 2 rho
    for (int k = 0; k < 3; ++k) near += std::min(p[k], size[k] - p[k]) < 2.0 * rho;
    if (near <= 1) faces_mean += d, faces_max = std::max(faces_max, d), ++on_faces;
  }
  faces_mean /= static_cast<double>(on_faces);
  const double volume = t.volume / (size[0] * size[1] * size[2]) - 1.0;
  std::printf("apss box: faces mean %.5f max %.4f rho, all max %.3f rho, volume %+.3f%%\n", faces_mean,
              faces_max, all_max, 100.0 * volume);
  // Measured: faces 0.0019 / 0.0046, all 0.25 rho (the corners), volume -0.35%.
  EXPECT_LT(faces_mean, 0.005);
  EXPECT_LT(faces_max, 0.03);
  EXPECT_LT(all_max, 0.35);
  EXPECT_LT(std::abs(volume), 0.02);
}

// Two droplets far apart: two closed components; one of them alone gives the same triangles (moved
// by a whole number of grid cells, 28 x 0.75).
TEST(BandSurface, DropletsAreTheirOwnComponents) {
  test::Solid one = test::sampled_ball(3.0), two = one;
  for (std::size_t i = 0; i < one.coordinates.size(); i += 3)
    two.add(one.coordinates[i] + 21.0, one.coordinates[i + 1], one.coordinates[i + 2],
            one.is_boundary[i / 3]);
  const MeshTopology a = inspect_mesh(band(one)), b = inspect_mesh(band(two));
  EXPECT_TRUE(b.manifold());
  EXPECT_EQ(b.components, 2u);
  EXPECT_EQ(b.triangles, 2 * a.triangles);
  EXPECT_NEAR(b.volume, 2.0 * a.volume, 1e-9 * a.volume);
}

TEST(BandSurface, ThreadCountChangesNoBit) {
  const test::Solid ball = test::sampled_ball(7.0, 3.0);
  const SurfaceMesh one = band(ball, {.rho = kRho, .threads = 1});
  for (int threads : {2, 3, 7}) {
    const SurfaceMesh other = band(ball, {.rho = kRho, .threads = threads});
    EXPECT_EQ(other.vertices, one.vertices) << threads << " threads";
    EXPECT_EQ(other.triangles, one.triangles) << threads << " threads";
  }
}

// A sampled ball moved by 10 on each axis: its particles, and its boundary particles with their normals.
struct MovedBall {
  std::vector<Vec<3>> points, normals, particles;
};
MovedBall moved_ball() {
  const test::Solid ball = test::sampled_ball(6.0, 2.5);
  MovedBall b;
  const std::vector<double> n = boundary_normals(ball.coordinates, 3, ball.is_boundary, {.rho = kRho});
  for (std::size_t i = 0; i < ball.is_boundary.size(); ++i) {
    const Vec<3> p = {ball.coordinates[3 * i] + 10.0, ball.coordinates[3 * i + 1] + 10.0,
                      ball.coordinates[3 * i + 2] + 10.0};
    b.particles.push_back(p);
    if (ball.is_boundary[i])
      b.points.push_back(p), b.normals.push_back({n[3 * i], n[3 * i + 1], n[3 * i + 2]});
  }
  return b;
}

// The coarse-to-fine skip leaves every vertex of a crossed edge computed: the same mesh as computing
// the field at every vertex of the band.
TEST(BandSurface, CoarseSkipChangesNoTriangle) {
  auto [points, normals, particles] = moved_ball();
  surface::ImplicitSettings s{.rho = kRho, .h = 0.75, .band = kRho, .cell = 0.75, .threads = 2};
  std::size_t skipping = 0, every = 0;
  const SurfaceMesh fast = surface::implicit_surface(points, normals, {}, {}, particles, s, &skipping);
  s.lipschitz = 0.0;
  const SurfaceMesh full = surface::implicit_surface(points, normals, {}, {}, particles, s, &every);
  EXPECT_EQ(fast.vertices, full.vertices);
  EXPECT_EQ(fast.triangles, full.triangles);
  std::printf("coarse skip: %zu of %zu values computed\n", skipping, every);
  EXPECT_LT(skipping, every * 3 / 4);  // the skip saves work
}

// The form that takes the particles' grid frees it once the field is computed, and gives the same mesh.
TEST(BandSurface, GridFreedAfterTheFieldGivesTheSameMesh) {
  auto [points, normals, particles] = moved_ball();
  const surface::ImplicitSettings s{.rho = kRho, .h = 0.75, .band = kRho, .cell = 0.75, .threads = 2};
  SparseGrid<3> grid;
  grid.build(particles, Vec<3>{}, s.rho, s.threads);
  const SurfaceMesh kept = surface::implicit_surface(points, normals, {}, {}, grid, s);
  const SurfaceMesh freed = surface::implicit_surface(points, normals, {}, {}, std::move(grid), s);
  EXPECT_GT(kept.triangle_count(), 1000u);
  EXPECT_EQ(freed.vertices, kept.vertices);
  EXPECT_EQ(freed.triangles, kept.triangles);
  EXPECT_EQ(grid.point_count(), 0u);  // NOLINT(bugprone-use-after-move): what the move left is the point
}

// Beyond the band (no point within it) a vertex's value is a sign: 2 band inside, where a particle
// lies within rho of it, -2 band outside. Every vertex of every block against a brute-force search
// (the coarse skip off, so that each vertex has its own value).
TEST(BandSurface, SignsBeyondTheBandAreWhetherAParticleLiesWithinRho) {
  auto [points, normals, particles] = moved_ball();
  // Stray particles outside the ball, none of them a point of the fits: beyond the band their reach
  // of rho alone decides the sign.
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), shell(7.5, 9.5);
  for (int k = 0; k < 400; ++k) {
    Vec<3> d = {unit(random), unit(random), unit(random)};
    const double r = std::sqrt(squared_norm<3>(d));
    if (!(r > 0.1 && r <= 1.0)) continue;
    const double at = shell(random) / r;
    particles.push_back({10.0 + at * d[0], 10.0 + at * d[1], 10.0 + at * d[2]});
  }
  const surface::ImplicitSettings s{
      .rho = kRho, .h = 0.75, .band = kRho, .cell = 0.75, .threads = 2, .lipschitz = 0.0};
  SparseGrid<3> grid;
  grid.build(particles, Vec<3>{}, s.rho, s.threads);
  const surface::BlockField field =
      surface::band_field(points, normals, {}, {}, grid, s, surface::band_blocks(points, {}, {}, s));
  auto nearest = [](const std::vector<Vec<3>>& set, const Vec<3>& x) {
    double d2 = INFINITY;
    for (const Vec<3>& q : set) d2 = std::min(d2, squared_distance<3>(q, x));
    return std::sqrt(d2);
  };
  constexpr int E = surface::BlockField::edge;
  std::size_t inside = 0, outside = 0;
  for (std::size_t b = 0; b < field.block_count(); ++b)
    for (int i = 0; i < E * E * E; ++i) {
      const CellCoord<3> v = {E * field.block(b)[0] + i % E, E * field.block(b)[1] + i / E % E,
                              E * field.block(b)[2] + i / (E * E)};
      const Vec<3> x = field.position(v);
      const double to_points = nearest(points, x), to_particles = nearest(particles, x);
      // Ties with rounding left out: the band's and rho's edges.
      if (to_points <= s.band + 1e-9 || std::abs(to_particles - s.rho) < 1e-9) continue;
      const bool near = to_particles < s.rho;
      ASSERT_EQ(field.values(b)[i], near ? 2.0 * s.band : -2.0 * s.band)
          << x[0] << " " << x[1] << " " << x[2];
      ++(near ? inside : outside);
    }
  std::printf("beyond the band: %zu vertices inside, %zu outside\n", inside, outside);
  EXPECT_GT(inside, 100u);
  EXPECT_GT(outside, 100u);
}

TEST(BandSurface, OptionErrors) {
  const test::Solid ball = test::sampled_ball(4.0);
  const std::vector<double> n = boundary_normals(ball.coordinates, 3, ball.is_boundary, {.rho = kRho});
  auto expect = [&](const SurfaceOptions& o, const char* part) {
    try {
      reconstruct_surface(ball.coordinates, 3, ball.is_boundary, n, o);
      ADD_FAILURE() << "no error for " << part;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  expect({.rho = kRho, .band_radius = 0.5 * kRho}, "band_radius");                 // below rho
  expect({.rho = kRho, .kernel_radius = 0.4, .band_radius = 1.5}, "band_radius");  // beyond 3h
  expect({.rho = kRho, .kernel_radius = -1.0}, "kernel_radius");
  expect({.rho = kRho, .cell_size = 0.01}, "cell_size");
  expect({.rho = kRho, .offset = 2.0}, "offset");
  expect({.rho = kRho, .method = static_cast<SurfaceMethod>(7)}, "unknown surface method");
}

}  // namespace
}  // namespace brink

namespace brink {
namespace {

// A field's value near a box (Local, which scans the points near the part of the box holding x)
// against its value searched in the whole grid: the same points in the same order, so the same bits,
// inside the box and on its faces (where a block's grid vertices lie). Each block's Local takes the
// arrays that the one before gave back, so anything left in them would show here.
template <class Field>
void expect_local_values_match(const Field& field, double spacing) {
  std::size_t compared = 0;
  for (int b = 0; b < 40; ++b) {
    const Vec<3> lo{6.0 + 1.7 * (b % 5) - 0.3 * b, 2.0 + 0.9 * (b % 7), 6.0 + 0.25 * b};
    const Vec<3> hi = lo + Vec<3>{8.0 * spacing, 8.0 * spacing, 8.0 * spacing};
    const auto local = field.local(lo, hi);
    for (int z = 0; z <= 8; ++z)
      for (int y = 0; y <= 8; ++y)
        for (int x = 0; x <= 8; ++x) {
          const Vec<3> p = lo + Vec<3>{spacing * x, spacing * y, spacing * z};
          const double a = local(p), e = field(p);
          if (std::isnan(e)) {
            EXPECT_TRUE(std::isnan(a));
          } else {
            EXPECT_EQ(a, e) << "block " << b << " at " << x << " " << y << " " << z;
            ++compared;
          }
        }
  }
  EXPECT_GT(compared, 1000u);
}

TEST(BandField, ValuesNearABoxAreTheFieldsToTheBit) {
  // Points on a sphere of radius 6 around (12, 12, 12), outward normals.
  std::vector<Vec<3>> points, normals;
  for (const auto& p : sphere_points(6.0)) {
    const double r = radius(p);
    normals.push_back({p[0] / r, p[1] / r, p[2] / r});
    points.push_back({p[0] + 12.0, p[1] + 12.0, p[2] + 12.0});
  }
  expect_local_values_match(implicit::ApssField<3>(points, normals, 0.75, 0.0, 1.5, 1), 0.75);
  expect_local_values_match(implicit::ImlsField<3>(points, normals, 0.75, 0.1, 1.5, 2), 0.75);
}

}  // namespace
}  // namespace brink
