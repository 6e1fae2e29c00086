// mpirun -np P brink detect: bit-identical to the serial run (HPR and exact, 2D and 3D, cavities and
// droplets across rank boundaries, a cut through a dense region), frame farms, and one message for a
// bad input on any rank. P comes from BRINK_MPI_NP (CMake registers one test per P, label "mpi").
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <regex>

#include "brink/io.hpp"
#include "cli/cli_support.hpp"
#include "support/share_frames.hpp"

namespace brink {
namespace {

int ranks() {
  const char* np = std::getenv("BRINK_MPI_NP");
  return np ? std::atoi(np) : 2;
}

// Runs `mpiexec -n P brink ARGS` in the scratch directory.
test::Run mpirun(const test::Scratch& dir, const std::string& args) {
  return test::run_in(dir.path(),
                      std::string(MPIEXEC) + " -n " + std::to_string(ranks()) + " " + test::brink_line(args));
}

void write_frame(const test::Scratch& dir, const std::string& name, const std::vector<double>& c, int dim) {
  io::ParticleData data;
  data.dim = dim;
  data.coordinates = c;
  io::write_particles(dir / name, data, {}, {.format = "ply"});
}

// A dense droplet (spacing 0.35, most of the particles) inside the cavity of the share frame: a
// decomposition balanced by count has to cut through it.
std::vector<double> dense_frame() {
  std::vector<double> c = test::share_frame(3);
  const std::vector<double> dense = test::lattice_ball(2.4, 0.25, 0.3, 0.0, 3);
  c.insert(c.end(), dense.begin(), dense.end());
  return c;
}

std::uint64_t busiest_owned(const std::string& out) {
  std::smatch m;
  EXPECT_TRUE(std::regex_search(out, m, std::regex("ranks, busiest ([0-9,]+) owned \\+ ([0-9,]+) ghosts")))
      << out;
  std::string digits = m[1].str();
  digits.erase(std::remove(digits.begin(), digits.end(), ','), digits.end());
  return std::stoull(digits);
}

TEST(MpiDetect, EqualsTheSerialRunBitForBit) {
  const test::Scratch dir;
  write_frame(dir, "f2.ply", test::share_frame(2), 2);
  write_frame(dir, "f3.ply", test::share_frame(3), 3);
  for (const std::string method : {"hpr", "exact"})
    for (const std::string frame : {"f2", "f3"}) {
      if (ranks() == 1 && (method != "hpr" || frame != "f3")) continue;  // one rank runs the serial path
      const std::string common = frame + ".ply --rho 1 --threads 1 --method " + method;
      ASSERT_EQ(dir.brink("detect " + common + " -o serial.txt").code, 0);
      const test::Run r = mpirun(dir, "detect " + common + " -o shared.txt");
      ASSERT_EQ(r.code, 0) << r.err;
      EXPECT_EQ(test::slurp(dir / "shared.txt"), test::slurp(dir / "serial.txt")) << method << " " << frame;
      if (ranks() > 1)
        EXPECT_NE(r.out.find(std::to_string(ranks()) + " ranks, busiest"), std::string::npos) << r.out;
    }
}

TEST(MpiDetect, ACutThroughADenseDropletChangesNothing) {
  const test::Scratch dir;
  const std::vector<double> c = dense_frame();
  const std::size_t n = c.size() / 3, dense = test::lattice_ball(2.4, 0.25, 0.3, 0.0, 3).size() / 3;
  ASSERT_GT(2 * dense, n);  // the droplet holds most particles: every balanced cut crosses it
  write_frame(dir, "dense.ply", c, 3);
  for (const std::string method : {"hpr", "exact"}) {
    const std::string common = "dense.ply --rho 0.5 --threads 1 --method " + method;
    ASSERT_EQ(dir.brink("detect " + common + " -o serial.ply").code, 0);
    const test::Run r = mpirun(dir, "detect " + common + " -o shared.ply");
    ASSERT_EQ(r.code, 0) << r.err;
    const io::ParticleData serial = io::read_particles(dir / "serial.ply");
    const io::ParticleData shared = io::read_particles(dir / "shared.ply");
    ASSERT_EQ(shared.coordinates, serial.coordinates);
    EXPECT_EQ(test::slurp(dir / "shared.ply"), test::slurp(dir / "serial.ply")) << method;
    // Balanced up to a slab of cells (about a third of a share here).
    if (ranks() > 1) EXPECT_LT(busiest_owned(r.out), n * 3 / (2 * ranks())) << r.out;
  }
}

TEST(MpiDetect, FarmsFramesToTheRanks) {
  const test::Scratch dir;
  std::string list;
  for (int f = 0; f < 5; ++f) {
    write_frame(dir, "frame" + std::to_string(f) + ".ply", test::share_frame(f % 2 ? 2 : 3, 10 + f),
                f % 2 ? 2 : 3);
    list += " frame" + std::to_string(f) + ".ply";
  }
  ASSERT_EQ(dir.brink("detect" + list + " --rho 1 --threads 1 --output-dir serial --output-format txt").code,
            0);
  const test::Run r =
      mpirun(dir, "detect" + list + " --rho 1 --threads 1 --output-dir farm --output-format txt");
  ASSERT_EQ(r.code, 0) << r.err;
  for (int f = 0; f < 5; ++f) {
    const std::string name = "frame" + std::to_string(f) + ".txt";
    EXPECT_EQ(test::slurp(dir / ("farm/" + name)), test::slurp(dir / ("serial/" + name))) << name;
    EXPECT_NE(r.out.find("frame" + std::to_string(f) + ".ply: "), std::string::npos)
        << r.out;  // one line each
  }
}

TEST(MpiDetect, FarmsReconstructToo) {
  const test::Scratch dir;
  std::string list;
  for (int f = 0; f < 3; ++f) {
    write_frame(dir, "disk" + std::to_string(f) + ".ply", test::share_frame(2, 20 + f), 2);
    list += " disk" + std::to_string(f) + ".ply";
  }
  const std::string common = "reconstruct" + list + " --rho 1 --threads 1 --output-format svg --output-dir ";
  ASSERT_EQ(dir.brink(common + "serial").code, 0);
  const test::Run r = mpirun(dir, common + "farm");
  ASSERT_EQ(r.code, 0) << r.err;
  for (int f = 0; f < 3; ++f) {
    const std::string name = "disk" + std::to_string(f) + ".svg";
    EXPECT_EQ(test::slurp(dir / ("farm/" + name)), test::slurp(dir / ("serial/" + name))) << name;
    EXPECT_FALSE(test::slurp(dir / ("farm/" + name)).empty());
  }
}

int pvd_count(const std::filesystem::path& dir) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    count += entry.path().extension() == ".pvd";
  return count;
}

// main's detect options under mpirun: --rho auto, --times and --compress on a shared frame; a farm of
// .vtu outputs writes the frames but no .pvd (docs/scaling.md, limits) and refuses --keep-going.
TEST(MpiDetect, SerialOptionsReachTheSharedFrameAndTheFarm) {
  const test::Scratch dir;
  write_frame(dir, "f3.ply", test::share_frame(3), 3);
  const std::string one = "detect f3.ply --rho auto --times 0.5 --compress --threads 1";
  ASSERT_EQ(dir.brink(one + " -o serial.vtu").code, 0);
  const test::Run shared = mpirun(dir, one + " -o shared.vtu");
  ASSERT_EQ(shared.code, 0) << shared.err;
  EXPECT_EQ(test::slurp(dir / "shared.vtu"), test::slurp(dir / "serial.vtu"));

  write_frame(dir, "f2.ply", test::share_frame(2), 2);
  const std::string many = "detect f2.ply f3.ply --rho 1 --threads 1 --output-format vtu --output-dir ";
  ASSERT_EQ(dir.brink(many + "serial").code, 0);
  ASSERT_EQ(pvd_count(dir / "serial"), 1);
  const test::Run farm = mpirun(dir, many + "farm");
  ASSERT_EQ(farm.code, 0) << farm.err;
  for (const std::string name : {"f2.vtu", "f3.vtu"})
    EXPECT_EQ(test::slurp(dir / ("farm/" + name)), test::slurp(dir / ("serial/" + name))) << name;
  EXPECT_EQ(pvd_count(dir / "farm"), 0);
  EXPECT_NE(farm.err.find("no .pvd time series under mpirun"), std::string::npos) << farm.err;

  const test::Run refused = mpirun(dir, many + "kept --keep-going");
  EXPECT_EQ(refused.code, 1);
  EXPECT_NE(refused.err.find("--keep-going is not available under mpirun"), std::string::npos) << refused.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "kept"));
}

TEST(MpiDetect, ABadInputEndsEveryRankWithOneMessage) {
  const test::Scratch dir;
  dir.write("bad.xyz", "0 0 0\n1 nan 0\n2 0 0\n");
  write_frame(dir, "good.ply", test::share_frame(2), 2);
  for (const std::string args :
       {"detect bad.xyz -o out.txt --rho 1", "detect good.ply bad.xyz --output-dir out --rho 1",
        "detect good.ply -o out.txt --rho 1 --method muller"}) {
    if (ranks() == 1 && args.find("muller") != std::string::npos) continue;  // one rank runs it serially
    const test::Run r = mpirun(dir, args);
    EXPECT_EQ(r.code, 1) << args << "\n" << r.err;
    const std::size_t first = r.err.find("brink: error:");
    ASSERT_NE(first, std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("brink: error:", first + 1), std::string::npos) << "more than one message:\n"
                                                                         << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out.txt")) << args;
  }
}

}  // namespace
}  // namespace brink
