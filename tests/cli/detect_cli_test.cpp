// brink detect through the binary: every input format gives the library's flags, outputs keep the
// input attributes, batches write one file per frame, and bad input exits 1 writing nothing.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>

#include "brink/detect.hpp"
#include "brink/io.hpp"
#include "brink/method.hpp"
#include "cli/cli_support.hpp"
#include "support/coordinate_rows.hpp"
#include "support/shapes.hpp"

namespace brink {
namespace {

const std::string rho = "0.6";

std::vector<std::uint8_t> library_flags(const std::vector<double>& c, int dim) {
  DetectOptions o;
  o.rho = std::stod(rho);
  return detect_boundary(c, dim, o).is_boundary;
}

TEST(DetectCli, TextInputsGiveTheLibraryFlags) {
  test::Scratch dir;
  const auto ball = test::lattice_ball(4.0, 0.5, 0.2);
  const auto disk = test::lattice_disk(5.0, 0.5, 0.2);
  dir.write("ball.xyz", "# a jittered ball\n" + test::coordinate_rows(ball, 3));
  dir.write("disk.csv", "x,y\n" + test::coordinate_rows(disk, 2, ","));
  dir.write("disk.dat", test::coordinate_rows(disk, 2, "\t"));
  auto r = dir.brink("detect ball.xyz -o ball.txt --rho " + rho);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("ball.xyz: " + std::to_string(ball.size() / 3) + " particles"), std::string::npos)
      << r.out;
  EXPECT_EQ(test::read_flags(dir / "ball.txt"), library_flags(ball, 3));
  for (const char* name : {"disk.csv", "disk.dat"}) {
    r = dir.brink(std::string("detect ") + name + " -o out.txt --rho " + rho);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(test::read_flags(dir / "out.txt"), library_flags(disk, 2)) << name;
  }
  // A 3-column file read as 2D takes the first two columns (its z varies: dropped on purpose).
  r = dir.brink("detect ball.xyz -o flat.txt --dim 2 --drop-z --rho " + rho);
  ASSERT_EQ(r.code, 0) << r.err;
  std::vector<double> xy;
  for (std::size_t i = 0; i < ball.size(); i += 3) xy.insert(xy.end(), {ball[i], ball[i + 1]});
  EXPECT_EQ(test::read_flags(dir / "flat.txt"), library_flags(xy, 2));
}

// splashsurf's -r/--particle-radius is the same length as --rho, halved: -r r gives rho = 2r's flags.
TEST(DetectCli, ParticleRadiusIsHalfOfRho) {
  test::Scratch dir;
  const std::vector<double> ball = test::lattice_ball(3.0, 0.5, 0.2);
  dir.write("ball.xyz", test::coordinate_rows(ball, 3));
  auto r = dir.brink("detect ball.xyz -o radius.txt -r 0.3");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(test::read_flags(dir / "radius.txt"), library_flags(ball, 3));  // library_flags: rho 0.6
  r = dir.brink("detect ball.xyz -o long.txt --particle-radius 0.3");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(test::read_flags(dir / "long.txt"), library_flags(ball, 3));
  const std::vector<std::pair<std::string, std::string>> refused = {
      {"detect ball.xyz -o x.txt", "brink: error: --rho (or -r/--particle-radius) is required"},
      {"detect ball.xyz -o x.txt -r 0.3 --rho 0.6", "brink: error: --rho excludes --particle-radius"},
      {"detect ball.xyz -o x.txt -r -0.3", "-r/--particle-radius"},
      {"detect ball.xyz -o x.txt -r nan", "is not a radius > 0"},
  };
  for (const auto& [args, message] : refused) {
    r = dir.brink(args);
    EXPECT_EQ(r.code, 1) << args;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << "\n" << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "x.txt")) << args;
  }
}

