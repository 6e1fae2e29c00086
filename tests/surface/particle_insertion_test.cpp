// SurfaceOptions::particle_vertices on solids with sharp edges, whose edges carry boundary particles:
// a lattice box and a cylinder (the rims of its caps). The grid (rho / 2) chamfers the edges; with the
// particles inserted the mesh must come closer to the exact edges and to the particles, and stay a
// mesh every checker accepts (closed, manifold, Euler 2, no angle under 5 degrees, no crossing by
// CGAL's exact test), the same for any thread count. Then the bundled bunny, as `brink reconstruct`
// makes it.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "brink/io.hpp"
#include "brink/method.hpp"
#include "brink/normals.hpp"
#include "brink/surface.hpp"
#include "crease_checks.hpp"
#include "mesh_distance.hpp"
#include "sampled_solids.hpp"

namespace brink {
namespace {

using test::boundary_points;
using test::expect_accepted;
using test::Gain;
using test::Points;

SurfaceMesh surface(const test::Solid& s, double rho, double particle_vertices, int threads = 2) {
  return test::solid_surface(s, {.rho = rho, .particle_vertices = particle_vertices, .threads = threads});
}

// The solid's surface with and without the particles inserted: the largest distances of the exact
// edge points and of the boundary particles to each.
Gain measure(const char* what, const test::Solid& s, const Points& edges, double rho) {
  const SurfaceMesh off = surface(s, rho, 0.0), on = surface(s, rho, 0.1);
  expect_accepted(on);
  EXPECT_EQ(surface(s, rho, 0.1, 1).vertices, on.vertices);  // any thread count: the same mesh
  EXPECT_EQ(surface(s, rho, 0.1, 3).triangles, on.triangles);
  return test::crease_gain(what, s, edges, off, on, rho);
}

constexpr double kRho = 1.5;

TEST(ParticleVertices, BoxEdgesComeCloser) {
  const test::Solid box = test::lattice_box(12, 10, 8);
  const std::array<double, 3> size = {11, 9, 7};
  const Gain g = measure("box", box, test::box_edges(size), kRho);
  // Measured: edges 0.389 -> 0.299 rho (the particles on them the same), 77 vertices inserted.
  EXPECT_LT(g.particle_on, g.particle_off);
  EXPECT_LT(g.edge_on, g.edge_off);
  EXPECT_LT(g.edge_on, 0.32);
}

TEST(ParticleVertices, CylinderRimsComeCloser) {
  constexpr double r = 5.0, h = 8.0;
  const test::Solid cylinder = test::sampled_cylinder(r, h);
  const Gain g = measure("cylinder", cylinder, test::cylinder_rims(r, h), kRho);
  // Measured: rims 0.303 -> 0.264 rho, the boundary particles 0.284 -> 0.159 rho.
  EXPECT_LT(g.particle_on, g.particle_off);
  EXPECT_LT(g.edge_on, g.edge_off);
  EXPECT_LT(g.edge_on, 0.28);
  EXPECT_LT(g.particle_on, 0.2);
}

TEST(ParticleVertices, BundledBunnyStaysAccepted) {
  const char* root = std::getenv("BRINK_SOURCE_DIR");
  const auto data =
      io::read_particles(std::filesystem::path(root ? root : ".") / "data/bunny_volume_14k.ply");
  constexpr double rho = 0.30269443325815193;
  const std::vector<std::uint8_t> flags =
      find_boundary(data.coordinates, 3, default_options(Method::hpr, rho)).is_boundary;
  test::Solid s{data.coordinates, flags};
  const SurfaceMesh off = surface(s, rho, 0.0), on = surface(s, rho, 0.1);
  expect_accepted(on);
  const Points particles = boundary_points(s);
  const double before = test::distances(particles, off).max / rho,
               after = test::distances(particles, on).max / rho;
  std::printf("bunny 14k: boundary particles -> mesh max %.3f -> %.3f rho, %zu -> %zu vertices\n", before,
              after, off.vertex_count(), on.vertex_count());
  // Measured 0.353 -> 0.267 rho.
  EXPECT_LT(after, before);
  EXPECT_LT(after, 0.3);
}

}  // namespace
}  // namespace brink
