// Regressions (issue 15) for the temporaries beside an output: a 250-character name, SIGINT and
// SIGTERM during a write, temporaries of killed processes, and the binary writers' chunk size.
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <climits>

#include "io/core/atomic_file.hpp"
#include "io/core/write_plan.hpp"
#include "io_test_support.hpp"

namespace brink::io::test {
namespace {

ParticleData three_points() {
  ParticleData data;
  data.dim = 3;
  data.coordinates = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  return data;
}

TEST(Temporaries, NameOf250CharactersIsWritten) {
  ScratchDir dir;
  const std::string name = std::string(246, 'n') + ".ply";
  write_particles(dir / name, three_points(), {});
  EXPECT_EQ(dir.entries(), std::vector<std::string>{name});
  EXPECT_LE(temporary_name(std::string(NAME_MAX, 'n'), 2147483647L, 4294967295u).size(),
            static_cast<std::size_t>(NAME_MAX));
}

// A child opens an output, then is stopped by `signal` before it commits (SIGQUIT and SIGUSR1 once
// left the temporary, issue 27 #15).
TEST(Temporaries, EverySignalThatEndsTheProcessRemovesTheTemporary) {
  for (const int signal : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGUSR1, SIGUSR2, SIGALRM, SIGPIPE}) {
    ScratchDir dir;
    write_file(dir / "out.ply", "earlier output");
    const pid_t pid = ::fork();
    if (pid == 0) {
      ::signal(signal, SIG_DFL);  // whatever the test runner left
      if (signal == SIGQUIT) {
        const rlimit no_core{0, 0};
        ::setrlimit(RLIMIT_CORE, &no_core);
      }
      remove_temporaries_on_signals();
      AtomicFile file(dir / "out.ply");
      file.append("partial");
      ::raise(signal);
      ::_exit(0);  // not reached
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status));
    EXPECT_EQ(WTERMSIG(status), signal);
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.ply"});
    EXPECT_EQ(read_file(dir / "out.ply"), "earlier output");
  }
}

// A signal the caller ignores (nohup's SIGHUP) stays ignored: the write goes on and commits.
TEST(Temporaries, AnIgnoredSignalStaysIgnored) {
  ScratchDir dir;
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::signal(SIGHUP, SIG_IGN);
    remove_temporaries_on_signals();
    AtomicFile file(dir / "out.ply");
    file.append("whole");
    ::raise(SIGHUP);
    file.commit();
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"out.ply"});
  EXPECT_EQ(read_file(dir / "out.ply"), "whole");
}

TEST(Temporaries, TheNextWriteRemovesThoseOfDeadProcessesOnly) {
  ScratchDir dir;
  // A process that has exited: its PID is free (until reused, which would only keep its file).
  const pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ::waitpid(dead, nullptr, 0);
  const std::string stale = temporary_name("out.ply", dead, 3);
  const std::string live = temporary_name("out.ply", ::getppid(), 1);
  const std::string other = temporary_name("other.ply", dead, 0);
  for (const std::string& name : {stale, live, other}) write_file(dir / name, "x");
  write_particles(dir / "out.ply", three_points(), {});
  std::vector<std::string> expected = {live, other, "out.ply"};
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(dir.entries(), expected);
}

TEST(Temporaries, ChunksHoldNoMoreRowsThanThereAreNorMoreThanAMebibyte) {
  // 10,003 double properties: 16,384 rows of them took 640 MB for a 3-particle file.
  EXPECT_EQ(chunk_rows(10003 * 8, 3), 3u);
  EXPECT_LE(chunk_rows(10003 * 8, 1000000) * 10003 * 8, chunk_bytes);
  EXPECT_EQ(chunk_rows(24, 1000000), rows_per_chunk);
  EXPECT_EQ(chunk_rows(std::size_t{1} << 30, 5), 1u);
  EXPECT_EQ(chunk_rows(24, 0), 1u);
}

}  // namespace
}  // namespace brink::io::test
