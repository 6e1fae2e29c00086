// SurfaceOptions::particle_pull on solids whose surface is known exactly and has sharp edges (a
// lattice box, a cylinder: the fits round their edges off, the mesh passes inside the particles on
// them): pulled onto the boundary particles, the mesh must come closer to the exact edges and to the
// particles, stay a mesh every checker accepts, and be the same for any thread count. A flagged
// particle below a face (a detector's false positive) must not dent it. Then the bundled bunny.
#include "surface/particle_pull.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <vector>

#include "brink/io.hpp"
#include "brink/method.hpp"
#include "brink/normals.hpp"
#include "brink/surface.hpp"
#include "crease_checks.hpp"
#include "mesh_distance.hpp"
#include "sampled_solids.hpp"
#include "winding_number.hpp"

namespace brink {
namespace {

using test::boundary_points;
using test::expect_accepted;
using test::Gain;
using test::Points;
constexpr double kRho = 1.5;

SurfaceMesh surface(const test::Solid& s, double rho, bool pull, int threads = 2) {
  return test::solid_surface(s, {.rho = rho, .particle_pull = pull, .threads = threads});
}

// The largest distances of the exact edge points and of the boundary particles to the mesh, without
// and with the pull; the pulled mesh accepted by the checkers and the same at 1, 2 and 3 threads.
Gain measure(const char* what, const test::Solid& s, const Points& edges) {
  const SurfaceMesh off = surface(s, kRho, false), on = surface(s, kRho, true);
  expect_accepted(on);
  EXPECT_EQ(surface(s, kRho, true, 1).vertices, on.vertices);
  EXPECT_EQ(surface(s, kRho, true, 3).vertices, on.vertices);
  EXPECT_EQ(on.triangles, off.triangles);  // only the vertices move
  return test::crease_gain(what, s, edges, off, on, kRho);
}

double largest_to_box(const SurfaceMesh& mesh, const std::array<double, 3>& size) {
  double m = 0.0;
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v)
    m = std::max(m, test::box_distance(&mesh.vertices[3 * v], size));
  return m;
}

TEST(ParticlePull, BoxEdgesComeCloser) {
  const test::Solid box = test::lattice_box(12, 10, 8);
  const std::array<double, 3> size = {11, 9, 7};
  const Gain g = measure("box", box, test::box_edges(size));
  // Measured: edges 0.389 -> 0.082 rho, the particles 0.389 -> 0.019 rho.
  EXPECT_LT(g.edge_on, g.edge_off);
  EXPECT_LT(g.edge_on, 0.15);
  EXPECT_LT(g.particle_on, 0.12);
  // The faces next to an edge lean out a little (its particles' pull reaches them): measured, the
  // vertices 0.197 -> 0.198 rho from the exact box at most, the volume +1.3 % of the box's.
  const SurfaceMesh pulled = surface(box, kRho, true);
  const double off = largest_to_box(surface(box, kRho, false), size) / kRho;
  const double on = largest_to_box(pulled, size) / kRho;
  const double volume = inspect_mesh(pulled, {.self_intersections = false}).volume;
  std::printf("box: mesh vertices -> exact box max %.3f -> %.3f rho, volume %+.3f%% of the box's\n", off, on,
              100.0 * (volume / (size[0] * size[1] * size[2]) - 1.0));
  EXPECT_LT(on, off + 0.03);
}

TEST(ParticlePull, CylinderRimsComeCloser) {
  constexpr double r = 5.0, h = 8.0;
  const Gain g = measure("cylinder", test::sampled_cylinder(r, h), test::cylinder_rims(r, h));
  // Measured: rims 0.305 -> 0.199 rho, the particles 0.284 -> 0.064 rho.
  EXPECT_LT(g.edge_on, g.edge_off);
  EXPECT_LT(g.edge_on, 0.23);
  EXPECT_LT(g.particle_on, 0.1);
}

// One interior particle of a lattice box, a spacing below its top face (0.67 rho), flagged: the fits
// give it little weight, but pulled onto every flagged particle the face would dent by 0.67 rho
// there. The median of the feet near it holds the face: the exact face within a few hundredths of rho
// of the mesh, as without the pull.
TEST(ParticlePull, AFalsePositiveDoesNotDentTheFace) {
  test::Solid box = test::lattice_box(12, 12, 8);
  const std::size_t below = (6 * 12 + 6) * 12 + 5;  // (5, 6, 6): z = 6, under the top face z = 7
  ASSERT_EQ(box.coordinates[3 * below + 2], 6.0);
  box.is_boundary[below] = 1;
  Points face;
  for (double x = 3.0; x <= 8.0; x += 0.1)
    for (double y = 3.0; y <= 9.0; y += 0.1) face.push_back({x, y, 7.0});
  const double off = test::distances(face, surface(box, kRho, false)).max / kRho;
  const double on = test::distances(face, surface(box, kRho, true)).max / kRho;
  std::printf("box with a flagged particle below its top face: face -> mesh max %.3f -> %.3f rho\n", off, on);
  EXPECT_LT(on, std::max(0.05, 1.5 * off));
}

// The pull leaves the unflagged particles inside that were inside (ParticlePullOptions::inside_reach).
// A lattice box's top face, and one point that pulls it with nothing to cut its pull (the median of
// its own foot alone, no exposure test), half a spacing under the face between four of its particles:
// the face dents towards it, past a point a fifth of a spacing under the face above it. Without the
// guard that point ends outside (the case must provoke it); with it, inside, and the dent elsewhere
// stays (other vertices still move); at 1 and 3 threads the same mesh.
TEST(ParticlePull, InsideParticlesStayInside) {
  const test::Solid box = test::lattice_box(12, 12, 8);
  const SurfaceMesh contoured = surface(box, kRho, false);
  surface::PullPoints points;
  for (std::size_t i = 0; i < box.is_boundary.size(); ++i)
    if (box.is_boundary[i])
      points.surface.insert(points.surface.end(), &box.coordinates[3 * i], &box.coordinates[3 * i + 3]);
  points.surface.insert(points.surface.end(), {5.5, 5.5, 6.5});
  const double kept[3] = {5.5, 5.5, 6.8};
  points.inside.assign(kept, kept + 3);
  surface::ParticlePullOptions o{.width = 0.35 * kRho,
                                 .reach = 0.6 * kRho,
                                 .near_reach = 0.5 * kRho,
                                 .median_radius = 1e-9,
                                 .exposure_reach = 0.0};
  SurfaceMesh free = contoured;
  surface::pull_to_particles(free, points, o, 2);
  o.inside_reach = 0.6 * kRho;
  SurfaceMesh guarded = contoured;
  const surface::ParticlePullStats stats = surface::pull_to_particles(guarded, points, o, 2);
  const double depth =
      [&] {  // how far the guarded face dents: its lowest vertex over the top face's inner part
        double lowest = 7.0;
        for (std::size_t v = 0; v < guarded.vertex_count(); ++v) {
          const double* p = &guarded.vertices[3 * v];
          if (p[2] > 6.0 && std::abs(p[0] - 5.5) < 3.0 && std::abs(p[1] - 5.5) < 3.0)
            lowest = std::min(lowest, p[2]);
        }
        return (7.0 - lowest) / kRho;
      }();
  std::printf(
      "pulled under the top face: the point 0.13 rho under it: winding %.2f without the guard, %.2f with "
      "it (%zu refusals); the face dents by %.3f rho\n",
      test::winding_number(free, kept), test::winding_number(guarded, kept), stats.kept_inside, depth);
  ASSERT_GT(test::winding_number(contoured, kept), 0.5);  // inside before the pull
  EXPECT_LT(test::winding_number(free, kept), 0.5);
  EXPECT_GT(test::winding_number(guarded, kept), 0.5);
  EXPECT_GT(stats.kept_inside, 0u);
  EXPECT_GT(depth, 0.05);
  expect_accepted(guarded);
  for (const int threads : {1, 3}) {
    SurfaceMesh again = contoured;
    surface::pull_to_particles(again, points, o, threads);
    EXPECT_EQ(again.vertices, guarded.vertices) << threads << " threads";
  }
}

TEST(ParticlePull, BundledBunnyStaysAccepted) {
  const char* root = std::getenv("BRINK_SOURCE_DIR");
  const auto data =
      io::read_particles(std::filesystem::path(root ? root : ".") / "data/bunny_volume_14k.ply");
  constexpr double rho = 0.30269443325815193;
  const std::vector<std::uint8_t> flags =
      find_boundary(data.coordinates, 3, default_options(Method::hpr, rho)).is_boundary;
  const test::Solid s{data.coordinates, flags};
  const SurfaceMesh off = surface(s, rho, false), on = surface(s, rho, true);
  expect_accepted(on);
  const Points particles = boundary_points(s);
  const test::DistanceStats before = test::distances(particles, off), after = test::distances(particles, on);
  std::printf("bunny 14k: boundary particles -> mesh mean %.4f -> %.4f, max %.3f -> %.3f rho\n",
              before.mean / rho, after.mean / rho, before.max / rho, after.max / rho);
  // Measured: mean 0.0181 -> 0.0052, max 0.354 -> 0.144 rho.
  EXPECT_LT(after.mean, 0.7 * before.mean);
  EXPECT_LT(after.max, 0.2);
}

}  // namespace
}  // namespace brink
