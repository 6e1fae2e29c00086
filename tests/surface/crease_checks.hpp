// For the tests of the passes that bring a mesh to the sharp edges the grid chamfers (particle
// insertion, the pull onto the particles): the sampled solids' exact creases (a box's edges, a
// cylinder's rims), their boundary particles, and what every edited mesh must pass.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "brink/surface.hpp"
#include "mesh_distance.hpp"
#include "sampled_solids.hpp"

namespace brink::test {

using Points = std::vector<std::array<double, 3>>;

// The largest distances, without and with the pass, of the creases' points and of the boundary
// particles to the mesh (in rho).
struct Gain {
  double edge_off, edge_on, particle_off, particle_on;
};

inline Points boundary_points(const Solid& s) {
  Points out;
  for (std::size_t i = 0; i < s.is_boundary.size(); ++i)
    if (s.is_boundary[i])
      out.push_back({s.coordinates[3 * i], s.coordinates[3 * i + 1], s.coordinates[3 * i + 2]});
  return out;
}

// The 12 edges of the box [0, size], a point every 0.05.
inline Points box_edges(const std::array<double, 3>& size) {
  Points edges;
  for (int axis = 0; axis < 3; ++axis)
    for (int corner = 0; corner < 4; ++corner)
      for (double t = 0.0; t <= size[axis] + 1e-9; t += 0.05) {
        std::array<double, 3> p;
        p[axis] = t;
        p[(axis + 1) % 3] = (corner & 1) ? size[(axis + 1) % 3] : 0.0;
        p[(axis + 2) % 3] = (corner & 2) ? size[(axis + 2) % 3] : 0.0;
        edges.push_back(p);
      }
  return edges;
}

// The two rims of the cylinder of radius r from z = 0 to z = h, 2,000 points each.
inline Points cylinder_rims(double r, double h) {
  Points rims;
  for (int i = 0; i < 2000; ++i) {
    const double a = 2.0 * M_PI * i / 2000;
    rims.push_back({r * std::cos(a), r * std::sin(a), 0.0});
    rims.push_back({r * std::cos(a), r * std::sin(a), h});
  }
  return rims;
}

// The gain of a pass on solid s (`off` without it, `on` with it), printed with the volume change and
// the smallest angle.
inline Gain crease_gain(const char* what, const Solid& s, const Points& creases, const SurfaceMesh& off,
                        const SurfaceMesh& on, double rho) {
  const Points particles = boundary_points(s);
  const Gain g = {distances(creases, off).max / rho, distances(creases, on).max / rho,
                  distances(particles, off).max / rho, distances(particles, on).max / rho};
  const MeshTopology t_off = inspect_mesh(off, {.self_intersections = false});
  const MeshTopology t_on = inspect_mesh(on, {.self_intersections = false});
  std::printf(
      "%s: edges -> mesh max %.3f -> %.3f rho, boundary particles -> mesh max %.3f -> %.3f rho, "
      "%zu -> %zu vertices, volume %+.3f%%, min angle %.2f deg\n",
      what, g.edge_off, g.edge_on, g.particle_off, g.particle_on, off.vertex_count(), on.vertex_count(),
      100.0 * (t_on.volume / t_off.volume - 1.0), t_on.min_angle_degrees);
  return g;
}

// Closed, manifold, one component of genus 0, no zero-area triangle, no crossing (CGAL's exact test),
// no angle under 5 degrees.
inline void expect_accepted(const SurfaceMesh& mesh) {
  const MeshTopology t = inspect_mesh(mesh);
  EXPECT_TRUE(t.manifold());
  EXPECT_EQ(t.components, 1u);
  EXPECT_EQ(t.euler_characteristic, 2);
  EXPECT_EQ(t.zero_area_triangles, 0u);
  EXPECT_EQ(t.self_intersecting_pairs, 0);
  EXPECT_GE(t.min_angle_degrees, 5.0);
}

}  // namespace brink::test