TEST(DetectCli, PlyAndVtkRoundTripsKeepAttributesAndAddBoundary) {
  test::Scratch dir;
  const auto ball = test::lattice_ball(4.0, 0.5, 0.2);
  dir.write("ball.xyz", "x y z\n" + test::coordinate_rows(ball, 3));
  const auto expected = library_flags(ball, 3);
  for (const std::string ext : {"ply", "vtk"}) {
    auto r = dir.brink("detect ball.xyz -o ball." + ext + " --rho " + rho);
    ASSERT_EQ(r.code, 0) << r.err;
    // Read the result back as input: same positions, so the same flags, and 'boundary' is kept.
    r = dir.brink("detect ball." + ext + " -o again.txt --rho " + rho);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(test::read_flags(dir / "again.txt"), expected) << ext;
    const auto data = io::read_particles(dir / ("ball." + ext));
    EXPECT_EQ(data.size(), ball.size() / 3);
    bool has_boundary = false;
    for (const auto& a : io::describe_attributes(data)) has_boundary |= a.name == "boundary";
    EXPECT_TRUE(has_boundary) << ext;
    r = dir.brink("detect ball." + ext + " -o only." + ext + " --boundary-only --rho " + rho);
    ASSERT_EQ(r.code, 0) << r.err;
    std::size_t boundary = 0;
    for (auto f : expected) boundary += f;
    EXPECT_EQ(io::read_particles(dir / ("only." + ext)).size(), boundary) << ext;
  }
}

TEST(DetectCli, BatchWritesOneOutputPerFrameAndASummaryLineEach) {
  test::Scratch dir;
  for (int f = 0; f < 3; ++f)
    dir.write("frame" + std::to_string(f) + ".xyz",
              test::coordinate_rows(test::lattice_ball(3.0 + f, 0.5, 0.2, 0.0, f + 1), 3));
  const auto r = dir.brink("detect frame0.xyz frame1.xyz frame2.xyz --output-dir out --rho " + rho);
  ASSERT_EQ(r.code, 0) << r.err;
  for (int f = 0; f < 3; ++f) {
    const auto c = test::lattice_ball(3.0 + f, 0.5, 0.2, 0.0, f + 1);
    EXPECT_EQ(test::read_flags(dir / ("out/frame" + std::to_string(f) + ".txt")), library_flags(c, 3));
    EXPECT_NE(r.out.find("frame" + std::to_string(f) + ".xyz: "), std::string::npos);
  }
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 4);  // and the total line
  EXPECT_NE(r.out.find("total: 3 frames"), std::string::npos) << r.out;
}

TEST(DetectCli, BgeoFramesGiveBgeoOutputsWithTheBoundaryAsAnIntAttribute) {
  test::Scratch dir;
  const auto ball = test::lattice_ball(4.0, 0.5, 0.3);
  io::ParticleData data;
  data.dim = 3;
  data.coordinates = ball;
  io::write_particles(dir / "a.bgeo", data, {});
  io::write_particles(dir / "b.bgeo.gz", data, {});
  const auto r = dir.brink("detect a.bgeo b.bgeo.gz --output-dir out --rho " + rho);
  ASSERT_EQ(r.code, 0) << r.err;
  io::ParticleData in_floats = io::read_particles(dir / "a.bgeo");  // positions as BGEO's float32
  for (const char* name : {"out/a.bgeo", "out/b.bgeo.gz"}) {
    const io::ParticleData back = io::read_particles(dir / name);
    const auto attributes = io::attribute_values(back);
    ASSERT_EQ(attributes.size(), 1u) << name;
    EXPECT_EQ(attributes[0].info.name, "boundary");
    EXPECT_EQ(attributes[0].info.type, brink::io::AttributeType::int32);
    std::vector<std::uint8_t> flags(back.size());
    for (std::size_t i = 0; i < flags.size(); ++i) {
      std::int32_t v;
      std::memcpy(&v, attributes[0].bytes.data() + 4 * i, 4);
      flags[i] = static_cast<std::uint8_t>(v);
    }
    EXPECT_EQ(flags, library_flags(in_floats.coordinates, 3)) << name;
  }
  EXPECT_EQ(dir.brink("detect a.bgeo -o c.vtk --label-colours --rho " + rho).code, 1);
  // Extensions count in any case, as the writers choose formats.
  EXPECT_EQ(dir.brink("detect a.bgeo -o C.PLY --label-colours --rho " + rho).code, 0);
  EXPECT_EQ(io::read_particles(dir / "C.PLY").size(), in_floats.size());
}

