// The optional parts through the binary: --version lists each as this build has it, and a part left
// out (BRINK_WITH_*=OFF) is refused where it is asked for: exit 1, one message naming the file (or
// mpirun), what is missing and how to get it, and no output written. Each refusal test skips in a
// build that has the part (hdf5_reader_test.cpp, npz_reader_test.cpp, reconstruct_cli_test.cpp and
// tests/mpi run then).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "brink/features.hpp"
#include "cli/cli_support.hpp"
#include "support/shapes.hpp"

namespace brink {
namespace {

std::string ball_xyz() {
  std::string s;
  const std::vector<double> c = test::lattice_ball(4.0, 1.0, 0.2);
  for (std::size_t i = 0; i < c.size(); i += 3) s += fmt::format("{} {} {}\n", c[i], c[i + 1], c[i + 2]);
  return s;
}

TEST(OptionalPartsCli, VersionListsEachPartAsBuilt) {
  test::Scratch dir;
  const test::Run r = dir.brink("--version");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("brink 0.1.0\noptional parts:\n", 0), 0u) << r.out;
  ASSERT_EQ(features().size(), 4u);
  for (const Feature& f : features()) {
    const std::string line = fmt::format("\n  {:<7}{:<4}{}", f.name, f.built ? "ON" : "OFF", f.serves);
    EXPECT_NE(r.out.find(line), std::string::npos) << f.name << " in\n" << r.out;
    EXPECT_EQ(r.out.find(fmt::format("rebuild with {}", f.package)) != std::string::npos, !f.built) << r.out;
  }
}

TEST(OptionalPartsCli, Hdf5InputWithoutHdf5) {
  if (has_feature("hdf5")) GTEST_SKIP() << "built with HDF5";
  test::Scratch dir;
  dir.write("f.hdf5", std::string("\x89HDF\r\n\x1a\n", 8) + std::string(100, '\0'));
  const auto before = dir.files();
  const test::Run r = dir.brink("detect f.hdf5 -o out.ply --rho 1");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err,
            "brink: error: f.hdf5: this brink was built without HDF5 (.h5 .hdf5 input, PySPH): rebuild with "
            "libhdf5-dev installed (BRINK_WITH_HDF5=ON)\n");
  EXPECT_EQ(dir.files(), before);
}

TEST(OptionalPartsCli, NpzInputWithoutLibzip) {
  if (has_feature("npz")) GTEST_SKIP() << "built with libzip";
  test::Scratch dir;
  dir.write("dump.npz", std::string("PK\x05\x06", 4) + std::string(18, '\0'));
  const auto before = dir.files();
  const test::Run r = dir.brink("detect dump.npz -o out.ply --rho 1");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err,
            "brink: error: dump.npz: this brink was built without libzip (.npz input, numpy and PySPH): "
            "rebuild with libzip-dev installed (BRINK_WITH_NPZ=ON)\n");
  EXPECT_EQ(dir.files(), before);
}

TEST(OptionalPartsCli, PoissonWithoutOpen3D) {
  if (has_feature("open3d")) GTEST_SKIP() << "built with Open3D";
  test::Scratch dir;
  dir.write("ball.xyz", ball_xyz());
  const auto before = dir.files();
  const test::Run r = dir.brink("reconstruct ball.xyz -o ball.ply --rho 1.5 --surface poisson");
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(
      r.err,
      "brink: error: ball.xyz: surface: Screened Poisson: this brink was built without Open3D (Screened "
      "Poisson surfaces, --surface poisson): rebuild with libopen3d-dev installed "
      "(BRINK_WITH_OPEN3D=ON)\n");
  EXPECT_EQ(dir.files(), before);
  // The band surface, the default, needs no Open3D.
  const test::Run band = dir.brink("reconstruct ball.xyz -o ball.ply --rho 1.5");
  EXPECT_EQ(band.code, 0) << band.err;
  EXPECT_NE(band.out.find("closed manifold, 1 component"), std::string::npos) << band.out;
}

// mpirun sets these in every process it starts (Open MPI's names); without MPI each process would run
// the whole command alone, all writing the same output.
TEST(OptionalPartsCli, SeveralRanksWithoutMpi) {
  if (has_feature("mpi")) GTEST_SKIP() << "built with MPI (tests/mpi runs mpirun)";
  test::Scratch dir;
  dir.write("ball.xyz", ball_xyz());
  const auto before = dir.files();
  const std::string detect = test::brink_line("detect ball.xyz -o flags.txt --rho 1.5 -q");
  const test::Run first = test::run_in(dir.path(), "OMPI_COMM_WORLD_SIZE=2 OMPI_COMM_WORLD_RANK=0 " + detect);
  EXPECT_EQ(first.code, 1);
  EXPECT_EQ(first.err,
            "brink: error: mpirun: this brink was built without MPI (mpirun -np P brink ...): rebuild with "
            "libopenmpi-dev installed (BRINK_WITH_MPI=ON); or run brink without mpirun\n");
  const test::Run second =
      test::run_in(dir.path(), "OMPI_COMM_WORLD_SIZE=2 OMPI_COMM_WORLD_RANK=1 " + detect);
  EXPECT_EQ(second.code, 1);
  EXPECT_EQ(second.err, "");  // one message for the job, rank 0's
  EXPECT_EQ(dir.files(), before);
  // One rank is a plain run.
  const test::Run one = test::run_in(dir.path(), "OMPI_COMM_WORLD_SIZE=1 OMPI_COMM_WORLD_RANK=0 " + detect);
  EXPECT_EQ(one.code, 0) << one.err;
  EXPECT_EQ(test::read_flags(dir / "flags.txt").size(), test::lattice_ball(4.0, 1.0, 0.2).size() / 3);
}

}  // namespace
}  // namespace brink
