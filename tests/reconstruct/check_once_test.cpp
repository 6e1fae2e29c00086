// One frame's positions are checked once and its detector's options validated once, however many
// stages read them: counted by validation's test hooks (validation/check_count.hpp) around each call.
// A problem found in that one check is still reported under the first stage's name.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "brink/error.hpp"
#include "brink/reconstruct.hpp"
#include "support/shapes.hpp"
#include "validation/check_count.hpp"

namespace brink {
namespace {

constexpr double kRho = 1.5;  // the shapes' spacing is 1

struct Checks {
  std::uint64_t positions = 0, options = 0;
};

// The checks `call` made.
template <class Call>
Checks checks_of(Call&& call) {
  const std::uint64_t positions = position_checks_made(), options = option_checks_made();
  call();
  return {position_checks_made() - positions, option_checks_made() - options};
}

// The message of the InputError `call` throws, or "" when it throws none.
template <class Call>
std::string error_of(Call&& call) {
  try {
    call();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CheckOnce, AReconstructFrameChecksItsPositionsOnce) {
  const std::vector<double> ball = test::lattice_ball(5.0, 1.0, 0.1);
  std::vector<double> temperature(ball.size() / 3);
  for (std::size_t i = 0; i < temperature.size(); ++i) temperature[i] = ball[3 * i + 2];
  const ParticleAttribute attribute{"t", 1, false, temperature};

  ReconstructOptions o{.rho = kRho};  // detect, normals, apss, cleanup
  Checks c = checks_of([&] { reconstruct(ball, 3, o); });
  EXPECT_EQ(c.positions, 1u);
  EXPECT_EQ(c.options, 1u);  // HPR's, once (the registry's and the detector's before)

  o.attributes = {attribute};  // and the attributes
  o.vertex_normals = true;
  o.detector = default_options(Method::muller, kRho);
  c = checks_of([&] { reconstruct(ball, 3, o); });
  EXPECT_EQ(c.positions, 1u);
  EXPECT_EQ(c.options, 1u);

  o = {.rho = kRho};
  o.surface = SurfaceKind::colorfield;
  EXPECT_EQ(checks_of([&] { reconstruct(ball, 3, o); }).positions, 1u);

  const std::vector<double> disk = test::lattice_disk(12.0, 1.0, 0.1);  // detect, normals, curves
  o = {.rho = kRho};
  c = checks_of([&] { reconstruct(disk, 2, o); });
  EXPECT_EQ(c.positions, 1u);  // the spacing estimate (offset derived) checked them too before
  EXPECT_EQ(c.options, 1u);
}

// A BoundaryFinder kept across frames: one check of each per frame.
TEST(CheckOnce, EachFrameOfARunIsCheckedOnce) {
  const std::vector<double> ball = test::lattice_ball(5.0, 1.0, 0.1);
  BoundaryFinder finder;
  const Checks c = checks_of([&] {
    for (int frame = 0; frame < 3; ++frame) reconstruct(ball, 3, {.rho = kRho}, &finder);
  });
  EXPECT_EQ(c.positions, 3u);
  EXPECT_EQ(c.options, 3u);
}

// Checked by the caller: no stage checks them again, and the result is the same.
TEST(CheckOnce, CheckedPointsAreNotCheckedAgain) {
  const std::vector<double> ball = test::lattice_ball(5.0, 1.0, 0.1);
  const ValidatedPoints points = check_points(ball, 3);
  Reconstruction by_view;
  const Checks c = checks_of([&] { by_view = reconstruct(points, {.rho = kRho}); });
  EXPECT_EQ(c.positions, 0u);
  EXPECT_EQ(c.options, 1u);
  const Reconstruction by_span = reconstruct(ball, 3, {.rho = kRho});
  EXPECT_EQ(by_view.mesh.vertices, by_span.mesh.vertices);
  EXPECT_EQ(by_view.mesh.triangles, by_span.mesh.triangles);

  // The stages chained by hand.
  const Checks by_hand = checks_of([&] {
    const MethodResult found = find_boundary(points, default_options(Method::hpr, kRho));
    const std::vector<double> normals = boundary_normals(points, found.is_boundary, {.rho = kRho});
    reconstruct_surface(points, found.is_boundary, normals, {.rho = kRho});
  });
  EXPECT_EQ(by_hand.positions, 0u);
  EXPECT_EQ(by_hand.options, 1u);
}

TEST(CheckOnce, FindBoundaryAndCompareCheckOnce) {
  const std::vector<double> ball = test::lattice_ball(4.0, 1.0, 0.1);
  for (Method m : all_methods()) {
    const Checks c = checks_of([&] { find_boundary(ball, 3, default_options(m, kRho)); });
    EXPECT_EQ(c.positions, 1u) << method_name(m);
    EXPECT_EQ(c.options, 1u) << method_name(m);
  }
  // The truth and every method: the options each once, the positions once for all.
  const Checks c = checks_of([&] { compare(ball, 3, kRho); });
  EXPECT_EQ(c.positions, 1u);
  EXPECT_EQ(c.options, all_methods().size() + 1);
}

// The one check reports a problem under the name of the stage that reads the positions first, as that
// stage called alone does.
TEST(CheckOnce, AProblemIsNamedByTheFirstStage) {
  std::vector<double> ball = test::lattice_ball(4.0, 1.0, 0.1);
  const std::vector<std::uint8_t> flags(ball.size() / 3, 0);
  const std::vector<double> normals(ball.size(), 0.0);
  ball[3 * 5 + 1] = std::numeric_limits<double>::quiet_NaN();
  const std::string what = " particle 5 has a non-finite coordinate (nan)";

  ReconstructOptions o{.rho = kRho};
  EXPECT_EQ(error_of([&] { reconstruct(ball, 3, o); }), "hpr:" + what);
  o.detector = default_options(Method::marrone, kRho);
  EXPECT_EQ(error_of([&] { reconstruct(ball, 3, o); }), "marrone:" + what);
  o = {.rho = kRho, .is_boundary = flags};
  EXPECT_EQ(error_of([&] { reconstruct(ball, 3, o); }), "normals:" + what);
  o.normals = normals;
  EXPECT_EQ(error_of([&] { reconstruct(ball, 3, o); }), "surface:" + what);
  o = {.rho = kRho};
  o.surface = SurfaceKind::colorfield;
  EXPECT_EQ(error_of([&] { reconstruct(ball, 3, o); }), "colorfield:" + what);
  std::vector<double> disk = test::lattice_disk(8.0, 1.0, 0.1);
  disk.pop_back();
  EXPECT_EQ(error_of([&] { reconstruct(disk, 2, {.rho = kRho}); }),
            "hpr: " + std::to_string(disk.size()) + " coordinates are not a whole number of 2D points");
}

TEST(CheckOnce, TheViewHoldsWhatTheCheckLearnt) {
  const std::vector<double> ball = test::lattice_ball(4.0, 1.0, 0.3, 0.0, 7);
  const ValidatedPoints points = check_points(ball, 3);
  EXPECT_EQ(points.size(), ball.size() / 3);
  EXPECT_EQ(points.dim(), 3);
  EXPECT_EQ(points.coordinates().data(), ball.data());  // a view, not a copy
  for (int k = 0; k < 3; ++k) {
    double lowest = INFINITY;
    for (std::size_t i = k; i < ball.size(); i += 3) lowest = std::min(lowest, ball[i]);
    EXPECT_EQ(points.lower()[k], lowest);
  }
  EXPECT_TRUE(check_points({}, 2).empty());
  EXPECT_EQ(error_of([] { check_points({}, 4, "here"); }), "here: dimension must be 2 or 3 (got 4)");
}

// A view checked as 3D is refused by the 2D stages, and one checked as 2D by the mesh stages.
TEST(CheckOnce, StagesRefuseAViewOfTheOtherDimension) {
  const std::vector<double> disk = test::lattice_disk(8.0, 1.0, 0.1);
  const ValidatedPoints plane = check_points(disk, 2);
  const std::vector<std::uint8_t> flags(plane.size(), 0);
  const std::vector<double> normals(disk.size(), 0.0);
  EXPECT_NE(error_of([&] {
              reconstruct_surface(plane, flags, normals, {.rho = kRho});
            }).find("surface: a surface mesh needs 3D particles (got dimension 2)"),
            std::string::npos);
  EXPECT_NE(
      error_of([&] { colorfield_surface(plane, {.rho = kRho}); }).find("colorfield: a surface mesh needs 3D"),
      std::string::npos);
  const std::vector<double> ball = test::lattice_ball(4.0, 1.0, 0.1);
  const ValidatedPoints space = check_points(ball, 3);
  const std::vector<std::uint8_t> ball_flags(space.size(), 0);
  EXPECT_EQ(error_of([&] { reconstruct_curves(space, ball_flags, {}, {.rho = kRho}); }),
            "curves: closed curves need 2D particles (got dimension 3)");
}

}  // namespace
}  // namespace brink
