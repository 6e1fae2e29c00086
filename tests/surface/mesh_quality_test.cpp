// Meshes every checker accepts: the default surface of the bundled bunny, of analytic solids (ball,
// ball with a cavity, torus, lattice box) and of a lattice-aligned grid has no zero-area or
// near-degenerate triangle, no angle under 5 degrees and no self-intersection by CGAL's exact test,
// run here on CGAL's own Surface_mesh apart from inspect_mesh's count. Then remove_slivers on meshes
// built to need it, and inspect_mesh's quality figures on meshes whose angles are known.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "brink/io.hpp"
#include "brink/method.hpp"
#include "brink/surface.hpp"
#include "cgal_soup.hpp"
#include "meshes.hpp"
#include "sampled_solids.hpp"
#include "surface/sliver_removal.hpp"

namespace brink {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalMesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

// CGAL's exact verdict on its own half-edge mesh of the triangles.
bool cgal_self_intersects(const SurfaceMesh& m) {
  const test::Soup<Kernel::Point_3> soup = test::cgal_soup<Kernel::Point_3>(m);
  EXPECT_TRUE(PMP::is_polygon_soup_a_polygon_mesh(soup.faces));
  CgalMesh mesh;
  PMP::polygon_soup_to_polygon_mesh(soup.points, soup.faces, mesh);
  return PMP::does_self_intersect(mesh);
}

// The smallest angle in degrees, computed here from the law of cosines (inspect_mesh uses atan2).
double smallest_angle(const SurfaceMesh& m) {
  double least = 180.0;
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    std::array<double, 3> len;
    for (int k = 0; k < 3; ++k) {
      const double* a = &m.vertices[3 * std::size_t(m.triangles[3 * t + k])];
      const double* b = &m.vertices[3 * std::size_t(m.triangles[3 * t + (k + 1) % 3])];
      len[k] = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                         (a[2] - b[2]) * (a[2] - b[2]));
    }
    for (int k = 0; k < 3; ++k) {  // the angle opposite len[k]
      const double a = len[(k + 1) % 3], b = len[(k + 2) % 3], c = len[k];
      least = std::min(least,
                       std::acos(std::clamp((a * a + b * b - c * c) / (2 * a * b), -1.0, 1.0)) * 180 / M_PI);
    }
  }
  return least;
}

void expect_accepted(const SurfaceMesh& mesh, const std::string& what, long long euler) {
  SCOPED_TRACE(what);
  const MeshTopology t = inspect_mesh(mesh);
  std::printf(
      "%s: %zu triangles, min angle %.2f deg, shortest / median edge %.3f, %zu zero-area, %lld "
      "self-intersecting\n",
      what.c_str(), t.triangles, t.min_angle_degrees, t.shortest_edge_ratio, t.zero_area_triangles,
      t.self_intersecting_pairs);
  EXPECT_TRUE(t.manifold());
  EXPECT_EQ(t.euler_characteristic, euler);
  EXPECT_EQ(t.zero_area_triangles, 0u);
  EXPECT_EQ(t.near_degenerate_triangles, 0u);
  EXPECT_EQ(t.self_intersecting_pairs, 0);
  EXPECT_TRUE(t.watertight());
  EXPECT_GE(t.min_angle_degrees, 5.0);
  EXPECT_NEAR(smallest_angle(mesh), t.min_angle_degrees, 1e-6);
  EXPECT_FALSE(cgal_self_intersects(mesh));
}

SurfaceMesh default_surface(const std::vector<double>& xyz, const std::vector<std::uint8_t>& flags,
                            double rho) {
  const std::vector<double> n = boundary_normals(xyz, 3, flags, {.rho = rho});
  return reconstruct_surface(xyz, 3, flags, n, {.rho = rho});
}

// The same with HPR's flags, as `brink reconstruct` does.
SurfaceMesh detected_surface(const std::vector<double>& xyz, double rho) {
  return default_surface(xyz, find_boundary(xyz, 3, default_options(Method::hpr, rho)).is_boundary, rho);
}

