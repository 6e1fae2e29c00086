// Runs a command line in a folder and captures its exit code and output: the brink binary for the
// CLI tests, under an environment variable or mpiexec for the others. Header-only, so that each test
// executable that defines BRINK_BIN gets it without another source in its CMake target.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace brink::test {

struct Run {
  int code = -1;
  std::string out;
  std::string err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs the shell command line `command` with `dir` as working directory; its stdout and stderr go
// through dir/.out and dir/.err, which are removed again.
inline Run run_in(const std::filesystem::path& dir, const std::string& command) {
  const std::filesystem::path out = dir / ".out";
  const std::filesystem::path err = dir / ".err";
  // Appended piece by piece: GCC 12's -Wrestrict misreads a chain of operator+ on std::string.
  std::string line = "cd '";
  for (const std::string& piece : {dir.string(), std::string("' && { "), command, std::string("; } > '"),
                                   out.string(), std::string("' 2> '"), err.string(), std::string("'")})
    line += piece;
  const int status = std::system(line.c_str());
  Run r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

#ifdef BRINK_BIN
// The command line `brink ARGS`, the binary quoted.
inline std::string brink_line(const std::string& args) {
  std::string line = "'";  // appended, as in run_in: GCC 12's -Wrestrict misreads "'" + std::string
  line += BRINK_BIN;
  line += "' ";
  line += args;
  return line;
}
#endif

}  // namespace brink::test
