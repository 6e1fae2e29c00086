// Topology of the default surface against the particles' clusters (linked within 2 rho): one closed
// component per cluster, each of genus 0 (Euler characteristic 2), none lost and none spurious, and every
// particle inside the mesh (winding number). Clusters by brute force over all pairs.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <vector>

#include "brink/detect.hpp"
#include "brink/surface.hpp"
#include "mesh_distance.hpp"
#include "sampled_solids.hpp"
#include "surface/mesh_repair.hpp"
#include "surface/union_find.hpp"
#include "winding_number.hpp"

namespace brink {
namespace {

std::vector<std::uint32_t> brute_force_clusters(const std::vector<double>& xyz, double link,
                                                std::size_t& count) {
  const std::size_t n = xyz.size() / 3;
  surface::UnionFind sets(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      double d2 = 0.0;
      for (int k = 0; k < 3; ++k) d2 += (xyz[3 * i + k] - xyz[3 * j + k]) * (xyz[3 * i + k] - xyz[3 * j + k]);
      if (d2 <= link * link) sets.join(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j));
    }
  std::vector<std::uint32_t> label(n), index(n, UINT32_MAX);
  count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t root = sets.find(static_cast<std::uint32_t>(i));
    if (index[root] == UINT32_MAX) index[root] = static_cast<std::uint32_t>(count++);
    label[i] = index[root];
  }
  return label;
}

SurfaceMesh component_mesh(const SurfaceMesh& mesh, const std::vector<std::uint32_t>& component,
                           std::size_t c) {
  SurfaceMesh part = mesh;
  part.triangles.clear();
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
    if (component[t] == c)
      part.triangles.insert(part.triangles.end(), &mesh.triangles[3 * t], &mesh.triangles[3 * t + 3]);
  surface::remove_unused_vertices(part);
  return part;
}

// Reconstructs the solid's surface and checks it against its clusters at 2 rho.
void expect_one_sphere_per_cluster(const test::Solid& s, double rho) {
  const std::vector<double> n = boundary_normals(s.coordinates, 3, s.is_boundary, {.rho = rho});
  const SurfaceMesh mesh = reconstruct_surface(s.coordinates, 3, s.is_boundary, n, {.rho = rho});
  const MeshTopology whole = inspect_mesh(mesh);
  EXPECT_TRUE(whole.closed() && whole.manifold());
  std::size_t clusters = 0, components = 0;
  const std::vector<std::uint32_t> cluster = brute_force_clusters(s.coordinates, 2.0 * rho, clusters);
  const std::vector<std::uint32_t> component = surface::manifold_components(mesh, components);
  ASSERT_EQ(components, clusters);
  // Each cluster's particles all inside one component, and that component holds no other cluster's.
  std::vector<std::uint32_t> holder(clusters, UINT32_MAX), held(components, UINT32_MAX);
  for (std::size_t c = 0; c < components; ++c) {
    const SurfaceMesh part = component_mesh(mesh, component, c);
    const MeshTopology t = inspect_mesh(part);
    EXPECT_TRUE(t.closed() && t.manifold()) << "component " << c;
    EXPECT_EQ(t.euler_characteristic, 2) << "component " << c;  // a sphere: no handle, no cavity
    for (std::size_t i = 0; i < s.is_boundary.size(); ++i) {
      if (test::winding_number(part, &s.coordinates[3 * i]) < 0.5) continue;
      EXPECT_TRUE(held[c] == UINT32_MAX || held[c] == cluster[i])
          << "component " << c << " holds two clusters";
      EXPECT_TRUE(holder[cluster[i]] == UINT32_MAX || holder[cluster[i]] == c)
          << "cluster " << cluster[i] << " in two components";
      held[c] = cluster[i];
      holder[cluster[i]] = static_cast<std::uint32_t>(c);
    }
    EXPECT_NE(held[c], UINT32_MAX) << "component " << c << " holds no particle";
  }
  // Every cluster held, and every particle inside: the fits pass through a volume's boundary particles,
  // which may lie on the surface, and round a cube's corners (the corner particles 0.29 to 0.49 rho
  // outside on these blocks).
  for (std::size_t c = 0; c < clusters; ++c) EXPECT_NE(holder[c], UINT32_MAX) << "cluster " << c << " lost";
  std::size_t interior_outside = 0;
  std::vector<std::array<double, 3>> boundary_outside;
  for (std::size_t i = 0; i < s.is_boundary.size(); ++i) {
    const double* p = &s.coordinates[3 * i];
    if (test::winding_number(mesh, p) >= 0.5) continue;
    if (s.is_boundary[i])
      boundary_outside.push_back({p[0], p[1], p[2]});
    else
      ++interior_outside;
  }
  EXPECT_EQ(interior_outside, 0u);
  if (!boundary_outside.empty()) {
    EXPECT_LE(test::distances(boundary_outside, mesh).max, 0.55 * rho);
  }
}