TEST(MeshQuality, AnalyticSolidsAreAccepted) {
  const test::Solid ball = test::sampled_ball(8.0), cavity = test::sampled_ball(8.0, 4.5),
                    torus = test::sampled_torus(8.0, 3.0), box = test::lattice_box(16, 12, 10);
  expect_accepted(default_surface(ball.coordinates, ball.is_boundary, 1.5), "ball", 2);
  expect_accepted(default_surface(cavity.coordinates, cavity.is_boundary, 1.5), "ball with a cavity", 4);
  expect_accepted(default_surface(torus.coordinates, torus.is_boundary, 1.5), "torus", 0);
  expect_accepted(default_surface(box.coordinates, box.is_boundary, 2.0), "lattice box", 2);
}

// numpy.mgrid[0:10, 0:10, 0:10] at rho 1.3: the faces' particles lie on grid planes of the contouring
// (cells of 0.65), so the surface passes through grid vertices; it gave 138 zero-area triangles of
// 9,216 before.
TEST(MeshQuality, LatticeAlignedGridIsAccepted) {
  const test::Solid grid = test::lattice_box(10, 10, 10);
  expect_accepted(detected_surface(grid.coordinates, 1.3), "mgrid 10^3", 2);
}

TEST(MeshQuality, BundledBunnyIsAccepted) {
  const char* root = std::getenv("BRINK_SOURCE_DIR");
  const auto data =
      io::read_particles(std::filesystem::path(root ? root : ".") / "data/bunny_volume_14k.ply");
  // No handle: the sphere of genus 0 (Euler characteristic 2). With the colour-field normals in the
  // fits it had two at the default cell size (issue 26: -2); the planes' normals closed them.
  expect_accepted(detected_surface(data.coordinates, 0.30269443325815193), "bunny 14k", 2);
}

// A cube with one diagonal split next to a corner: a vertex 1e-4 from the corner, four slivers.
TEST(SliverRemoval, ShortEdgeNextToACornerIsCollapsed) {
  SurfaceMesh m = test::cube();
  // The first face's triangles (0 2 3) and (0 3 1) share the diagonal 0-3.
  const std::uint32_t p = 8;
  m.vertices.insert(m.vertices.end(), {1e-4, 1e-4, 0.0});
  m.triangles[0] = 0, m.triangles[1] = 2, m.triangles[2] = p;  // (0 2 p) (p 2 3)
  m.triangles[3] = p, m.triangles[4] = 3, m.triangles[5] = 1;  // (p 3 1) (0 p 1)
  m.triangles.insert(m.triangles.end(), {p, 2, 3, 0, p, 1});
  const MeshTopology before = inspect_mesh(m);
  ASSERT_TRUE(before.manifold());
  EXPECT_LT(before.min_angle_degrees, 0.01);
  EXPECT_GT(before.near_degenerate_triangles, 0u);
  const surface::SliverStats stats = surface::remove_slivers(m, {.short_edge = 0.1});
  EXPECT_EQ(stats.collapsed, 1u);
  const MeshTopology after = inspect_mesh(m);
  EXPECT_TRUE(after.manifold());
  EXPECT_EQ(after.triangles, 12u);
  EXPECT_EQ(after.vertices, 8u);
  EXPECT_EQ(after.euler_characteristic, 2);
  EXPECT_GE(after.min_angle_degrees, 44.99);
  EXPECT_NEAR(after.volume, 1.0, 1e-4);  // the corner moved by half the short edge
}

