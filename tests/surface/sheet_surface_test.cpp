// One-particle-thick sheets (the thin front of a dam break) under the band surface: a sheet alone and
// a sheet sticking out of a block must come out as one closed, manifold envelope without holes (Euler
// characteristic 2) that holds every particle, about one spacing thick; so must a slab two particles
// thick, alone or on a block (its thin parts get the envelope too); and volumes must have no sheet
// particle at all.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <optional>
#include <random>
#include <string>

#include "brink/detect.hpp"
#include "brink/surface.hpp"
#include "mesh_distance.hpp"
#include "sampled_solids.hpp"
#include "winding_number.hpp"

namespace brink {
namespace {

constexpr double kRho = 1.5;  // the spacing is 1

SurfaceMesh band(const test::Solid& s, SurfaceStats* stats = nullptr, int threads = 0) {
  return test::solid_surface(s, {.rho = kRho, .threads = threads}, stats);
}

// How many of the particles flagged `which` lie outside the mesh (the others may lie on it).
std::size_t outside(const SurfaceMesh& m, const test::Solid& s, const std::vector<std::uint8_t>& which) {
  std::size_t count = 0;
  for (std::size_t i = 0; i < which.size(); ++i)
    count += which[i] && test::winding_number(m, &s.coordinates[3 * i]) < 0.5;
  return count;
}

void expect_one_closed_sphere(const SurfaceMesh& mesh) {
  const MeshTopology t = inspect_mesh(mesh);
  EXPECT_TRUE(t.closed());
  EXPECT_TRUE(t.manifold());
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.euler_characteristic, 2);  // no hole through the sheet, no pocket inside it
}

// A spherical cap of radius 8 at spacing 1 (Fibonacci points), one particle thick, every particle on
// the boundary: a film with nothing behind it.
test::Solid cap() {
  test::Solid sphere, cap;
  test::add_sphere(sphere, 8.0, 1.0);
  for (std::size_t i = 0; i < sphere.coordinates.size(); i += 3)
    if (sphere.coordinates[i + 2] > 2.0)
      cap.add(sphere.coordinates[i], sphere.coordinates[i + 1], sphere.coordinates[i + 2], true);
  return cap;
}

TEST(SheetSurface, CurvedFilmIsOneClosedEnvelope) {
  const test::Solid film = cap();
  SurfaceStats stats;
  const SurfaceMesh mesh = band(film, &stats);
  expect_one_closed_sphere(mesh);
  const std::size_t n = film.is_boundary.size();
  EXPECT_EQ(stats.sheet_points, n);
  EXPECT_EQ(outside(mesh, film, film.is_boundary), 0u);
  // Two grid cells thick (0.75 spacings each, see implicit_surface.cpp): the film's volume is about its
  // particle count (area one each) times 1.5.
  const MeshTopology t = inspect_mesh(mesh);
  std::printf("film: %zu particles, volume %.1f, area %.1f\n", n, t.volume, t.area);
  EXPECT_NEAR(t.volume / static_cast<double>(n), 1.5, 0.15);
  // Its two sides lie a cell (0.75) from the particles, less the envelope's ripple between them (the
  // distance is to the nearest point of the envelope): measured mean 0.65, max 0.72.
  std::vector<std::array<double, 3>> particles;
  for (std::size_t i = 0; i < film.coordinates.size(); i += 3)
    particles.push_back({film.coordinates[i], film.coordinates[i + 1], film.coordinates[i + 2]});
  const test::DistanceStats d = test::distances(particles, mesh);
  std::printf("film: particles to the envelope mean %.3f max %.3f spacings\n", d.mean, d.max);
  EXPECT_NEAR(d.mean, 0.7, 0.1);
  EXPECT_LT(d.max, 0.85);
}

// A jittered lattice block of 8^3 particles with a sheet of 12 x 8 particles one particle thick sticking
// out of one face, at height z (4: the middle, 7: a lip going on from the top face), flagged by the
// detector: the front of a dam break. `in_sheet` marks the sheet's particles.
struct BlockWithSheet {
  test::Solid solid;
  std::vector<std::uint8_t> in_sheet;
};

BlockWithSheet block_with_sheet(double jitter, double z_sheet = 4.0) {
  BlockWithSheet b;
  test::Solid& s = b.solid;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  for (int z = 0; z < 8; ++z)
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 8; ++x) s.add(x + u(rng), y + u(rng), z + u(rng), false);
  b.in_sheet.assign(s.is_boundary.size(), 0);
  for (int y = 0; y < 8; ++y)
    for (int x = 8; x < 20; ++x) s.add(x + u(rng), y + u(rng), z_sheet + u(rng), false);
  b.in_sheet.resize(s.is_boundary.size(), 1);
  s.is_boundary = detect_boundary(s.coordinates, 3, {.rho = kRho}).is_boundary;
  return b;
}

