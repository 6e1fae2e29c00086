// brink under a hostile environment (issue 27): OMP_NUM_THREADS far past the --threads limit, stderr
// closed, stdout a full device, and --truth files that are not regular files. Device nodes are made
// in the scratch folder with the numbers of /dev/full and /dev/zero, never the real paths.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>

#include <string>
#include <thread>

#include "cli/cli_support.hpp"
#include "support/coordinate_rows.hpp"
#include "support/shapes.hpp"

namespace brink {
namespace {

// A small ball of particles, dir/ball.xyz.
void write_ball(const test::Scratch& dir) {
  dir.write("ball.xyz", test::coordinate_rows(test::lattice_ball(2.0, 0.5, 0.25), 3));
}

// A character device node dir/name with the given numbers; false where this user may not make one.
bool make_device(const test::Scratch& dir, const std::string& name, unsigned major, unsigned minor) {
  return ::mknod((dir / name).c_str(), S_IFCHR | 0666, makedev(major, minor)) == 0;
}

TEST(EnvironmentCli, HugeOmpNumThreadsIsCappedNotACrash) {
  test::Scratch dir;
  write_ball(dir);
  const auto r = test::run_in(
      dir.path(), "OMP_NUM_THREADS=100000 " + test::brink_line("detect ball.xyz -o o.txt --rho 0.5 -q"));
  EXPECT_EQ(r.code, 0) << r.err;  // was 139: libgomp crashed starting 100000 threads
  EXPECT_NE(r.err.find("OMP_NUM_THREADS"), std::string::npos) << r.err;
  EXPECT_FALSE(test::read_flags(dir / "o.txt").empty());
}

// libgomp's own view of its wait policy (OMP_DISPLAY_ENV=verbose prints a block at start-up, one per
// process image): the spin count of the last block, "" when none was printed.
std::string last_spin_count(const std::string& err) {
  const std::string key = "GOMP_SPINCOUNT = '";
  const std::size_t at = err.rfind(key);
  return at == std::string::npos
             ? ""
             : err.substr(at + key.size(), err.find('\'', at + key.size()) - at - key.size());
}

std::size_t display_blocks(const std::string& err) {
  std::size_t n = 0;
  for (std::size_t at = err.find("DISPLAY ENVIRONMENT BEGIN"); at != std::string::npos;
       at = err.find("DISPLAY ENVIRONMENT BEGIN", at + 1))
    ++n;
  return n;
}

// Without OMP_WAIT_POLICY the CLI runs again with it passive (spin count 0; libgomp's default spins
// 300000 times), and adds malloc's huge pages to GLIBC_TUNABLES; once only.
TEST(EnvironmentCli, UnsetWaitPolicyReexecutesOncePassive) {
  test::Scratch dir;
  const std::string clean = "env -u OMP_WAIT_POLICY -u GLIBC_TUNABLES -u BRINK_REEXECUTED ";
  auto r = dir.brink("--version", clean + "OMP_DISPLAY_ENV=verbose BRINK_TEST_RUNTIME_SETTINGS=1");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(display_blocks(r.err), 2u) << r.err;
  EXPECT_EQ(last_spin_count(r.err), "0") << r.err;
  EXPECT_NE(r.err.find("OMP_WAIT_POLICY=passive GLIBC_TUNABLES=glibc.malloc.hugetlb=1 re-executed=yes"),
            std::string::npos)
      << r.err;

  // The user's policy and tunables are kept (the tunable added after theirs).
  r = dir.brink("--version", clean +
                                 "OMP_WAIT_POLICY=active GLIBC_TUNABLES=glibc.malloc.arena_max=2 "
                                 "OMP_DISPLAY_ENV=verbose BRINK_TEST_RUNTIME_SETTINGS=1");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(last_spin_count(r.err), "30000000000") << r.err;
  EXPECT_NE(
      r.err.find("OMP_WAIT_POLICY=active GLIBC_TUNABLES=glibc.malloc.arena_max=2:glibc.malloc.hugetlb=1"),
      std::string::npos)
      << r.err;

  // Both already set: no second start.
  r = dir.brink("--version", clean +
                                 "OMP_WAIT_POLICY=passive GLIBC_TUNABLES=glibc.malloc.hugetlb=0 "
                                 "OMP_DISPLAY_ENV=verbose BRINK_TEST_RUNTIME_SETTINGS=1");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(display_blocks(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("re-executed=no"), std::string::npos) << r.err;

  // The guard set (as in the re-executed process): never again, whatever is unset.
  r = dir.brink("--version", clean + "BRINK_REEXECUTED=1 OMP_DISPLAY_ENV=verbose");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(display_blocks(r.err), 1u) << r.err;
  EXPECT_EQ(last_spin_count(r.err), "300000") << r.err;
}

// Every thread allocates from one malloc arena (on machines of up to kOneArenaCores hardware threads)
// unless the user set their count: malloc_info's heaps once a second thread has allocated (glibc's
// default gives that thread an arena of its own).
TEST(EnvironmentCli, MallocArenasAreOneUnlessTheUserSetsTheirCount) {
  test::Scratch dir;
  const std::string clean = "env -u MALLOC_ARENA_MAX -u GLIBC_TUNABLES -u BRINK_REEXECUTED ";
  auto r = dir.brink("--version", clean + "BRINK_TEST_RUNTIME_SETTINGS=1");
  ASSERT_EQ(r.code, 0) << r.err;
  const int by_default = std::thread::hardware_concurrency() <= 4 ? 1 : 2;  // kOneArenaCores
  EXPECT_NE(r.err.find("re-executed=yes malloc-arenas=" + std::to_string(by_default)), std::string::npos)
      << r.err;
  r = dir.brink("--version", clean + "MALLOC_ARENA_MAX=4 BRINK_TEST_RUNTIME_SETTINGS=1");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("malloc-arenas=2"), std::string::npos) << r.err;
  r = dir.brink("--version", clean + "GLIBC_TUNABLES=glibc.malloc.arena_max=3 BRINK_TEST_RUNTIME_SETTINGS=1");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("GLIBC_TUNABLES=glibc.malloc.arena_max=3:glibc.malloc.hugetlb=1 re-executed=yes "
                       "malloc-arenas=2"),
            std::string::npos)
      << r.err;
}

// An exec that fails (here a path that does not exist) leaves the run going on, its environment as
// the user gave it and libgomp's default spin count.
TEST(EnvironmentCli, FailedReexecRunsOnWithTheDefaults) {
  test::Scratch dir;
  const auto r =
      dir.brink("--version",
                "env -u OMP_WAIT_POLICY -u GLIBC_TUNABLES -u BRINK_REEXECUTED OMP_DISPLAY_ENV=verbose "
                "BRINK_TEST_RUNTIME_SETTINGS=1 BRINK_TEST_REEXEC_PATH=" +
                    (dir / "no-such-brink").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("brink 0.1.0"), std::string::npos) << r.out;
  EXPECT_EQ(display_blocks(r.err), 1u) << r.err;
  EXPECT_EQ(last_spin_count(r.err), "300000") << r.err;
  EXPECT_NE(r.err.find("OMP_WAIT_POLICY=(unset) GLIBC_TUNABLES=(unset) re-executed=no"), std::string::npos)
      << r.err;
}

// A real run behaves the same through the re-exec: the arguments reach the second process whole.
TEST(EnvironmentCli, ReexecutedRunKeepsItsArguments) {
  test::Scratch dir;
  write_ball(dir);
  const auto r = dir.brink("detect ball.xyz -o 'o u t.txt' --rho 0.5 -q",
                           "env -u OMP_WAIT_POLICY -u BRINK_REEXECUTED BRINK_TEST_RUNTIME_SETTINGS=1");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("re-executed=yes"), std::string::npos) << r.err;
  EXPECT_FALSE(test::read_flags(dir / "o u t.txt").empty());
}

