// Vertex normals on reconstructed meshes: on the analytic sphere (boundary particles on it) within a
// few degrees of the radial direction, unit, and on the side the triangles face at every vertex, for
// each field; and computed on the final vertices (one per vertex after the cleanup).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "brink/mesh_attributes.hpp"
#include "brink/surface.hpp"
#include "sampled_solids.hpp"

namespace brink {
namespace {

constexpr double kRho = 1.5;  // the balls' spacing is 1

struct AngleStats {
  double mean = 0.0, max = 0.0;  // degrees from the radial direction
  std::size_t against_triangles = 0;
  double worst_length_error = 0.0;
};

double angle(const double* a, const double* b) {
  const double c = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  return std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / M_PI;
}

AngleStats stats_of(const SurfaceMesh& mesh) {
  EXPECT_EQ(mesh.normals.size(), mesh.vertices.size());
  const std::vector<double> faces = face_weighted_normals(mesh);
  AngleStats s;
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    const double* p = &mesh.vertices[3 * v];
    const double* n = &mesh.normals[3 * v];
    const double r = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    const double radial[3] = {p[0] / r, p[1] / r, p[2] / r};
    const double a = angle(radial, n);
    s.mean += a / static_cast<double>(mesh.vertex_count());
    s.max = std::max(s.max, a);
    s.against_triangles += n[0] * faces[3 * v] + n[1] * faces[3 * v + 1] + n[2] * faces[3 * v + 2] <= 0.0;
    s.worst_length_error = std::max(s.worst_length_error, std::abs(std::hypot(n[0], n[1], n[2]) - 1.0));
  }
  return s;
}

SurfaceMesh band(const test::Solid& s, SurfaceMethod method, SurfaceStats* stats) {
  const std::vector<double> n = boundary_normals(s.coordinates, 3, s.is_boundary, {.rho = kRho});
  return reconstruct_surface(s.coordinates, 3, s.is_boundary, n,
                             {.rho = kRho, .method = method, .vertex_normals = true}, stats);
}

TEST(VertexNormals, ApssSphereIsRadial) {
  SurfaceStats stats;
  const SurfaceMesh mesh = band(test::sampled_ball(8.0), SurfaceMethod::apss, &stats);
  const AngleStats s = stats_of(mesh);
  const AngleStats faces = [&] {
    SurfaceMesh m = mesh;
    m.normals = face_weighted_normals(mesh);
    return stats_of(m);
  }();
  std::printf(
      "apss sphere: vertex normals %.3f mean / %.3f max degrees from radial (the triangles' own: %.3f / "
      "%.3f); %zu of %zu from the triangles\n",
      s.mean, s.max, faces.mean, faces.max, stats.face_normal_vertices, mesh.vertex_count());
  // Measured 0.80 / 3.5 degrees (the triangles' own normals 1.8 / 5.5).
  EXPECT_LT(s.mean, 1.2);
  EXPECT_LT(s.max, 5.0);
  EXPECT_LT(s.mean, faces.mean);  // the field's gradient beats the triangles' normals
  EXPECT_EQ(s.against_triangles, 0u);
  EXPECT_LT(s.worst_length_error, 1e-12);
  EXPECT_LT(stats.face_normal_vertices, mesh.vertex_count() / 100);
}

TEST(VertexNormals, ImlsSphereIsRadial) {
  SurfaceStats stats;
  const SurfaceMesh mesh = band(test::sampled_ball(8.0), SurfaceMethod::imls, &stats);
  const AngleStats s = stats_of(mesh);
  std::printf(
      "imls sphere: vertex normals %.3f mean / %.3f max degrees from radial; %zu from the triangles\n",
      s.mean, s.max, stats.face_normal_vertices);
  // Measured 1.67 / 6.6 degrees: the averaged planes are the coarser field (they bulge by h^2 / 4R).
  EXPECT_LT(s.mean, 2.5);
  EXPECT_LT(s.max, 10.0);
  EXPECT_EQ(s.against_triangles, 0u);
  EXPECT_LT(s.worst_length_error, 1e-12);
}

// A cavity's surface faces into the cavity: its normals point to the centre, as its triangles do.
TEST(VertexNormals, CavityNormalsPointIntoTheCavity) {
  SurfaceStats stats;
  const SurfaceMesh mesh = band(test::sampled_ball(9.0, 4.0), SurfaceMethod::apss, &stats);
  std::size_t inner = 0, inward = 0;
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    const double* p = &mesh.vertices[3 * v];
    const double* n = &mesh.normals[3 * v];
    if (std::hypot(p[0], p[1], p[2]) > 6.5) continue;
    ++inner;
    inward += p[0] * n[0] + p[1] * n[1] + p[2] * n[2] < 0.0;
  }
  EXPECT_GT(inner, 100u);
  EXPECT_EQ(inward, inner);
  EXPECT_EQ(stats_of(mesh).against_triangles, 0u);
}

TEST(VertexNormals, ColourFieldSphereIsRadial) {
  const test::Solid ball = test::sampled_ball(8.0);
  SurfaceStats stats;
  const SurfaceMesh mesh =
      colorfield_surface(ball.coordinates, 3, {.rho = kRho, .vertex_normals = true}, &stats);
  const AngleStats s = stats_of(mesh);
  std::printf(
      "colour-field sphere: vertex normals %.3f mean / %.3f max degrees from radial; %zu from the "
      "triangles\n",
      s.mean, s.max, stats.face_normal_vertices);
  // Measured 3.2 / 9.7 degrees: the colour field of a jittered lattice is bumpy, and so is its surface
  // (the gradient is that surface's normal, not the sphere's).
  EXPECT_LT(s.mean, 4.5);
  EXPECT_LT(s.max, 15.0);
  EXPECT_EQ(s.against_triangles, 0u);
}

TEST(VertexNormals, OffByDefault) {
  const test::Solid ball = test::sampled_ball(5.0);
  const std::vector<double> n = boundary_normals(ball.coordinates, 3, ball.is_boundary, {.rho = kRho});
  EXPECT_TRUE(reconstruct_surface(ball.coordinates, 3, ball.is_boundary, n, {.rho = kRho}).normals.empty());
}

// Area-weighted normals of a closed convex polyhedron (an octahedron) point along its vertices.
TEST(VertexNormals, FaceWeightedNormalsOfAnOctahedron) {
  SurfaceMesh m;
  m.vertices = {1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1};
  m.triangles = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
  const std::vector<double> n = face_weighted_normals(m);
  for (std::size_t v = 0; v < 6; ++v)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(n[3 * v + k], m.vertices[3 * v + k], 1e-15);
}

}  // namespace
}  // namespace brink
