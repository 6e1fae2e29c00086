// Decimation with a stated bound: every input vertex within max_error of the result and the result
// within max_error of the input (CGAL's AABB distances from every vertex and dense samples, an
// independent check of the tracked bound), each component closed and manifold with its Euler
// characteristic, no zero-area or self-intersecting triangle (CGAL's exact test), kept vertices' values
// copied exactly; and the tracked bound beside CGAL's polyhedral envelope on small meshes.
#include "brink/decimate.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "brink/error.hpp"
#include "brink/io.hpp"
#include "brink/method.hpp"
#include "brink/reconstruct.hpp"
#include "brink/surface.hpp"
#include "mesh_distance.hpp"
#include "sampled_solids.hpp"
#include "surface/union_find.hpp"

namespace brink {
namespace {

// The Euler characteristic of each edge-connected component, sorted.
std::vector<long long> euler_per_component(const SurfaceMesh& m) {
  surface::UnionFind sets(m.vertex_count());
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    sets.join(m.triangles[3 * t], m.triangles[3 * t + 1]);
    sets.join(m.triangles[3 * t], m.triangles[3 * t + 2]);
  }
  std::vector<char> used(m.vertex_count(), 0);
  for (const std::uint32_t v : m.triangles) used[v] = 1;
  // V - E + F with E = 3F / 2 on a closed mesh: V - F / 2.
  std::map<std::size_t, long long> v, f;
  for (std::size_t i = 0; i < m.vertex_count(); ++i)
    if (used[i]) ++v[sets.find(i)];
  for (std::size_t t = 0; t < m.triangle_count(); ++t) ++f[sets.find(m.triangles[3 * t])];
  std::vector<long long> out;
  for (const auto& [root, faces] : f) out.push_back(v[root] - faces / 2);
  std::sort(out.begin(), out.end());
  return out;
}

// A parametric torus (radii big, r), n x m quads split into triangles, outward.
SurfaceMesh analytic_torus(double big, double r, int n, int m) {
  SurfaceMesh t;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const double u = 2 * M_PI * i / n, w = 2 * M_PI * j / m;
      t.vertices.insert(t.vertices.end(), {(big + r * std::cos(w)) * std::cos(u),
                                           (big + r * std::cos(w)) * std::sin(u), r * std::sin(w)});
    }
  const auto id = [&](int i, int j) { return static_cast<std::uint32_t>((i % n) * m + (j % m)); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const std::uint32_t a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      t.triangles.insert(t.triangles.end(), {a, b, c, a, c, d});
    }
  return t;
}

SurfaceMesh band_surface(const test::Solid& s, double rho, bool vertex_normals) {
  return test::solid_surface(s, {.rho = rho, .vertex_normals = vertex_normals});
}

