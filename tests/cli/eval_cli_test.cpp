// brink eval and compare through the binary: metrics against the exact rho-boundary and given labels.
#include <gtest/gtest.h>

#include "brink/detect.hpp"
#include "brink/exact.hpp"
#include "brink/metrics.hpp"
#include "cli/cli_support.hpp"
#include "support/coordinate_rows.hpp"
#include "support/shapes.hpp"

namespace brink {
namespace {

using test::xyz;

// The number after "key": in a JSON text.
double json_number(const std::string& json, const std::string& key, std::size_t from = 0) {
  const auto at = json.find("\"" + key + "\":", from);
  EXPECT_NE(at, std::string::npos) << key << " missing in " << json;
  return at == std::string::npos ? -1.0 : std::stod(json.substr(at + key.size() + 3));
}

TEST(EvalCli, JsonCountsMatchTheLibrary) {
  test::Scratch dir;
  const auto ball = test::lattice_ball(4.0, 0.5, 0.25);
  dir.write("ball.xyz", xyz(ball));
  const auto r = dir.brink("eval ball.xyz --rho 0.5 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  DetectOptions o;
  o.rho = 0.5;
  ExactOptions e;
  e.rho = 0.5;
  const auto c = classify(detect_boundary(ball, 3, o).is_boundary, exact_boundary(ball, 3, e));
  EXPECT_EQ(json_number(r.out, "tp"), c.tp);
  EXPECT_EQ(json_number(r.out, "tn"), c.tn);
  EXPECT_EQ(json_number(r.out, "fp"), c.fp);
  EXPECT_EQ(json_number(r.out, "fn"), c.fn);
  EXPECT_NEAR(json_number(r.out, "mc"), c.mc(), 1e-6);
  EXPECT_NEAR(json_number(r.out, "recall"), c.recall(), 1e-6);
  EXPECT_NEAR(json_number(r.out, "fpr"), c.fpr(), 1e-6);
  EXPECT_GE(json_number(r.out, "seconds"), 0.0);
}

TEST(EvalCli, ExactAgainstItselfAndGivenLabels) {
  test::Scratch dir;
  const auto ball = test::lattice_ball(3.0, 0.5, 0.25);
  dir.write("ball.xyz", xyz(ball));
  auto r = dir.brink("eval ball.xyz --rho 0.5 --method exact --json");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(json_number(r.out, "mc"), 1.0);
  ASSERT_EQ(dir.brink("detect ball.xyz -o hpr.txt --rho 0.5").code, 0);
  r = dir.brink("eval ball.xyz --rho 0.5 --truth hpr.txt --json -o classes.ply");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(json_number(r.out, "mc"), 1.0);
  EXPECT_EQ(json_number(r.out, "fp"), 0.0);
  EXPECT_TRUE(std::filesystem::exists(dir / "classes.ply"));
  dir.write("short.txt", "0\n1\n");
  r = dir.brink("eval ball.xyz --rho 0.5 --truth short.txt");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("short.txt"), std::string::npos) << r.err;
  dir.write("bad.txt", "0\n2\n");
  r = dir.brink("eval ball.xyz --rho 0.5 --truth bad.txt");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("line 2"), std::string::npos) << r.err;
}

TEST(CompareCli, EachRowEqualsRunningTheMethodAlone) {
  // The committed PySPH dam break frame (data/README.md), at its smoothing length.
  test::Scratch dir;
  std::filesystem::copy_file(std::filesystem::path(BRINK_SOURCE_DIR) / "data/dam_break_2d_t0.4.xyz",
                             dir / "frame.xyz");
  const std::string rho = "0.038973316441317865";
  const auto all = dir.brink("compare frame.xyz --json --rho " + rho);
  ASSERT_EQ(all.code, 0) << all.err;
  for (const std::string m : {"hpr", "exact", "muller", "he", "orthmann", "marrone"}) {
    const auto at = all.out.find("\"method\": \"" + m + "\"");
    ASSERT_NE(at, std::string::npos) << m << " missing in " << all.out;
    const auto alone = dir.brink("eval frame.xyz --json --rho " + rho + " --method " + m);
    ASSERT_EQ(alone.code, 0) << alone.err;
    for (const std::string key : {"recall", "fpr", "mc"})
      EXPECT_EQ(json_number(all.out, key, at), json_number(alone.out, key)) << m << " " << key;
  }
  EXPECT_GT(json_number(all.out, "mc", all.out.find("\"hpr\"")), 0.9) << "HPR on a real dam break frame";
  EXPECT_EQ(dir.brink("compare frame.xyz --rho 0.04 --methods hpr,bogus").code, 1);
}

}  // namespace
}  // namespace brink
