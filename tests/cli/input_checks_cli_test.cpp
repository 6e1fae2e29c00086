// The checks that keep a run from a silently wrong answer, through the binary: --rho auto, planar
// data, --dim 2 on a varying z, boundary fractions that point to a wrong rho, named columns, and the
// names of mistyped options and subcommands.
#include <gtest/gtest.h>

#include <cstdio>

#include "brink/detect.hpp"
#include "brink/io.hpp"
#include "brink/sampling.hpp"
#include "cli/cli_support.hpp"
#include "support/coordinate_rows.hpp"
#include "support/shapes.hpp"

namespace brink {
namespace {

std::vector<std::uint8_t> hpr(const std::vector<double>& c, int dim, double rho) {
  DetectOptions o;
  o.rho = rho;
  return detect_boundary(c, dim, o).is_boundary;
}

TEST(InputChecksCli, RhoAutoEstimatesFromTheSamplingAndSaysSo) {
  test::Scratch dir;
  const auto ball = test::lattice_ball(4.0, 0.5, 0.2);
  dir.write("ball.xyz", test::coordinate_rows(ball, 3));
  const auto r = dir.brink("detect ball.xyz -o out.txt --rho auto");
  ASSERT_EQ(r.code, 0) << r.err;
  const double rho = estimate_rho(ball, 3);
  EXPECT_NE(r.err.find("--rho auto: rho = "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("estimated from the sampling"), std::string::npos) << r.err;
  EXPECT_EQ(test::read_flags(dir / "out.txt"), hpr(ball, 3, rho));
}

TEST(InputChecksCli, RhoAutoTakesTheFilesSmoothingLength) {
  test::Scratch dir;
  const auto disk = test::lattice_disk(5.0, 0.5, 0.2);
  std::string text = "x y h\n";
  for (std::size_t i = 0; i < disk.size(); i += 2)
    text += test::coordinate_rows({disk[i], disk[i + 1], i % 4 == 0 ? 0.7 : 0.65}, 3);
  dir.write("sph.csv", text);
  const auto r = dir.brink("detect sph.csv -o out.txt --rho auto");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("smoothing length 'h' (median)"), std::string::npos) << r.err;
  // The even particles have 0.7, the odd 0.65: the median (the element at n / 2) is 0.7.
  EXPECT_EQ(test::read_flags(dir / "out.txt"), hpr(disk, 2, 0.7));
  EXPECT_EQ(dir.brink("eval sph.csv --rho auto --json").code, 0);
}

TEST(InputChecksCli, PlanarThreeDimensionalDataIsRefusedWithTheWayOut) {
  test::Scratch dir;
  const auto disk = test::lattice_disk(5.0, 0.5, 0.2);
  std::string flat, side;
  for (std::size_t i = 0; i < disk.size(); i += 2) {
    flat += test::coordinate_rows({disk[i], disk[i + 1], 0.0}, 3);
    side += test::coordinate_rows({1.5, disk[i], disk[i + 1]}, 3);
  }
  dir.write("flat.xyz", flat);
  dir.write("side.xyz", side);
  auto r = dir.brink("detect flat.xyz -o out.txt --rho 0.6");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("flat.xyz: planar: every particle has z = 0"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("use --dim 2"), std::string::npos) << r.err;
  r = dir.brink("detect side.xyz -o out.txt --rho 0.6");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("every particle has x = 1.5"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out.txt"));
  // The ways out give the 2-D answer.
  ASSERT_EQ(dir.brink("detect flat.xyz -o a.txt --rho 0.6 --dim 2").code, 0);
  EXPECT_EQ(test::read_flags(dir / "a.txt"), hpr(disk, 2, 0.6));
  ASSERT_EQ(dir.brink("detect side.xyz -o b.txt --rho 0.6 --dim 2").code, 0);  // x dropped: (y, z)
  EXPECT_EQ(test::read_flags(dir / "b.txt"), hpr(disk, 2, 0.6));
  ASSERT_EQ(dir.brink("detect side.xyz -o c.txt --rho 0.6 --columns 2,3").code, 0);
  EXPECT_EQ(test::read_flags(dir / "c.txt"), hpr(disk, 2, 0.6));
}

TEST(InputChecksCli, DimTwoOnAVaryingZNeedsDropZ) {
  test::Scratch dir;
  const auto ball = test::lattice_ball(4.0, 0.5, 0.2);
  dir.write("ball.xyz", test::coordinate_rows(ball, 3));
  auto r = dir.brink("detect ball.xyz -o out.txt --rho 0.6 --dim 2");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("--dim 2 would drop z"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out.txt"));
  r = dir.brink("detect ball.xyz -o out.txt --rho 0.6 --dim 2 --drop-z");
  ASSERT_EQ(r.code, 0) << r.err;
  std::vector<double> xy;
  for (std::size_t i = 0; i < ball.size(); i += 3) xy.insert(xy.end(), {ball[i], ball[i + 1]});
  EXPECT_EQ(test::read_flags(dir / "out.txt"), hpr(xy, 2, 0.6));
}

TEST(InputChecksCli, ImplausibleBoundaryFractionsWarnButExitZero) {
  test::Scratch dir;
  const auto ball = test::lattice_ball(6.0, 0.5, 0.2);
  ASSERT_GT(ball.size() / 3, 1000u);
  dir.write("ball.xyz", test::coordinate_rows(ball, 3));
  auto r = dir.brink("detect ball.xyz -o radius.txt --rho 0.25");  // a particle radius, not h
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: ball.xyz:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("below the particle spacing"), std::string::npos) << r.err;
  r = dir.brink("detect ball.xyz -o right.txt --rho 0.6");
  ASSERT_EQ(r.code, 0);
  EXPECT_EQ(r.err, "");
}

TEST(InputChecksCli, DualSphysicsCsvIsReadByItsColumnNames) {
  test::Scratch dir;
  const std::string fixture = std::string(BRINK_SOURCE_DIR) + "/tests/io/data/dualsphysics_partvtk.csv";
  const auto r = dir.brink("detect '" + fixture + "' -o out.ply --rho 0.012");
  ASSERT_EQ(r.code, 0) << r.err;
  const io::ParticleData in = io::read_particles(fixture);
  const io::ParticleData out = io::read_particles(dir / "out.ply");
  EXPECT_EQ(out.coordinates, in.coordinates);
  std::vector<std::string> names;
  for (const auto& a : io::describe_attributes(out)) names.push_back(a.name);
  EXPECT_EQ(names, (std::vector<std::string>{"Idp", "Vel.x", "Vel.y", "Vel.z", "Rhop", "Type", "boundary"}));
  const auto bad = dir.brink("detect '" + fixture + "' -o o.txt --rho 0.012 --columns Pos.x,Pos.q");
  EXPECT_EQ(bad.code, 1);
  EXPECT_NE(bad.err.find("no column named 'Pos.q'"), std::string::npos) << bad.err;
  // The library names the option as Python does (`columns`); the CLI says the flag that was typed.
  EXPECT_NE(bad.err.find("--columns: no column named"), std::string::npos) << bad.err;
  EXPECT_EQ(bad.err.find('`'), std::string::npos) << bad.err;
}

TEST(InputChecksCli, MistypedNamesAreNamedWithTheNearestValidOne) {
  test::Scratch dir;
  dir.write("ok.xyz", test::coordinate_rows(test::lattice_ball(3.0, 0.5), 3));
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"detect ok.xyz -o out.txt --roh 1", "detect: unknown option '--roh' (did you mean --rho?)"},
      {"detect ok.xyz -o out.txt --rho 1 --thread 2", "(did you mean --threads?)"},
      {"eval ok.xyz --rho 1 --methd exact", "(did you mean --method?)"},
      {"detetc ok.xyz", "unknown subcommand 'detetc' (did you mean detect?)"},
      {"reconstrct ok.xyz", "(did you mean reconstruct?)"},
      {"detect ok.xyz -o out.txt --rho 1 --frobnicate", "unknown option '--frobnicate'\n"},
      {"detect ok.xyz -o out.vtk --output-format ply --rho 1",
       "--output-format ply conflicts with -o out.vtk"},
      {"reconstruct ok.xyz -o out.ply --output-format stl --rho 1",
       "--output-format stl conflicts with -o out.ply"},
  };
  for (const auto& [args, message] : cases) {
    const auto r = dir.brink(args);
    EXPECT_EQ(r.code, 1) << args;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << "\n" << r.err;
  }
  EXPECT_EQ(dir.brink("detect ok.xyz -o out.vtk --output-format vtk --rho 1 -q").code, 0);
  EXPECT_EQ(dir.brink("detect ok.xyz -o out.txt --rho=1 -q").code, 0);  // --name=value is known too
}

}  // namespace
}  // namespace brink