// Everything decimate_mesh() promises, for one input and bound; returns the result.
SurfaceMesh expect_bounded(const SurfaceMesh& in, double max_error, const std::string& what,
                           double target_fraction = 0.0, bool exact_envelope = false) {
  SCOPED_TRACE(what);
  DecimateStats st;
  const SurfaceMesh out = decimate_mesh(
      in, {.max_error = max_error, .target_fraction = target_fraction, .exact_envelope = exact_envelope},
      &st);
  const MeshTopology a = inspect_mesh(in), b = inspect_mesh(out);
  EXPECT_TRUE(a.manifold());
  EXPECT_TRUE(b.manifold());
  EXPECT_EQ(b.components, a.components);
  EXPECT_EQ(euler_per_component(out), euler_per_component(in));
  EXPECT_EQ(b.zero_area_triangles, 0u);
  EXPECT_EQ(b.self_intersecting_pairs, 0);
  EXPECT_GE(b.min_angle_degrees, std::min(5.0, a.min_angle_degrees) - 1e-9);
  EXPECT_LT(out.triangle_count(), in.triangle_count());
  EXPECT_EQ(st.triangles_after, out.triangle_count());
  if (target_fraction > 0.0) {
    EXPECT_LE(double(out.triangle_count()), target_fraction * double(in.triangle_count()) + 2.0);
  }
  // Every input vertex within the bound of the result, as tracked (st.input_vertex_error, an upper
  // bound on each one's distance) and as measured.
  const test::DistanceStats vertices_to_result = test::distances(in, out, in.vertex_count());
  EXPECT_LE(vertices_to_result.max, max_error * (1 + 1e-9));
  EXPECT_LE(st.input_vertex_error, max_error * (1 + 1e-9));
  EXPECT_LE(vertices_to_result.max, st.input_vertex_error + 1e-9 * max_error);
  // The result within the bound of the input: its vertices and 200,000 points on its triangles.
  const test::DistanceStats to_input = test::distances(out, in, 200000);
  EXPECT_LE(to_input.max, max_error * (1 + 1e-9));
  const test::DistanceStats from_input = test::distances(in, out, 200000);
  std::printf(
      "%s, max error %.4g: %zu -> %zu triangles (%.1f%%), decimated -> input max %.4g (%.3f of the bound), "
      "input -> decimated max %.4g (vertices %.4g) mean %.3g, volume %+.3e, min angle %.2f -> %.2f deg, "
      "%.3f s\n",
      what.c_str(), max_error, in.triangle_count(), out.triangle_count(),
      100.0 * double(out.triangle_count()) / double(in.triangle_count()), to_input.max,
      to_input.max / max_error, from_input.max, vertices_to_result.max, from_input.mean,
      (b.volume - a.volume) / a.volume, a.min_angle_degrees, b.min_angle_degrees, st.seconds);
  // Kept vertices are input vertices: positions, normals and attributes copied by index.
  EXPECT_EQ(st.kept_vertices.size(), out.vertex_count());
  std::size_t differing = 0;
  for (std::size_t v = 0; v < out.vertex_count() && v < st.kept_vertices.size(); ++v) {
    const std::size_t k = st.kept_vertices[v];
    for (int c = 0; c < 3; ++c) {
      differing += out.vertices[3 * v + c] != in.vertices[3 * k + c];
      if (!in.normals.empty()) differing += out.normals[3 * v + c] != in.normals[3 * k + c];
    }
    for (std::size_t i = 0; i < in.attributes.size(); ++i) {
      const std::size_t n = in.attributes[i].components;
      for (std::size_t c = 0; c < n; ++c)
        differing += out.attributes[i].values[n * v + c] != in.attributes[i].values[n * k + c];
    }
  }
  EXPECT_EQ(differing, 0u);
  EXPECT_EQ(out.normals.size(), in.normals.empty() ? 0u : out.vertices.size());
  return out;
}

TEST(Decimate, AnalyticTorusKeepsTheBound) {
  SurfaceMesh torus = analytic_torus(8.0, 3.0, 96, 36);
  MeshAttribute speed{"speed", 2, false, {}};
  for (std::size_t v = 0; v < torus.vertex_count(); ++v)
    speed.values.insert(speed.values.end(),
                        {double(v), torus.vertices[3 * v] + 2 * torus.vertices[3 * v + 2]});
  torus.attributes.push_back(speed);
  const SurfaceMesh out = expect_bounded(torus, 0.05, "analytic torus");
  EXPECT_EQ(out.attributes.at(0).name, "speed");
  EXPECT_EQ(euler_per_component(out), std::vector<long long>{0});
  // Halving the bound keeps more triangles.
  const SurfaceMesh finer = decimate_mesh(torus, {.max_error = 0.0125});
  EXPECT_GT(finer.triangle_count(), out.triangle_count());
}

// The tracked bound beside CGAL's polyhedral envelope (exact predicates on every new triangle), on meshes
// small enough for the envelope's 2 ms a collapse: both keep every bound, and the tracked one alone
// removes at least about as many triangles as with the envelope on top.
TEST(Decimate, TrackedBoundBesideTheExactEnvelope) {
  const SurfaceMesh torus = analytic_torus(8.0, 3.0, 48, 18);
  const double rho = 1.5;
  const SurfaceMesh ball = band_surface(test::sampled_ball(5.0), rho, false);
  for (const auto& [mesh, bound, name] :
       {std::tuple{&torus, 0.05, "torus"}, std::tuple{&ball, 0.05 * rho, "ball"}}) {
    const SurfaceMesh tracked = expect_bounded(*mesh, bound, std::string(name) + ", tracked");
    const SurfaceMesh exact =
        expect_bounded(*mesh, bound, std::string(name) + ", exact envelope too", 0.0, true);
    EXPECT_LE(double(tracked.triangle_count()), 1.1 * double(exact.triangle_count())) << name;
  }
}

