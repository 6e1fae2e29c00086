// mpirun -np P brink reconstruct on one frame: detection and the band surface shared by the ranks, the
// mesh file byte for byte the serial one (the same vertices in the same order, the same triangles),
// on the bundled bunny and on a frame with a cavity, droplets, lone particles and exact twins across
// the ranks' runs; the options reach the shared run; a bad option ends every rank with one message
// and no file. P comes from BRINK_MPI_NP (label "mpi").
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "brink/io.hpp"
#include "cli/cli_support.hpp"
#include "mpi/mpi_run.hpp"
#include "support/share_frames.hpp"

namespace brink {
namespace {

using test::mpirun;
using test::ranks;

const std::string kBunny = std::string(BRINK_SOURCE_DIR) + "/data/bunny_volume_14k.ply";
const std::string kBunnyRho = " --rho 0.30269443325815193";

// The serial run and the shared one of `args` (an input and options, no output), each writing
// `name`: both succeed and write the same bytes.
void expect_serial_mesh(const std::string& args, const std::string& name) {
  const test::Scratch dir;
  const test::Run serial = dir.brink("reconstruct " + args + " -o serial_" + name);
  ASSERT_EQ(serial.code, 0) << serial.err;
  const test::Run shared = mpirun(dir, "reconstruct " + args + " -o shared_" + name);
  ASSERT_EQ(shared.code, 0) << shared.err;
  const std::string expected = test::slurp(dir / ("serial_" + name));
  ASSERT_GT(expected.size(), 1000u);
  EXPECT_TRUE(test::slurp(dir / ("shared_" + name)) == expected)
      << "the shared mesh differs from the serial one";
  // One summary line, rank 0's, with the serial one's counts.
  // "71110 triangles, closed manifold, 1 component, volume 194.004; min angle ...", timings left out.
  const auto counts = [](const std::string& line) {
    const std::size_t triangles = line.find(" triangles, ");
    const std::size_t from = line.rfind("; ", triangles) + 2;
    return line.substr(from, line.rfind("; ", line.find(" s -> ", from)) - from);
  };
  ASSERT_NE(shared.out.find(" triangles, "), std::string::npos) << shared.out;
  EXPECT_EQ(shared.out.find('\n'), shared.out.size() - 1) << shared.out;
  EXPECT_NE(serial.out.find(counts(shared.out)), std::string::npos) << serial.out << shared.out;
}

TEST(MpiReconstruct, TheBundledBunnyGivesTheSerialMesh) {
  expect_serial_mesh(kBunny + kBunnyRho + " --threads 1", "bunny.ply");
}

TEST(MpiReconstruct, CavityDropletsLoneParticlesAndTwinsGiveTheSerialMesh) {
  const test::Scratch data;
  io::ParticleData frame;
  frame.dim = 3;
  frame.coordinates = test::share_frame(3, 11);
  io::WriteOptions ply;
  ply.format = "ply";
  const std::string path = (data / "frame.ply").string();
  io::write_particles(path, frame, {}, ply);
  expect_serial_mesh(path + " --rho 1.4 --threads 2", "frame.ply");
}

TEST(MpiReconstruct, TheOptionsReachTheSharedRun) {
  expect_serial_mesh(kBunny + kBunnyRho + " --threads 1 --surface imls --cell-size 0.4 --smooth 3 --normals",
                     "bunny.vtp");
}

TEST(MpiReconstruct, TheColourFieldRunsOnRankZeroAsSerially) {
  expect_serial_mesh(kBunny + kBunnyRho + " --threads 1 --surface colorfield", "bunny_cf.ply");
}

// A detector without a share version runs on rank 0, as serially; the band surface is still shared.
TEST(MpiReconstruct, AMethodWithoutAShareVersionDetectsOnRankZero) {
  expect_serial_mesh(kBunny + kBunnyRho + " --threads 1 --method muller", "bunny_muller.ply");
}

// --json: the frame's object and the total, once (rank 0's), with the serial counts.
TEST(MpiReconstruct, JsonGivesTheFrameAndTheTotalOnce) {
  const test::Scratch dir;
  const test::Run r = mpirun(dir, "reconstruct " + kBunny + kBunnyRho + " --threads 1 --json -o out.ply");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::size_t frame = r.out.find("{\"kind\": \"frame\"");
  const std::size_t total =
      r.out.find("{\"kind\": \"total\", \"frames\": 1, \"failed\": 0, \"particles\": 14354");
  ASSERT_NE(frame, std::string::npos) << r.out;
  ASSERT_NE(total, std::string::npos) << r.out;
  EXPECT_LT(frame, total);
  EXPECT_EQ(r.out.find("{\"kind\"", frame + 1), total) << r.out;
  EXPECT_EQ(r.out.find("{\"kind\"", total + 1), std::string::npos) << r.out;
}

TEST(MpiReconstruct, ABadOptionEndsEveryRankWithOneMessageAndNoFile) {
  const test::Scratch dir;
  const test::Run r = mpirun(dir, "reconstruct " + kBunny + kBunnyRho + " --threads 1 --band 0.1 -o out.ply");
  EXPECT_NE(r.code, 0);
  const std::string head = "brink: error:";
  const std::size_t first = r.err.find(head);
  ASSERT_NE(first, std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(head, first + 1), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out.ply"));
}

}  // namespace
}  // namespace brink