TEST(DetectCli, ThreadCountDoesNotChangeTheOutput) {
  test::Scratch dir;
  dir.write("ball.xyz", test::coordinate_rows(test::lattice_ball(5.0, 0.5, 0.3, 1.5), 3));
  ASSERT_EQ(dir.brink("detect ball.xyz -o one.ply --threads 1 --rho " + rho).code, 0);
  ASSERT_EQ(dir.brink("detect ball.xyz -o two.ply --threads 2 --rho " + rho).code, 0);
  EXPECT_EQ(test::slurp(dir / "one.ply"), test::slurp(dir / "two.ply"));
}

TEST(DetectCli, ViewpointsFileHoldsEveryViewpoint) {
  test::Scratch dir;
  const auto ball = test::lattice_ball(4.0, 0.5, 0.2);
  dir.write("ball.xyz", test::coordinate_rows(ball, 3));
  DetectOptions o;
  o.rho = std::stod(rho);
  const std::size_t expected = detect_boundary(ball, 3, o).viewpoint_count();
  // Any particle output that keeps positions; .txt as "x y z kind" rows.
  for (const std::string name : {"views.ply", "views.txt", "VIEWS.TXT", "views.vtu", "views.bgeo"}) {
    const auto r = dir.brink("detect ball.xyz -o ball.txt --viewpoints " + name + " --rho " + rho);
    ASSERT_EQ(r.code, 0) << name << "\n" << r.err;
    EXPECT_EQ(io::read_particles(dir / name).size(), expected) << name;
  }
}

// Every bad call: exit code 1, a message naming the file (and the place), and no output file.
void expect_rejected(const test::Scratch& dir, const std::string& args, const std::string& message) {
  const auto before = dir.files();
  const auto r = dir.brink(args);
  EXPECT_EQ(r.code, 1) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(message), std::string::npos) << args << "\nstderr: " << r.err;
  EXPECT_EQ(dir.files(), before) << args << " left a file behind";
}

TEST(DetectCli, BadInputExitsOneAndWritesNothing) {
  test::Scratch dir;
  dir.write("ok.xyz", test::coordinate_rows(test::lattice_ball(3.0, 0.5), 3));
  dir.write("empty.xyz", "");
  dir.write("nan.xyz", "0 0 0\n1 nan 0\n");
  dir.write("ragged.xyz", "0 0 0\n1 1\n");
  dir.write("words.xyz", "0 0 0\n1 x 0\n");
  dir.write("bad.ply",
            "ply\nformat binary_little_endian 1.0\nelement vertex 10\nproperty float x\nproperty float y\n"
            "property float z\nend_header\n" +
                std::string(50, '\0'));
  dir.write("bad.vtk", "# vtk DataFile Version 4.2\nx\nBINARY\nDATASET POLYDATA\nPOINTS 10 float\n" +
                           std::string(20, '\0'));
  dir.write("unknown.abc", "0 0 0\n");
  expect_rejected(dir, "detect missing.xyz -o out.txt --rho 1", "missing.xyz");
  expect_rejected(dir, "detect empty.xyz -o out.txt --rho 1", "empty.xyz");
  expect_rejected(dir, "detect nan.xyz -o out.txt --rho 1", "line 2");
  expect_rejected(dir, "detect ragged.xyz -o out.txt --rho 1", "line 2");
  expect_rejected(dir, "detect words.xyz -o out.txt --rho 1", "line 2");
  expect_rejected(dir, "detect bad.ply -o out.txt --rho 1", "bad.ply");
  expect_rejected(dir, "detect bad.vtk -o out.txt --rho 1", "bad.vtk");
  expect_rejected(dir, "detect unknown.abc -o out.txt --rho 1", "unknown.abc");
  expect_rejected(dir, "detect ok.xyz -o out.txt --rho 0", "rho");
  expect_rejected(dir, "detect ok.xyz -o out.txt --rho -2", "rho");
  expect_rejected(dir, "detect ok.xyz -o out.txt", "--rho");
  expect_rejected(
      dir, "detect ok.xyz -o out.abc --rho 1",
      "out.abc: unknown output extension '.abc' (expected .xyz, .txt, .csv, .out, .ply, .vtk, .vtu, .vtp, "
      ".bgeo, .bgeo.gz)");
  expect_rejected(
      dir, "detect ok.xyz -o out.txt --viewpoints v.out --rho 1",
      "v.out: unknown output extension '.out' (expected .xyz, .txt, .csv, .ply, .vtk, .vtu, .vtp, .bgeo, "
      ".bgeo.gz)");
  expect_rejected(dir, "detect ok.xyz -o ok.xyz --format text --rho 1", "");
  expect_rejected(dir, "detect ok.xyz ok.xyz -o out.txt --rho 1", "--output-dir");
  expect_rejected(dir, "detect ok.xyz -o nodir/out.txt --rho 1", "nodir");
  expect_rejected(dir, "detect ok.xyz -o out.txt --rho 1 --param marrone.nonsense=1 --method marrone",
                  "nonsense");
}