TEST(SheetSurface, SheetOnABlockIsClosedWithoutHoles) {
  for (double z : {4.0, 7.0})
    for (double jitter : {0.0, 0.15}) {
      SCOPED_TRACE(testing::Message() << "sheet at z " << z << ", jitter " << jitter);
      const BlockWithSheet b = block_with_sheet(jitter, z);
      SurfaceStats stats;
      const SurfaceMesh mesh = band(b.solid, &stats);
      expect_one_closed_sphere(mesh);
      EXPECT_EQ(outside(mesh, b.solid, b.in_sheet), 0u);
      const MeshTopology t = inspect_mesh(mesh);
      std::printf("block with a sheet at z %.0f, jitter %.2f: %zu sheet particles, volume %.1f\n", z, jitter,
                  stats.sheet_points, t.volume);
      // The block's surface through its outer particles (7^3) and the sheet's 12 x 8 particles, each
      // of area 1 and two cells (1.5) thick.
      EXPECT_NEAR(t.volume, 343.0 + 96.0 * 1.5, 40.0);
      EXPECT_GE(stats.sheet_points, 60u);  // the sheet but its rows next to the block
      EXPECT_LE(stats.sheet_points, 96u);  // nothing of the block
    }
}

// A slab two particles thick (a lattice of 14 x 10 x 2, or 14 x 8 x 2 sticking out of the block of
// block_with_sheet: in the middle of a face, z = 3 and 4, or going on from its top, z = 6 and 7),
// jittered by `jitter`, flagged by the detector: the front of a dam break where it is two layers deep.
// Each layer has the other within rho on one side, so neither is a sheet one particle thick; the slab's
// particles from x = 10 on (more than 1.5 rho from the block's inside) are thin (sheets.hpp).
test::Solid two_layer_slab(double jitter, std::optional<double> z_on_block = std::nullopt) {
  test::Solid s;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  if (z_on_block)
    for (int z = 0; z < 8; ++z)
      for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) s.add(x + u(rng), y + u(rng), z + u(rng), false);
  const double x0 = z_on_block ? 8.0 : 0.0, z0 = z_on_block.value_or(0.0);
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < (z_on_block ? 8 : 10); ++y)
      for (int x = 0; x < 14; ++x) s.add(x0 + x + u(rng), y + u(rng), z0 + z + u(rng), false);
  s.is_boundary = detect_boundary(s.coordinates, 3, {.rho = kRho}).is_boundary;
  return s;
}

TEST(SheetSurface, TwoLayerSlabIsClosedWithoutHoles) {
  for (std::optional<double> z :
       {std::optional<double>{}, std::optional<double>{3.0}, std::optional<double>{6.0}})
    for (double jitter : {0.0, 0.15}) {
      SCOPED_TRACE(testing::Message() << "slab " << (z ? "on a block at z " + std::to_string(*z) : "alone")
                                      << ", jitter " << jitter);
      const test::Solid s = two_layer_slab(jitter, z);
      const std::size_t n = s.is_boundary.size();
      SurfaceStats stats;
      const SurfaceMesh mesh = band(s, &stats);
      expect_one_closed_sphere(mesh);
      EXPECT_EQ(stats.sheet_points, 0u);
      // The slab's particles away from the block lie inside its envelope. Next to the block the slab
      // has the fitted surface, which passes through its boundary particles and rounds the corners
      // where the slab's sides meet the block (as it rounds the block's own corners, whose particles
      // lie up to 0.5 spacings outside): there they lie inside or near the mesh.
      std::vector<std::uint8_t> away(n, 0);
      std::vector<std::array<double, 3>> near;
      for (std::size_t i = 0; i < n; ++i) {
        const double x = s.coordinates[3 * i];
        away[i] = x >= (z ? 10.0 : -1.0);
        if (!away[i] && x >= 7.5 && test::winding_number(mesh, &s.coordinates[3 * i]) < 0.5)
          near.push_back({x, s.coordinates[3 * i + 1], s.coordinates[3 * i + 2]});
      }
      EXPECT_EQ(outside(mesh, s, away), 0u);
      const double off = near.empty() ? 0.0 : test::distances(near, mesh).max;
      EXPECT_LT(off, 0.4);
      const MeshTopology t = inspect_mesh(mesh);
      std::printf(
          "two-layer slab %s, jitter %.2f: volume %.1f; %zu particles next to the block outside, "
          "by %.2f at most\n",
          z ? "on a block" : "alone", jitter, t.volume, near.size(), off);
      // Alone: between the particles' box (13 x 9 x 1) and that box grown by two cells (1.5) each way.
      if (!z) {
        EXPECT_GT(t.volume, 13.0 * 9.0 * 1.0);
        EXPECT_LT(t.volume, 16.0 * 12.0 * 4.0);
      }
    }
}

TEST(SheetSurface, VolumesHaveNoSheetParticles) {
  SurfaceStats stats;
  band(test::sampled_ball(8.0, 4.0), &stats);
  EXPECT_EQ(stats.sheet_points, 0u);
  band(test::lattice_box(10, 8, 6), &stats);
  EXPECT_EQ(stats.sheet_points, 0u);
}

TEST(SheetSurface, ThreadCountChangesNoBit) {
  for (const test::Solid& s : {block_with_sheet(0.15).solid, two_layer_slab(0.15, 6.0)}) {
    const SurfaceMesh one = band(s, nullptr, 1);
    for (int threads : {2, 5}) {
      const SurfaceMesh other = band(s, nullptr, threads);
      EXPECT_EQ(other.vertices, one.vertices) << threads << " threads";
      EXPECT_EQ(other.triangles, one.triangles) << threads << " threads";
    }
  }
}

}  // namespace
}  // namespace brink