// Collapsing an edge of a tetrahedron would leave two triangles back to back: refused (each apex would
// keep two neighbours), whatever the edge's length.
TEST(SliverRemoval, TetrahedronIsLeftAlone) {
  SurfaceMesh m;
  m.vertices = {0, 0, 0, 1e-3, 0, 0, 0, 1, 0, 0, 0, 1};
  m.triangles = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
  ASSERT_TRUE(inspect_mesh(m).manifold());
  const SurfaceMesh before = m;
  EXPECT_EQ(surface::remove_slivers(m, {.short_edge = 0.1}).collapsed, 0u);
  EXPECT_EQ(m.triangles, before.triangles);
  EXPECT_TRUE(inspect_mesh(m).manifold());
}

TEST(TriangleQuality, CubeAnglesAndEdges) {
  const MeshTopology t = inspect_mesh(test::cube());
  EXPECT_NEAR(t.min_angle_degrees, 45.0, 1e-9);
  EXPECT_NEAR(t.shortest_edge_ratio, 1.0, 1e-12);  // edges 1, 1 and sqrt 2: the median is 1
  EXPECT_EQ(t.zero_area_triangles, 0u);
  EXPECT_EQ(t.near_degenerate_triangles, 0u);
  EXPECT_EQ(t.self_intersecting_pairs, 0);
  EXPECT_TRUE(t.watertight());
  const MeshTopology unchecked = inspect_mesh(test::cube(), {.self_intersections = false});
  EXPECT_EQ(unchecked.self_intersecting_pairs, -1);
  EXPECT_FALSE(unchecked.watertight());
}

TEST(TriangleQuality, ZeroAreaAndNeedleAreCounted) {
  SurfaceMesh m = test::cube();
  // Far from the cube: three points on one line, and a needle of 0.5 degrees.
  const double t = std::tan(0.5 * M_PI / 180.0);
  m.vertices.insert(m.vertices.end(), {5, 0, 0, 6, 0, 0, 7, 0, 0, 5, 3, 0, 6, 3, 0, 6, 3 + t, 0});
  m.triangles.insert(m.triangles.end(), {8, 9, 10, 11, 12, 13});
  const MeshTopology q = inspect_mesh(m);
  EXPECT_EQ(q.zero_area_triangles, 1u);
  EXPECT_EQ(q.near_degenerate_triangles, 2u);  // the zero-area one has angles 0 too
  EXPECT_NEAR(q.min_angle_degrees, 0.0, 1e-12);
  EXPECT_FALSE(q.watertight());
}

// The quality figures by their definition, corner by corner and triangle edge by triangle edge: the
// min over every corner's atan2 angle, the corners under 1 degree, and the median of the list of each
// non-degenerate triangle's three edges (an interior edge twice) by a full sort.
struct Figures {
  double min_angle = 180.0, ratio = 0.0;
  std::size_t near_degenerate = 0;
};
Figures figures_by_definition(const SurfaceMesh& m) {
  Figures f;
  std::vector<double> lengths;
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    const std::uint32_t* v = &m.triangles[3 * t];
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) continue;
    std::array<std::array<double, 3>, 3> e;
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < 3; ++i)
        e[k][i] = m.vertices[3 * std::size_t(v[(k + 1) % 3]) + i] - m.vertices[3 * std::size_t(v[k]) + i];
    const double n[3] = {e[0][1] * e[1][2] - e[0][2] * e[1][1], e[0][2] * e[1][0] - e[0][0] * e[1][2],
                         e[0][0] * e[1][1] - e[0][1] * e[1][0]};
    const double area2 = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    double smallest = 180.0;
    for (int k = 0; k < 3; ++k) {
      const auto &out = e[k], &in = e[(k + 2) % 3];
      const double d = out[0] * in[0] + out[1] * in[1] + out[2] * in[2];
      smallest = std::min(smallest, std::atan2(area2, -d) * 180.0 / M_PI);
      lengths.push_back(std::sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2]));
    }
    f.min_angle = std::min(f.min_angle, smallest);
    f.near_degenerate += smallest < 1.0;
  }
  std::sort(lengths.begin(), lengths.end());
  const double median = lengths[lengths.size() / 2];
  f.ratio = median > 0.0 ? lengths.front() / median : 0.0;
  return f;
}

