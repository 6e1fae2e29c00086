// The detector on shapes with a known answer, on degenerate inputs, and its invariants.
#include "brink/detect.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "brink/error.hpp"
#include "support/qhull_corners.hpp"
#include "support/shapes.hpp"

namespace brink {
namespace {

DetectResult run(const std::vector<double>& coords, int dim, double rho, int threads = 0) {
  DetectOptions o;
  o.rho = rho;
  o.threads = threads;
  return detect_boundary(coords, dim, o);
}

TEST(Detect, EveryParticleOfARingIsBoundary) {
  const auto c = test::ring(5.0, 300);  // spacing ~0.105
  const auto r = run(c, 2, 0.1);
  EXPECT_EQ(r.boundary_count, 300u);
}

TEST(Detect, EveryParticleOfASphereShellIsBoundary) {
  const auto c = test::sphere_shell(3.0, 4000);  // spacing ~0.17
  const auto r = run(c, 3, 0.2);
  EXPECT_EQ(r.boundary_count, 4000u);
}

// Particles that miss one of their axis neighbours form the outer layer of a lattice shape.
std::vector<bool> outer_layer(const std::vector<double>& c, int dim, double s) {
  std::set<std::vector<long>> cells;
  const std::size_t n = c.size() / dim;
  auto key = [&](std::size_t i) {
    std::vector<long> k(dim);
    for (int d = 0; d < dim; ++d) k[d] = std::lround(c[i * dim + d] / s);
    return k;
  };
  for (std::size_t i = 0; i < n; ++i) cells.insert(key(i));
  std::vector<bool> outer(n, false);
  for (std::size_t i = 0; i < n; ++i)
    for (int d = 0; d < dim; ++d)
      for (int step : {-1, 1}) {
        auto k = key(i);
        k[d] += step;
        if (!cells.count(k)) outer[i] = true;
      }
  return outer;
}

void expect_outer_layer_only(const std::vector<double>& c, int dim, double radius, double s, double rho) {
  const auto r = run(c, dim, rho);
  const auto outer = outer_layer(c, dim, s);
  std::size_t missed = 0, deep_flagged = 0, outer_count = 0;
  for (std::size_t i = 0; i < outer.size(); ++i) {
    outer_count += outer[i];
    if (outer[i] && !r.is_boundary[i]) ++missed;
    if (test::norm_of(c, i, dim) < radius - 2.0 * rho && r.is_boundary[i]) ++deep_flagged;
  }
  EXPECT_EQ(missed, 0u) << "of " << outer_count << " outer-layer particles";
  EXPECT_EQ(deep_flagged, 0u);
}

TEST(Detect, LatticeDiskHasItsOuterLayerAsBoundary) {
  expect_outer_layer_only(test::lattice_disk(20.0, 1.0), 2, 20.0, 1.0, 1.0);
}

TEST(Detect, LatticeBallHasItsOuterLayerAsBoundary) {
  expect_outer_layer_only(test::lattice_ball(10.0, 1.0), 3, 10.0, 1.0, 1.0);
}

TEST(Detect, HullVerticesOfTheWholeSetAreAlwaysBoundary) {
  const auto c = test::lattice_ball(8.0, 1.0, 0.3);
  const auto r = run(c, 3, 1.0);
  for (const auto v : test::qhull_vertices(c, 3)) EXPECT_EQ(r.is_boundary[v], 1) << "hull vertex " << v;
}

TEST(Detect, InnerWallOfASphericalCavityIsFoundThroughCavityViewpoints) {
  // A hole of radius 2 rho holds no empty grid cell, so only cavity viewpoints can see its wall.
  const double hole = 2.0;
  const auto c = test::lattice_ball(10.0, 1.0, 0.1, hole);
  DetectOptions o;
  o.rho = 1.0;
  const auto with = detect_boundary(c, 3, o);
  o.cavity_viewpoints = false;
  const auto without = detect_boundary(c, 3, o);
  EXPECT_GT(with.cavity_viewpoint_count, 0u);
  std::size_t wall = 0, found = 0, found_without = 0;
  for (std::size_t i = 0; i < c.size() / 3; ++i)
    if (test::norm_of(c, i, 3) < hole + 0.6) {
      ++wall;
      found += with.is_boundary[i];
      found_without += without.is_boundary[i];
    }
  ASSERT_GT(wall, 40u);
  EXPECT_GE(found, wall * 95 / 100) << "inner wall particles flagged";
  EXPECT_LT(found_without, wall / 10) << "without cavity viewpoints the wall is hidden";
}

TEST(Detect, SheetAndLineAreAllBoundary) {
  std::vector<double> sheet;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) sheet.insert(sheet.end(), {0.5 * i, 0.5 * j, 0.0});
  EXPECT_EQ(run(sheet, 3, 0.5).boundary_count, 400u);
  // The same sheet lying exactly in the plane of viewpoint centres (z = rho above a cell boundary).
  for (std::size_t i = 2; i < sheet.size(); i += 3) sheet[i] = 1.0;
  EXPECT_EQ(run(sheet, 3, 0.5).boundary_count, 400u);
  std::vector<double> line;
  for (int i = 0; i < 50; ++i) line.insert(line.end(), {0.3 * i, 0.0});
  EXPECT_EQ(run(line, 2, 0.3).boundary_count, 50u);
}

TEST(Detect, TinyAndEmptyInputs) {
  EXPECT_EQ(run({}, 3, 1.0).particle_count, 0u);
  EXPECT_EQ(run({}, 2, 1.0).boundary_count, 0u);
  EXPECT_EQ(run({1.0, 2.0, 3.0}, 3, 1.0).boundary_count, 1u);
  EXPECT_EQ(run({1.0, 2.0, 1.5, 2.0}, 2, 1.0).boundary_count, 2u);
}

TEST(Detect, DuplicatesShareTheLabelOfTheirTwin) {
  auto c = test::lattice_disk(6.0, 0.5, 0.2);
  const std::size_t n = c.size() / 2;
  const auto base = run(c, 2, 0.5);
  for (std::size_t i = 0; i < n; i += 3) c.insert(c.end(), {c[2 * i], c[2 * i + 1]});
  const auto dup = run(c, 2, 0.5);
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(dup.is_boundary[i], base.is_boundary[i]) << i;
  for (std::size_t i = 0, j = n; i < n; i += 3, ++j) EXPECT_EQ(dup.is_boundary[j], base.is_boundary[i]) << j;
}

TEST(Detect, FarFromTheOriginGivesTheSameFlags) {
  const auto c = test::lattice_ball(6.0, 1.0, 0.2);
  auto shifted = c;
  for (auto& x : shifted) x += 1e6;
  EXPECT_EQ(run(shifted, 3, 1.0).is_boundary, run(c, 3, 1.0).is_boundary);
}

TEST(Detect, ThreadCountDoesNotChangeResults) {
  const auto c = test::lattice_ball(9.0, 1.0, 0.3, 3.0);
  const auto one = run(c, 3, 1.0, 1);
  const auto two = run(c, 3, 1.0, 2);
  const auto four = run(c, 3, 1.0, 4);
  EXPECT_EQ(one.is_boundary, two.is_boundary);
  EXPECT_EQ(one.is_boundary, four.is_boundary);
  ASSERT_EQ(one.viewpoints.size(), two.viewpoints.size());
  for (std::size_t v = 0; v < one.viewpoints.size(); ++v)
    EXPECT_EQ(one.viewpoints[v].position, two.viewpoints[v].position);
  EXPECT_EQ(one.hull_input_count, two.hull_input_count);
}

TEST(Detect, DetectorReuseMatchesFreshCalls) {
  const auto a = test::lattice_ball(6.0, 1.0, 0.2, 0.0, 3);
  const auto b = test::lattice_disk(8.0, 1.0, 0.2, 4);
  DetectOptions o;
  o.rho = 1.0;
  Detector detector(o);
  EXPECT_EQ(detector.detect(a, 3).is_boundary, detect_boundary(a, 3, o).is_boundary);
  EXPECT_EQ(detector.detect(b, 2).is_boundary, detect_boundary(b, 2, o).is_boundary);
  EXPECT_EQ(detector.detect(a, 3).is_boundary, detect_boundary(a, 3, o).is_boundary);
}

TEST(Detect, SphericalFlipKeepsMoreInteriorParticles) {
  // The paper's Fig. 3: the spherical flip labels interior points visible that the exponential one hides.
  const auto c = test::lattice_disk(10.0, 1.0, 0.25, 9);
  DetectOptions o;
  o.rho = 1.0;
  const auto exponential = detect_boundary(c, 2, o);
  o.flip = FlipKind::spherical;
  const auto spherical = detect_boundary(c, 2, o);
  EXPECT_GT(spherical.boundary_count, 0u);
  EXPECT_NE(spherical.is_boundary, exponential.is_boundary);
}

TEST(Detect, BadInputIsRejectedWithAClearMessage) {
  DetectOptions o;
  o.rho = 1.0;
  auto message = [&](std::vector<double> c, int dim, DetectOptions opt) -> std::string {
    try {
      detect_boundary(c, dim, opt);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(message({0, 0, 0, 1, std::nan(""), 0}, 3, o).find("particle 1"), std::string::npos);
  EXPECT_NE(message({0, 0, 0, 1, 1.0 / 0.0, 0}, 3, o).find("particle 1"), std::string::npos);
  EXPECT_NE(message({0, 0, 0}, 4, o).find("dimension"), std::string::npos);
  EXPECT_NE(message({0, 0, 0, 1}, 3, o).find("whole number"), std::string::npos);
  for (double rho : {0.0, -1.0, std::nan("")}) {
    DetectOptions bad = o;
    bad.rho = rho;
    EXPECT_NE(message({0, 0}, 2, bad).find("rho"), std::string::npos);
  }
  DetectOptions tiny = o;
  tiny.rho = 1e-300;  // below the range of rho itself now
  EXPECT_NE(message({0, 0, 1e10, 1e10}, 2, tiny).find("rho must be between"), std::string::npos);
  tiny.rho = 1e-55;  // in range, but the data spans more than 2^60 cells of 2 rho
  EXPECT_NE(message({0, 0, 1e10, 1e10}, 2, tiny).find("rho is too small"), std::string::npos);
  DetectOptions bad_gamma = o;
  bad_gamma.gamma = 1.0;
  EXPECT_NE(message({0, 0}, 2, bad_gamma).find("gamma"), std::string::npos);
}

}  // namespace
}  // namespace brink
