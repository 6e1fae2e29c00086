#include "child.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>

namespace brink::test {

ChildResult run_child(const std::string& binary, const std::vector<std::string>& args,
                      const std::string& directory, const ChildLimits& limits) {
  // The child's stderr goes to a temporary file in the system's temporary folder (TMPDIR honoured).
  std::string err_template = (std::filesystem::temp_directory_path() / "brink-catalogue-err-XXXXXX").string();
  char* err_name = err_template.data();
  const int err_fd = ::mkstemp(err_name);
  ChildResult result;
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::chdir(directory.c_str()) != 0) ::_exit(127);
    const int null_fd = ::open("/dev/null", O_RDWR);
    ::dup2(null_fd, 0);
    ::dup2(null_fd, 1);
    ::dup2(err_fd, 2);
    // Default dispositions and no blocked signals, as from a shell: an ignored SIGXFSZ inherited from
    // here once hid that brink died of it under `ulimit -f` (issue 27); brink must ignore it itself.
    for (int signal = 1; signal < NSIG; ++signal) ::signal(signal, SIG_DFL);
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);
    if (limits.file_size_bytes >= 0) {
      const rlimit cap{static_cast<rlim_t>(limits.file_size_bytes),
                       static_cast<rlim_t>(limits.file_size_bytes)};
      ::setrlimit(RLIMIT_FSIZE, &cap);
    }
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(binary.c_str()));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(binary.c_str(), argv.data());
    ::_exit(127);
  }
  int status = 0;
  rusage usage{};
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(limits.guard_seconds);
  while (::wait4(pid, &status, WNOHANG, &usage) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid, SIGKILL);
      ::wait4(pid, &status, 0, &usage);
      result.hung = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (!result.hung && WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  if (!result.hung && WIFSIGNALED(status)) result.signal = WTERMSIG(status);
  result.peak_rss_kib = usage.ru_maxrss;
  if (FILE* f = std::fopen(err_name, "rb")) {
    char buffer[4096];
    for (std::size_t got; (got = std::fread(buffer, 1, sizeof buffer, f)) > 0;)
      result.err.append(buffer, got);
    std::fclose(f);
  }
  ::close(err_fd);
  ::unlink(err_name);
  return result;
}

}  // namespace brink::test