void add_block(test::Solid& s, int side, std::mt19937& rng, double jitter) {
  std::uniform_real_distribution<double> u(-jitter, jitter);
  for (int z = 0; z < side; ++z)
    for (int y = 0; y < side; ++y)
      for (int x = 0; x < side; ++x) s.add(x + u(rng), y + u(rng), z + u(rng), false);
}

// The reproducer: a one-particle droplet 2-3 rho from a block got a normal (its neighbour lies
// within the normals' reach, 3 rho), missed the droplet path, and its open cap was cleaned away.
TEST(ClusterTopology, OneParticleTwoToThreeRhoAboveABlock) {
  constexpr double kRho = 1.5;  // the spacing is 1
  for (double gap : {2.05, 2.2, 2.5, 2.9, 3.5}) {
    SCOPED_TRACE(testing::Message() << "gap " << gap << " rho");
    test::Solid s;
    std::mt19937 rng(3);
    add_block(s, 8, rng, 0.0);
    s.add(3.5, 3.2, 7.0 + gap * kRho, false);
    s.is_boundary = detect_boundary(s.coordinates, 3, {.rho = kRho}).is_boundary;
    ASSERT_TRUE(s.is_boundary.back());
    expect_one_sphere_per_cluster(s, kRho);
  }
}

// A splash: a pool and droplets of 1 to 20 particles, each a random walk of steps of 0.6 to 1.6 rho,
// at least 2.5 rho from each other and the pool (scripts/surfaces/splash.py makes larger ones).
TEST(ClusterTopology, SplashOfDropletsOfOneToTwentyParticles) {
  constexpr double kRho = 1.3;
  for (unsigned seed : {1u, 2u}) {
    SCOPED_TRACE(testing::Message() << "seed " << seed);
    std::mt19937 rng(seed);
    test::Solid s;
    add_block(s, 10, rng, 0.15);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::normal_distribution<double> gauss;
    for (int placed = 0; placed < 30;) {
      const int size = 1 + static_cast<int>(unit(rng) * 20.0) % 20;
      std::vector<std::array<double, 3>> d{
          {-4.0 + 18.0 * unit(rng), -4.0 + 18.0 * unit(rng), 12.0 + 14.0 * unit(rng)}};
      while (static_cast<int>(d.size()) < size) {
        const std::array<double, 3> from = d[static_cast<std::size_t>(unit(rng) * d.size()) % d.size()];
        std::array<double, 3> step{gauss(rng), gauss(rng), gauss(rng)};
        const double length = std::hypot(step[0], step[1], step[2]), to = (0.6 + unit(rng)) * kRho;
        std::array<double, 3> c;
        for (int k = 0; k < 3; ++k) c[k] = from[k] + step[k] * to / length;
        bool apart = true;
        for (const auto& p : d) apart = apart && std::hypot(c[0] - p[0], c[1] - p[1], c[2] - p[2]) >= 0.6;
        if (apart) d.push_back(c);
      }
      bool clear = true;
      for (const auto& p : d)
        for (std::size_t i = 0; i < s.is_boundary.size() && clear; ++i) {
          const double* q = &s.coordinates[3 * i];
          clear = std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]) >= 2.5 * kRho;
        }
      if (!clear) continue;
      for (const auto& p : d) s.add(p[0], p[1], p[2], false);
      ++placed;
    }
    s.is_boundary = detect_boundary(s.coordinates, 3, {.rho = kRho}).is_boundary;
    expect_one_sphere_per_cluster(s, kRho);
  }
}

}  // namespace
}  // namespace brink
