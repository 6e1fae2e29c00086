// The registry runs each method exactly as its own library call does, under the paper's h convention,
// and refuses bad input with one wording that names the method.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "brink/detect.hpp"
#include "brink/error.hpp"
#include "brink/method.hpp"
#include "support/shapes.hpp"

namespace brink {
namespace {

// A jittered ball with a cavity: every method finds both outer and inner boundaries on it.
const std::vector<double>& ball() {
  static const std::vector<double> c = test::lattice_ball(6.0, 1.0, 0.3, 2.5);
  return c;
}

// Each method's own library call at the registry's defaults for rho.
std::vector<std::uint8_t> direct(Method m, std::span<const double> c, int dim, double rho) {
  switch (m) {
    case Method::hpr:
      return detect_boundary(c, dim, {.rho = rho}).is_boundary;
    case Method::exact:
      return exact_boundary(c, dim, {.rho = rho});
    case Method::muller:
      return muller_boundary(c, dim, {.h = 2 * rho});
    case Method::he:
      return he_boundary(c, dim, {.h = rho});
    case Method::orthmann:
      return orthmann_boundary(c, dim, {.h = rho});
    case Method::marrone:
      return marrone_boundary(c, dim, {.h = rho});
  }
  return {};
}

TEST(Registry, EveryMethodEqualsItsOwnCallInTwoAndThreeDimensions) {
  const std::vector<double> disk = test::lattice_disk(12.0, 1.0, 0.3);
  for (Method m : all_methods()) {
    for (int dim : {2, 3}) {
      const std::vector<double>& c = dim == 2 ? disk : ball();
      const MethodResult r = find_boundary(c, dim, default_options(m, 1.0));
      EXPECT_EQ(r.method, m);
      EXPECT_EQ(r.is_boundary, direct(m, c, dim, 1.0)) << method_name(m) << " " << dim << "D";
      EXPECT_EQ(r.particle_count, c.size() / dim);
      std::size_t flagged = 0;
      for (auto f : r.is_boundary) flagged += f;
      EXPECT_EQ(r.boundary_count, flagged);
      // Every method flags some but not all of a ball's particles.
      EXPECT_GT(flagged, 0u) << method_name(m);
      EXPECT_LT(flagged, r.particle_count) << method_name(m);
      double sum = 0;
      for (const StageTime& s : r.stages) sum += s.seconds;
      EXPECT_LE(sum, r.seconds * 1.0001 + 1e-6) << method_name(m);
    }
  }
}

TEST(Registry, HprReportsItsViewpointsAndStages) {
  const MethodResult r = find_boundary(ball(), 3, default_options(Method::hpr, 1.0));
  const DetectResult d = detect_boundary(ball(), 3, {.rho = 1.0});
  EXPECT_EQ(r.viewpoint_count, d.viewpoint_count());
  EXPECT_EQ(r.cavity_viewpoint_count, d.cavity_viewpoint_count);
  EXPECT_GT(r.cavity_viewpoint_count, 0u) << "the ball's cavity";
  ASSERT_EQ(r.viewpoints.size(), d.viewpoints.size());
  ASSERT_EQ(r.stages.size(), 3u);
  EXPECT_EQ(r.stages[0].name, "grid");
  EXPECT_EQ(r.stages[2].name, "visibility");
}

TEST(Registry, FinderReusedAcrossFramesAndMethodsMatchesFreshCalls) {
  BoundaryFinder finder;
  const std::vector<double> small = test::lattice_ball(3.0, 1.0, 0.2);
  for (int round = 0; round < 2; ++round)
    for (Method m : all_methods())
      for (const auto* c : {&ball(), &small})
        EXPECT_EQ(finder.run(*c, 3, default_options(m, 1.0)).is_boundary,
                  find_boundary(*c, 3, default_options(m, 1.0)).is_boundary)
            << method_name(m);
}

TEST(Registry, DefaultsFollowThePapersConvention) {
  EXPECT_EQ(std::get<DetectOptions>(default_options(Method::hpr, 0.5, 3)).rho, 0.5);
  EXPECT_EQ(std::get<DetectOptions>(default_options(Method::hpr, 0.5, 3)).threads, 3);
  EXPECT_EQ(std::get<ExactOptions>(default_options(Method::exact, 0.5)).rho, 0.5);
  EXPECT_EQ(std::get<MullerOptions>(default_options(Method::muller, 0.5)).h, 1.0);  // poly6 support 2 rho
  EXPECT_EQ(std::get<HeOptions>(default_options(Method::he, 0.5)).h, 0.5);
  EXPECT_EQ(std::get<OrthmannOptions>(default_options(Method::orthmann, 0.5)).h, 0.5);
  EXPECT_EQ(std::get<MarroneOptions>(default_options(Method::marrone, 0.5)).h, 0.5);
  for (Method m : all_methods()) EXPECT_EQ(method_of(default_options(m, 1.0)), m);
}

TEST(Registry, NamesParseIgnoringCaseAndUnknownOnesListTheValidNames) {
  for (Method m : all_methods()) {
    std::string upper(method_name(m));
    for (char& ch : upper) ch = static_cast<char>(std::toupper(ch));
    EXPECT_EQ(parse_method(upper), m);
    EXPECT_EQ(parse_method(method_name(m)), m);
    EXPECT_FALSE(method_summary(m).empty());
  }
  try {
    parse_method("hrp");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'hrp'"), std::string::npos) << what;
    for (Method m : all_methods()) EXPECT_NE(what.find(method_name(m)), std::string::npos) << what;
  }
}

std::string error_of(Method m, std::vector<double> c, int dim, MethodOptions o) {
  try {
    find_boundary(c, dim, o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error for " + std::string(method_name(m)) + ")";
}

// One validator: the same bad input gets the same message from every method, after its name.
TEST(Registry, BadPositionsGetOneWordingFromEveryMethod) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<std::pair<std::vector<double>, int>> cases = {
      {{0, 0, 0, 1, nan, 0}, 3}, {{0, 0, 0}, 4}, {{0, 0, 0, 1}, 3}, {{0, 0, 1, 0, 0, 1.0 / 0.0}, 2}};
  for (const auto& [c, dim] : cases) {
    const std::string reference = error_of(Method::hpr, c, dim, default_options(Method::hpr, 1.0)).substr(5);
    EXPECT_FALSE(reference.empty());
    for (Method m : all_methods()) {
      const std::string prefix = std::string(method_name(m)) + ": ";
      EXPECT_EQ(error_of(m, c, dim, default_options(m, 1.0)), prefix + reference);
    }
  }
  EXPECT_NE(error_of(Method::exact, {0, 0, 0, 1, nan, 0}, 3, default_options(Method::exact, 1.0))
                .find("particle 1"),
            std::string::npos);
}

TEST(Registry, OutOfRangeOptionsNameTheMethodAndTheOption) {
  for (Method m : all_methods()) {
    for (double rho : {0.0, -1.0, std::numeric_limits<double>::infinity()}) {
      const std::string what = error_of(m, {0, 0, 0}, 3, default_options(m, rho));
      EXPECT_EQ(what.rfind(std::string(method_name(m)) + ": ", 0), 0u) << what;
      EXPECT_TRUE(what.find("rho must be") != std::string::npos ||
                  what.find("h must be") != std::string::npos)
          << what;
    }
    const std::string what = error_of(m, {0, 0, 0}, 3, default_options(m, 1.0, -2));
    EXPECT_NE(what.find(std::string(method_name(m)) + ": threads must be 0 (all cores) to 1024 (got -2)"),
              std::string::npos)
        << what;
  }
  MethodOptions o = default_options(Method::hpr, 1.0);
  std::get<DetectOptions>(o).gamma = 0.5;
  EXPECT_EQ(error_of(Method::hpr, {0, 0, 0}, 3, o), "hpr: gamma must be a finite number > 1 (got 0.5)");
  o = default_options(Method::marrone, 1.0);
  std::get<MarroneOptions>(o).lambda_surface = 0.9;
  EXPECT_NE(
      error_of(Method::marrone, {0, 0, 0}, 3, o).find("marrone: lambda_surface must be <= lambda_interior"),
      std::string::npos);
}

}  // namespace
}  // namespace brink
