// The four detectors give the same flags, and the same per-particle values, on 1 and 2 threads.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <thread>

#include "brink/methods.hpp"
#include "lattice.hpp"
#include "methods/fields.hpp"
#include "validation/team.hpp"

namespace brink {
namespace {

// A jittered ball, so that sums are not symmetric and rounding order would show.
const std::vector<double>& ball() {
  static const std::vector<double> c = test::lattice_ball(3, 9.0, 0.3);
  return c;
}

// Both outcomes occur, so equal flags are not trivially equal.
void expect_mixed(const std::vector<std::uint8_t>& flag) {
  EXPECT_TRUE(std::count(flag.begin(), flag.end(), 1) > 0);
  EXPECT_TRUE(std::count(flag.begin(), flag.end(), 0) > 0);
}

template <class Options, class Run>
void expect_thread_independent(Options o, Run run) {
  o.threads = 1;
  const std::vector<std::uint8_t> one = run(ball(), 3, o);
  o.threads = 2;
  const std::vector<std::uint8_t> two = run(ball(), 3, o);
  EXPECT_EQ(one, two);
  expect_mixed(one);
}

// What Eigen's own teams read: one thread inside the scope, the caller's value after it, and another
// thread's value untouched meanwhile (the setting is per thread, so concurrent calls do not mix).
TEST(Threads, ThreadLimitSetsTheCallersTeamForItsScope) {
  const int before = omp_get_max_threads();
  int fresh = 0;  // what a new thread starts with (OMP_NUM_THREADS, or the cores)
  std::thread([&] { fresh = omp_get_max_threads(); }).join();
  omp_set_num_threads(3);
  {
    const ThreadLimit limit(1);
    EXPECT_EQ(omp_get_max_threads(), 1);
    int other = 0;
    std::thread([&] { other = omp_get_max_threads(); }).join();
    EXPECT_EQ(other, fresh);
    int team = 0;
#pragma omp parallel
#pragma omp single
    team = omp_get_num_threads();
    EXPECT_EQ(team, 1);
  }
  EXPECT_EQ(omp_get_max_threads(), 3);
  {
    const ThreadLimit limit(0);  // 0: the caller's default
    EXPECT_EQ(omp_get_max_threads(), 3);
  }
  omp_set_num_threads(before);
}

TEST(Threads, FlagsDoNotDependOnThreadCount) {
  expect_thread_independent(MullerOptions{.h = 2.0}, muller_boundary);
  expect_thread_independent(HeOptions{.h = 2.0}, he_boundary);
  expect_thread_independent(OrthmannOptions{.h = 2.0}, orthmann_boundary);
  expect_thread_independent(MarroneOptions{.h = 2.0}, marrone_boundary);
}

TEST(Threads, FieldsAreBitwiseEqual) {
  MarroneOptions m{.h = 2.0};
  m.threads = 1;
  const methods::MarroneFields a = methods::marrone_fields(ball(), 3, m);
  m.threads = 2;
  const methods::MarroneFields b = methods::marrone_fields(ball(), 3, m);
  EXPECT_EQ(a.lambda, b.lambda);
  EXPECT_EQ(a.normal, b.normal);
  EXPECT_EQ(a.reference_density, b.reference_density);

  HeOptions h{.h = 2.0};
  h.threads = 1;
  const methods::HeFields c = methods::he_fields(ball(), 3, h);
  h.threads = 2;
  const methods::HeFields d = methods::he_fields(ball(), 3, h);
  EXPECT_EQ(c.offset_h, d.offset_h);
  EXPECT_EQ(c.density_ratio, d.density_ratio);
}

}  // namespace
}  // namespace brink
