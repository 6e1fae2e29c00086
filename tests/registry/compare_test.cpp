// compare() scores each method against the exact rho-boundary exactly as classify() on separate runs.
#include <gtest/gtest.h>

#include "brink/error.hpp"
#include "brink/method.hpp"
#include "support/shapes.hpp"

namespace brink {
namespace {

TEST(Compare, ScoresEqualSeparateRunsAndTheExactMethodIsPerfect) {
  const std::vector<double> c = test::lattice_ball(5.0, 1.0, 0.3, 2.0, 3);
  const Comparison cmp = compare(c, 3, 1.0);
  const std::vector<std::uint8_t> truth = exact_boundary(c, 3, {.rho = 1.0});
  EXPECT_EQ(cmp.truth, truth);
  ASSERT_EQ(cmp.scores.size(), all_methods().size());
  for (std::size_t k = 0; k < cmp.scores.size(); ++k) {
    const Method m = all_methods()[k];
    const MethodScore& s = cmp.scores[k];
    EXPECT_EQ(s.method, m);
    const MethodResult alone = find_boundary(c, 3, default_options(m, 1.0));
    const ClassificationCounts expected = classify(alone.is_boundary, truth);
    EXPECT_EQ(s.counts.tp, expected.tp) << method_name(m);
    EXPECT_EQ(s.counts.fp, expected.fp) << method_name(m);
    EXPECT_EQ(s.counts.fn, expected.fn) << method_name(m);
    EXPECT_EQ(s.counts.tn, expected.tn) << method_name(m);
    EXPECT_EQ(s.boundary_count, alone.boundary_count);
    EXPECT_EQ(s.counts.tp + s.counts.tn + s.counts.fp + s.counts.fn, c.size() / 3);
  }
  EXPECT_EQ(cmp.scores[1].counts.mc(), 1.0) << "exact against itself";
}

TEST(Compare, TunedOptionsAreUsedAndBadOnesRefusedBeforeAnyWork) {
  const std::vector<double> c = test::lattice_disk(10.0, 1.0, 0.3);
  MethodOptions strict = default_options(Method::muller, 1.0);
  set_parameter(strict, "gradient_threshold", 0.9);
  const std::vector<MethodOptions> methods = {default_options(Method::muller, 1.0), strict};
  const Comparison cmp = compare(c, 2, {.rho = 1.0}, methods);
  EXPECT_GT(cmp.scores[0].boundary_count, cmp.scores[1].boundary_count) << "a higher threshold flags fewer";
  MethodOptions bad = default_options(Method::he, 1.0);
  std::get<HeOptions>(bad).offset_threshold = -1;
  const std::vector<MethodOptions> with_bad = {default_options(Method::hpr, 1.0), bad};
  EXPECT_THROW(compare(c, 2, {.rho = 1.0}, with_bad), InputError);
}

}  // namespace
}  // namespace brink