TEST(Decimate, BallWithACavityKeepsBothComponents) {
  const double rho = 1.5;
  const SurfaceMesh in = band_surface(test::sampled_ball(8.0, 4.5), rho, true);
  ASSERT_EQ(inspect_mesh(in).components, 2u);
  expect_bounded(in, 0.05 * rho, "ball with a cavity");
  expect_bounded(in, 0.2 * rho, "ball with a cavity, 30%", 0.3);
}

TEST(Decimate, BundledBunnyKeepsTheBound) {
  const char* root = std::getenv("BRINK_SOURCE_DIR");
  const auto data =
      io::read_particles(std::filesystem::path(root ? root : ".") / "data/bunny_volume_14k.ply");
  const double rho = 0.30269443325815193;
  ReconstructOptions o{.rho = rho};
  o.vertex_normals = true;
  const SurfaceMesh in = reconstruct(data.coordinates, 3, o).mesh;
  expect_bounded(in, 0.1 * rho, "bunny 14k");
}

// Through reconstruct(): after the surface, a stage of its own, the same mesh for any thread count.
TEST(Decimate, ReconstructOptionIsThreadIndependent) {
  const test::Solid s = test::sampled_ball(5.0);
  const double rho = 1.5;
  ReconstructOptions o{.rho = rho, .is_boundary = s.is_boundary};
  set_reconstruct_parameter(o, "decimate", 0.1);
  ASSERT_TRUE(o.decimate);
  EXPECT_DOUBLE_EQ(*o.decimate, 0.1 * rho);
  o.threads = 1;
  const Reconstruction one = reconstruct(s.coordinates, 3, o);
  o.threads = 2;
  const Reconstruction two = reconstruct(s.coordinates, 3, o);
  EXPECT_EQ(one.mesh.vertices, two.mesh.vertices);
  EXPECT_EQ(one.mesh.triangles, two.mesh.triangles);
  EXPECT_TRUE(std::any_of(one.stages.begin(), one.stages.end(),
                          [](const StageTime& t) { return t.name == "decimate"; }));
  EXPECT_LT(one.decimation.triangles_after, one.decimation.triangles_before);
  EXPECT_EQ(one.decimation.triangles_after, one.mesh.triangle_count());
}

TEST(Decimate, BadInputIsRefused) {
  SurfaceMesh torus = analytic_torus(8.0, 3.0, 20, 10);
  EXPECT_THROW(decimate_mesh(torus, {.max_error = 0.0}), InputError);
  EXPECT_THROW(decimate_mesh(torus, {.max_error = NAN}), InputError);
  EXPECT_THROW(decimate_mesh(torus, {.max_error = 0.1, .target_fraction = 1.5}), InputError);
  EXPECT_THROW(decimate_mesh(torus, {.max_error = 0.1, .min_angle_degrees = 45}), InputError);
  SurfaceMesh open = torus;
  open.triangles.resize(open.triangles.size() - 3);  // a hole
  EXPECT_THROW(decimate_mesh(open, {.max_error = 0.1}), InputError);
  SurfaceMesh missing = torus;
  missing.triangles[4] = 100000;
  EXPECT_THROW(decimate_mesh(missing, {.max_error = 0.1}), InputError);
  // 2D data: refused by name.
  ReconstructOptions o{.rho = 1.0};
  o.decimate = 0.1;
  const std::vector<double> xy = {0, 0, 1, 0, 0, 1, 1, 1};
  try {
    reconstruct(xy, 2, o);
    ADD_FAILURE() << "2D decimate accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("decimate"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace brink
