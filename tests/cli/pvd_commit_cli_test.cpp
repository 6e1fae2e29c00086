// A .pvd series written frame by frame commits frame by frame (issue 27): the run is killed (SIGKILL,
// as a power cut: nothing cleaned up) after a frame's output is in place, before or after the index is
// rewritten, through the BRINK_TEST_KILL_AT points. The .pvd left must be whole, list only frames that
// exist and read, each with the time its file carries; before, the index was written once at the end,
// so a run killed after two frames left the earlier series' index over two frames of the new run.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "brink/io.hpp"
#include "cli/cli_support.hpp"

namespace brink {
namespace {

namespace fs = std::filesystem;

std::string bytes_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Listed {
  std::vector<std::string> files;  // names in the output folder
  std::vector<double> times;
};

// The frames `index` lists; each must exist and read as particles whose own time (the .vtu's
// TimeValue) is the one the index gives.
Listed read_series(const fs::path& index) {
  Listed listed;
  for (const io::CollectionEntry& entry : io::read_collection(index)) {
    listed.files.push_back(entry.file.filename().string());
    listed.times.push_back(entry.time);
    const io::ParticleData frame = io::read_particles(entry.file);
    EXPECT_GT(frame.size(), 0u) << entry.file;
    EXPECT_EQ(frame.time, entry.time) << entry.file << " is not the frame the index lists";
  }
  return listed;
}

class PvdCommit : public ::testing::Test {
 protected:
  void SetUp() override {
    for (int f = 0; f < 3; ++f) {
      std::string name = "f";  // appended: GCC 12's -Wrestrict misreads "f" + std::string
      name += std::to_string(f);
      dir_.write(name + ".xyz", test::lattice_xyz(125 - 25 * f));
    }
    const auto r = dir_.brink(run_line("0,1,2"));
    ASSERT_EQ(r.code, 0) << r.err;
    before_ = bytes_of(index());
    const Listed earlier = read_series(index());
    ASSERT_EQ(earlier.times, (std::vector<double>{0, 1, 2}));
  }
  static std::string run_line(const std::string& times) {
    return "detect f0.xyz f1.xyz f2.xyz --output-dir out --output-format vtu --rho 1 -q --times " + times;
  }
  // The same frames again with new times, killed at `point`.
  test::Run killed_at(const std::string& point) const {
    return dir_.brink(run_line("10,11,12"), "BRINK_TEST_KILL_AT=" + point);
  }
  fs::path index() const { return dir_ / "out/f.pvd"; }

  test::Scratch dir_;
  std::string before_;
};

TEST_F(PvdCommit, KilledAfterTheSecondFrameTheIndexListsTheFirstFrameOfTheNewRun) {
  const test::Run r = killed_at("pvd-frame-1-written");
  ASSERT_EQ(r.code, 128 + 9) << "not killed at the point: " << r.err;
  const Listed after = read_series(index());
  EXPECT_EQ(after.files, (std::vector<std::string>{"f0.vtu"}));
  EXPECT_EQ(after.times, (std::vector<double>{10}));
}

TEST_F(PvdCommit, KilledOnceTheSecondFrameIsListedTheIndexListsTwoFrames) {
  const test::Run r = killed_at("pvd-frame-1-listed");
  ASSERT_EQ(r.code, 128 + 9) << "not killed at the point: " << r.err;
  const Listed after = read_series(index());
  EXPECT_EQ(after.files, (std::vector<std::string>{"f0.vtu", "f1.vtu"}));
  EXPECT_EQ(after.times, (std::vector<double>{10, 11}));
}

// Before the new run's first frame is listed the earlier index is untouched: whole, byte for byte,
// every member there (the first frame has just been replaced: the one window, see frame_times.hpp).
TEST_F(PvdCommit, KilledBeforeTheFirstFrameIsListedTheEarlierIndexStaysWhole) {
  const test::Run r = killed_at("pvd-frame-0-written");
  ASSERT_EQ(r.code, 128 + 9) << "not killed at the point: " << r.err;
  EXPECT_EQ(bytes_of(index()), before_);
  for (const io::CollectionEntry& entry : io::read_collection(index()))
    EXPECT_GT(io::read_particles(entry.file).size(), 0u) << entry.file;
}

TEST_F(PvdCommit, AWholeRunListsEveryFrameAndAFailedFrameLeavesAGap) {
  ASSERT_EQ(dir_.brink(run_line("10,11,12")).code, 0);
  EXPECT_EQ(read_series(index()).times, (std::vector<double>{10, 11, 12}));
  // An injected failure: the middle frame unreadable, the run goes on.
  dir_.write("f1.xyz", "not a number\n");
  const test::Run r = dir_.brink(run_line("20,21,22") + " --keep-going");
  EXPECT_EQ(r.code, 1) << r.err;
  const Listed after = read_series(index());
  EXPECT_EQ(after.files, (std::vector<std::string>{"f0.vtu", "f2.vtu"}));
  EXPECT_EQ(after.times, (std::vector<double>{20, 22}));
}

}  // namespace
}  // namespace brink
