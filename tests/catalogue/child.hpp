// Runs the brink binary as a child process and reports how it ended: exit code or signal, its stderr,
// and its peak resident memory from wait4's rusage. A child still running after the guard time is
// killed and reported as hung (a guard against hangs, not a speed test).
#pragma once

#include <string>
#include <vector>

namespace brink::test {

struct ChildLimits {
  long file_size_bytes = -1;  // RLIMIT_FSIZE in the child (-1: unchanged); SIGXFSZ left at its default
  int guard_seconds = 60;
};

struct ChildResult {
  int exit_code = -1;     // -1 when it did not exit normally
  int signal = 0;         // the signal that ended it, 0 if none
  bool hung = false;      // killed after the guard time
  long peak_rss_kib = 0;  // ru_maxrss
  std::string err;        // stderr
};

// Runs `binary args...` in `directory`, stdin from /dev/null, stdout discarded, every signal's
// disposition the default.
ChildResult run_child(const std::string& binary, const std::vector<std::string>& args,
                      const std::string& directory, const ChildLimits& limits = {});

}  // namespace brink::test
