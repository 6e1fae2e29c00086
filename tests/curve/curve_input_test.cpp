// Bad input to reconstruct_curves: each gives InputError with a message that names the problem.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "brink/curve.hpp"
#include "brink/error.hpp"
#include "curve_support.hpp"

namespace brink {
namespace {

void expect_input_error(const test::Oriented2d& d, const CurveOptions& o, const std::string& words) {
  try {
    reconstruct_curves(d.xy, d.boundary, d.normals, o);
    ADD_FAILURE() << "no InputError; expected one saying '" << words << "'";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

CurveOptions rho(double r) {
  CurveOptions o;
  o.rho = r;
  return o;
}

TEST(CurveInput, TooFewBoundaryParticles) {
  test::Oriented2d d = test::ring_disk(0, 0, 1, 10);
  for (auto& b : d.boundary) b = 0;
  d.boundary[1] = d.boundary[2] = 1;
  expect_input_error(d, rho(0.2), "2 boundary particles with a normal");
}

TEST(CurveInput, ZeroNormalsDoNotCount) {
  test::Oriented2d d = test::ring_disk(0, 0, 1, 10);
  for (auto& n : d.normals) n = 0.0;
  expect_input_error(d, rho(0.2), "0 boundary particles with a normal");
}

TEST(CurveInput, AllParticlesBoundary) {
  test::Oriented2d d = test::ring_disk(0, 0, 1, 10);
  for (std::size_t i = 0; i < d.boundary.size(); ++i) {
    d.boundary[i] = 1;
    const double r = std::hypot(d.xy[2 * i], d.xy[2 * i + 1]);
    d.normals[2 * i] = r > 0 ? d.xy[2 * i] / r : 1.0;
    d.normals[2 * i + 1] = r > 0 ? d.xy[2 * i + 1] / r : 0.0;
  }
  expect_input_error(d, rho(0.2), "rho below the particle spacing");
}

TEST(CurveInput, CollinearBoundaryParticles) {
  test::Oriented2d d;
  for (int i = 0; i < 20; ++i) d.add(0.1 * i, 0.05 * i, true, -0.447, 0.894);
  d.add(0.5, 0.0);
  expect_input_error(d, rho(0.2), "lie on one line");
}

TEST(CurveInput, SizesMustMatch) {
  test::Oriented2d d = test::ring_disk(0, 0, 1, 10);
  test::Oriented2d e = d;
  e.boundary.pop_back();
  expect_input_error(e, rho(0.2), "boundary flags for");
  e = d;
  e.normals.pop_back();
  expect_input_error(e, rho(0.2), "normal components");
  e = d;
  e.xy.pop_back();
  expect_input_error(e, rho(0.2), "not a whole number of 2D points");
}

TEST(CurveInput, NonFiniteValuesNameTheParticle) {
  test::Oriented2d d = test::ring_disk(0, 0, 1, 10);
  test::Oriented2d e = d;
  e.xy[2 * 7 + 1] = NAN;
  expect_input_error(e, rho(0.2), "particle 7");
  e = d;
  const std::size_t b = d.boundary.size() - 1;  // on the outer ring
  e.normals[2 * b] = INFINITY;
  expect_input_error(e, rho(0.2), "particle " + std::to_string(b) + " has a non-finite normal");
}

TEST(CurveInput, OptionsOutOfRange) {
  const test::Oriented2d d = test::ring_disk(0, 0, 1, 10);
  expect_input_error(d, rho(0.0), "rho must be");
  expect_input_error(d, rho(NAN), "rho must be");
  CurveOptions o = rho(0.2);
  o.cell_size = 0.3;
  expect_input_error(d, o, "cell_size must not exceed rho");
  o = rho(0.2);
  o.offset = 0.25;
  expect_input_error(d, o, "|offset| must be below rho");
  o = rho(0.2);
  o.kernel_radius = -1.0;
  expect_input_error(d, o, "kernel_radius must be");
  o = rho(0.2);
  o.band_radius = 0.01;
  o.offset = 0.05;
  expect_input_error(d, o, "band_radius");
  o = rho(0.2);
  o.threads = -1;
  expect_input_error(d, o, "threads");
  o = rho(0.2);
  o.field = static_cast<CurveField>(7);
  expect_input_error(d, o, "unknown curve field");
}

TEST(CurveInput, RbfRefusesTooManyParticles) {
  const test::Oriented2d d = test::ring_disk(0, 0, 1, 10);
  CurveOptions o = rho(0.2);
  o.field = CurveField::rbf;
  o.rbf_max_particles = 10;
  expect_input_error(d, o, "exceed rbf_max_particles = 10");
}

// Coincident boundary particles make the RBF's system singular.
TEST(CurveInput, RbfSingularSystem) {
  test::Oriented2d d = test::ring_disk(0, 0, 1, 10);
  const std::size_t b = d.boundary.size() - 1;
  d.add(d.xy[2 * b], d.xy[2 * b + 1], true, d.normals[2 * b], d.normals[2 * b + 1]);
  CurveOptions o = rho(0.2);
  o.field = CurveField::rbf;
  o.offset = 0.0;
  expect_input_error(d, o, "singular");
}

// Normals given per boundary particle (in input order) are read like per-particle ones.
TEST(CurveInput, NormalsPerBoundaryParticle) {
  const test::Oriented2d d = test::ring_disk(0, 0, 1, 10);
  std::vector<double> compact;
  for (std::size_t i = 0; i < d.boundary.size(); ++i)
    if (d.boundary[i]) compact.insert(compact.end(), {2.0 * d.normals[2 * i], 2.0 * d.normals[2 * i + 1]});
  CurveOptions o = rho(0.2);
  o.offset = 0.0;
  const CurveSet a = reconstruct_curves(d.xy, d.boundary, d.normals, o);
  const CurveSet b = reconstruct_curves(d.xy, d.boundary, compact, o);  // not unit: normalised
  ASSERT_EQ(a.curves.size(), 1u);
  ASSERT_EQ(b.curves.size(), 1u);
  EXPECT_EQ(a.curves[0].points, b.curves[0].points);
}

}  // namespace
}  // namespace brink