void expect_figures_by_definition(const SurfaceMesh& m, const std::string& what) {
  SCOPED_TRACE(what);
  const MeshTopology t = inspect_mesh(m, {.self_intersections = false});
  const Figures f = figures_by_definition(m);
  EXPECT_EQ(t.min_angle_degrees, f.min_angle);  // to the bit
  EXPECT_EQ(t.shortest_edge_ratio, f.ratio);
  EXPECT_EQ(t.near_degenerate_triangles, f.near_degenerate);
}

// measure_triangles() takes one atan2 per triangle where the others' angles are clearly wider, and on a
// closed, oriented mesh selects the median over each edge once: the same bits as the definition on a
// closed surface, on it opened, with a triangle turned over, and on triangles near and at isosceles.
TEST(TriangleQuality, FiguresAreThoseOfEveryCornerAndEveryEdgeUse) {
  const test::Solid ball = test::sampled_ball(8.0);
  const SurfaceMesh closed = default_surface(ball.coordinates, ball.is_boundary, 1.5);
  ASSERT_TRUE(inspect_mesh(closed, {.self_intersections = false}).manifold());
  expect_figures_by_definition(closed, "closed ball");
  for (const std::size_t drop : {1, 2, 7}) {  // odd and even edge-use counts
    SurfaceMesh open = closed;
    open.triangles.resize(open.triangles.size() - 3 * drop);
    expect_figures_by_definition(open, "ball less " + std::to_string(drop) + " triangles");
  }
  SurfaceMesh turned = closed;
  std::swap(turned.triangles[0], turned.triangles[1]);
  expect_figures_by_definition(turned, "ball with a triangle turned over");

  // Isosceles triangles (two equal angles), ones off it by an ulp or two, right and flat ones, and
  // coincident corners, each on its own.
  SurfaceMesh fan;
  const double base[][3] = {{0, 0, 0}, {2, 0, 0}, {1, 0.3, 0}};
  for (int i = 0; i < 40; ++i) {
    const double nudge = i < 20 ? i * std::numeric_limits<double>::epsilon() : std::ldexp(1.0, -i);
    const double apex[][3] = {{1 + nudge, 0.3, 0}, {1, 1e-9 * nudge, 0}, {0, 0.5 + nudge, 0}, {0, nudge, 0}};
    for (const auto& a : apex) {
      const auto first = static_cast<std::uint32_t>(fan.vertex_count());
      fan.vertices.insert(fan.vertices.end(), {base[0][0], base[0][1], base[0][2], base[1][0], base[1][1],
                                               base[1][2], a[0] + 3.0 * i, a[1], a[2]});
      for (int k = 0; k < 2; ++k) fan.vertices[3 * first + 3 * k] += 3.0 * i;
      fan.triangles.insert(fan.triangles.end(), {first, first + 1, first + 2});
    }
  }
  expect_figures_by_definition(fan, "near-isosceles triangles");
}

TEST(TriangleQuality, OverlappingCubesIntersect) {
  SurfaceMesh apart, overlapping;
  test::add_cube(apart, 0, 0, 0);
  test::add_cube(apart, 2, 0, 0);
  test::add_cube(overlapping, 0, 0, 0);
  test::add_cube(overlapping, 0.5, 0.25, 0.25);
  EXPECT_EQ(inspect_mesh(apart).self_intersecting_pairs, 0);
  EXPECT_FALSE(cgal_self_intersects(apart));
  const MeshTopology t = inspect_mesh(overlapping);
  EXPECT_GT(t.self_intersecting_pairs, 0);
  EXPECT_TRUE(cgal_self_intersects(overlapping));
  EXPECT_TRUE(t.manifold());  // two closed cubes: the topology alone does not see it
  EXPECT_FALSE(t.watertight());
}

}  // namespace
}  // namespace brink