TEST(EnvironmentCli, ErrorWithStderrClosedExitsOne) {
  test::Scratch dir;
  const auto r = dir.brink("detect missing.xyz -o o.txt --rho 1 2>&-");
  EXPECT_EQ(r.code, 1);  // was 134: the message's failed write threw out of the error handler
  EXPECT_FALSE(std::filesystem::exists(dir / "o.txt"));
}

TEST(EnvironmentCli, StdoutOnAFullDeviceIsAFailure) {
  test::Scratch dir;
  write_ball(dir);
  if (!make_device(dir, "full", 1, 7)) GTEST_SKIP() << "mknod needs root";
  for (const std::string command : {"eval", "compare"}) {
    SCOPED_TRACE(command);
    const auto r = dir.brink(command + " ball.xyz --rho 0.5 --json > full");
    EXPECT_EQ(r.code, 1) << r.err;  // was 0 with the result never written
    EXPECT_NE(r.err.find("standard output: cannot write"), std::string::npos) << r.err;
  }
}

TEST(EnvironmentCli, TruthThatIsNotARegularFileIsRefused) {
  test::Scratch dir;
  write_ball(dir);
  std::filesystem::create_directory(dir / "folder");
  ASSERT_EQ(::mkfifo((dir / "fifo").c_str(), 0600), 0);
  const bool device = make_device(dir, "zero", 1, 5);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"folder", "folder: is a directory"},  // was "0 labels"
      {"fifo", "fifo: is a FIFO"},           // was a hang
  };
  for (const auto& [name, message] : cases) {
    const auto r = dir.brink("eval ball.xyz --rho 0.5 --truth " + name);
    EXPECT_EQ(r.code, 1) << name;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  }
  if (device) {  // was memory without bound
    const auto r = dir.brink("eval ball.xyz --rho 0.5 --truth zero");
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("zero: is a device"), std::string::npos) << r.err;
  }
}

TEST(EnvironmentCli, TruthWithMoreLabelsThanParticlesStopsAtTheFirstExtra) {
  test::Scratch dir;
  dir.write("four.xyz", "0 0 0\n1 0 0\n0 1 0\n0 0 1\n");
  dir.write("many.txt", "1\n0\n1\n0\n1\n1\n");
  const auto r = dir.brink("eval four.xyz --rho 1 --truth many.txt");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("many.txt: line 5: more labels than the 4 particles"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace brink
