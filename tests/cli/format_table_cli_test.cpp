// The format table (brink/formats.hpp) is what the CLI says and does: every extension a reader takes
// is in every command's input help, every writer's in the output help; extensions are compared in any
// case.
#include <gtest/gtest.h>

#include "brink/formats.hpp"
#include "cli/cli_support.hpp"
#include "support/coordinate_rows.hpp"
#include "support/shapes.hpp"

namespace brink {
namespace {

TEST(FormatTableCli, HelpNamesEveryExtensionAndFormatTheTableHas) {
  test::Scratch dir;
  for (const char* command : {"detect", "eval", "compare", "reconstruct"}) {
    const auto r = dir.brink(std::string(command) + " --help");
    ASSERT_EQ(r.code, 0) << command;
    for (const io::FileFormat& f : io::file_formats()) {
      if (!f.reads_as.empty()) {
        EXPECT_NE(r.out.find(std::string(f.extension) + " "), std::string::npos)
            << command << " " << f.extension;
        EXPECT_NE(r.out.find(std::string(f.reads_as)), std::string::npos)
            << command << " --format " << f.reads_as;
      }
    }
    // Every gzip-compressed name the readers take, and standard input.
    for (const std::string& gz : io::gzip_extensions())
      EXPECT_NE(r.out.find(gz + " "), std::string::npos) << command << " " << gz;
    EXPECT_NE(r.out.find("- reads standard input"), std::string::npos) << command;
  }
  const auto detect = dir.brink("detect --help");
  const auto reconstruct = dir.brink("reconstruct --help");
  for (const io::FileFormat& f : io::file_formats()) {
    const std::string name(f.extension.substr(1));
    if (!f.particles_as.empty() && f.alias_of.empty()) {
      EXPECT_NE(detect.out.find(name), std::string::npos) << "detect --output-format " << name;
    }
    if (!f.mesh_as.empty() || !f.curves_as.empty()) {
      EXPECT_NE(reconstruct.out.find(name), std::string::npos) << "reconstruct --output-format " << name;
    }
  }
}

TEST(FormatTableCli, ExtensionsInAnyCaseChooseTheSameFormat) {
  test::Scratch dir;
  const std::vector<double> ball = test::lattice_ball(3.0, 0.5, 0.2);
  dir.write("BALL.XYZ", test::coordinate_rows(ball, 3));
  auto r = dir.brink("detect BALL.XYZ -o lower.ply --rho 0.6 --normals -q");
  ASSERT_EQ(r.code, 0) << r.err;
  r = dir.brink("detect BALL.XYZ -o UPPER.PLY --rho 0.6 --normals -q");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(test::slurp(dir / "lower.ply"), test::slurp(dir / "UPPER.PLY"));
  r = dir.brink("detect BALL.XYZ --output-dir out --output-format VTU --rho 0.6 -q");
  EXPECT_EQ(r.code, 1) << "--output-format names are lower case";
  r = dir.brink("reconstruct BALL.XYZ -o MESH.OBJ --rho 0.6 -q");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "MESH.OBJ"));
}

}  // namespace
}  // namespace brink