// The registry's names and checks reach the command line: the message names what was wrong and lists
// what would have been right.
TEST(DetectCli, MethodAndParameterMistakesNameTheValidChoices) {
  test::Scratch dir;
  dir.write("ok.xyz", test::coordinate_rows(test::lattice_ball(3.0, 0.5), 3));
  dir.write("in_the_way", "a file where the output folder should go");
  expect_rejected(dir, "detect ok.xyz -o out.txt --rho 1 --method hrp", "expected one of hpr, exact, muller");
  expect_rejected(dir, "detect ok.xyz -o out.txt --rho 1 --param marrone.lamda=1",
                  "unknown parameter 'lamda' (valid: h, lambda_surface, lambda_interior");
  expect_rejected(dir, "detect ok.xyz -o out.txt --rho 1 --param bogus.x=1", "unknown method 'bogus'");
  expect_rejected(dir, "detect ok.xyz -o out.txt --rho 1 --param hpr.gamma=x", "gamma expects a number");
  expect_rejected(dir, "detect ok.xyz -o out.txt --rho 1 --method he --gamma 2",
                  "--gamma applies to --method hpr");
  expect_rejected(dir, "detect ok.xyz -o out.txt --rho 1 --flip sideways",
                  "expected one of exponential, spherical");
  expect_rejected(dir, "detect ok.xyz --output-dir in_the_way/sub --rho 1", "in_the_way");
}

TEST(DetectCli, MethodNamesIgnoreCaseAndParametersMatchTheOptionFlags) {
  test::Scratch dir;
  dir.write("ball.xyz", test::coordinate_rows(test::lattice_ball(4.0, 0.5, 0.3), 3));
  ASSERT_EQ(dir.brink("detect ball.xyz -o a.txt --rho 0.5 --method Marrone").code, 0);
  ASSERT_EQ(dir.brink("detect ball.xyz -o b.txt --rho 0.5 --method marrone").code, 0);
  EXPECT_EQ(test::slurp(dir / "a.txt"), test::slurp(dir / "b.txt"));
  ASSERT_EQ(dir.brink("detect ball.xyz -o c.txt --rho 0.5 --gamma 1.6 --no-cavities").code, 0);
  ASSERT_EQ(
      dir.brink(
             "detect ball.xyz -o d.txt --rho 0.5 --param hpr.gamma=1.6 --param hpr.cavity_viewpoints=false")
          .code,
      0);
  EXPECT_EQ(test::slurp(dir / "c.txt"), test::slurp(dir / "d.txt"));
  const MethodOptions o = [] {
    MethodOptions m = default_options(Method::hpr, 0.5);
    set_parameter(m, "gamma", 1.6);
    set_parameter(m, "cavity_viewpoints", false);
    return m;
  }();
  std::string expected;
  for (auto f : find_boundary(test::lattice_ball(4.0, 0.5, 0.3), 3, o).is_boundary)
    expected += f ? "1\n" : "0\n";
  EXPECT_EQ(test::slurp(dir / "c.txt"), expected) << "the CLI gives the library's flags";
}

}  // namespace
}  // namespace brink
