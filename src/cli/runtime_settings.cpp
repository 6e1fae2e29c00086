#include "cli/runtime_settings.hpp"

#include <fmt/format.h>
#include <malloc.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <thread>

namespace brink::cli {

namespace {

constexpr const char* kHugePages = "glibc.malloc.hugetlb";

std::optional<std::string> variable(const char* name) {
  const char* value = std::getenv(name);
  return value ? std::optional<std::string>(value) : std::nullopt;
}

// Under valgrind (its preload library in LD_PRELOAD) an exec would leave the tool, which would then
// measure the first process's start-up only: there the run goes on with the defaults.
bool under_valgrind() {
  const char* preload = std::getenv("LD_PRELOAD");
  return preload != nullptr && std::string(preload).find("vgpreload") != std::string::npos;
}

// The executable's own path: /proc/self/exe resolved (under a tool that runs the program in its own
// process, the link names the tool).
std::optional<std::string> own_path() {
  // A test hook (tests/cli/environment_cli_test.cpp): a path to exec instead, to see a failed exec.
  if (const char* path = std::getenv("BRINK_TEST_REEXEC_PATH")) return std::string(path);
  char path[4096];
  const ssize_t n = ::readlink("/proc/self/exe", path, sizeof path);
  if (n <= 0 || static_cast<std::size_t>(n) >= sizeof path) return std::nullopt;
  return std::string(path, static_cast<std::size_t>(n));
}

void restore(const char* name, const std::optional<std::string>& value) {
  if (value)
    ::setenv(name, value->c_str(), 1);
  else
    ::unsetenv(name);
}

}  // namespace

void reexec_with_runtime_settings(char** argv) {
  if (std::getenv(kReexecGuard) != nullptr || argv == nullptr || argv[0] == nullptr || under_valgrind())
    return;
  const std::optional<std::string> policy = variable("OMP_WAIT_POLICY"),
                                   tunables = variable("GLIBC_TUNABLES");
  const bool set_policy = !policy;  // any value the user gave is theirs, "active" included
  const bool set_tunables = !tunables || tunables->find(kHugePages) == std::string::npos;
  if (!set_policy && !set_tunables) return;
  const std::optional<std::string> path = own_path();
  if (!path) return;
  if (set_policy) ::setenv("OMP_WAIT_POLICY", "passive", 1);
  if (set_tunables) {
    const std::string added = std::string(kHugePages) + "=1";
    ::setenv("GLIBC_TUNABLES", (tunables && !tunables->empty() ? *tunables + ":" + added : added).c_str(), 1);
  }
  ::setenv(kReexecGuard, "1", 1);
  ::execv(path->c_str(), argv);
  // No permission, or the file replaced by one that cannot run: this process runs on, with libgomp's and
  // malloc's defaults.
  restore("OMP_WAIT_POLICY", policy);
  restore("GLIBC_TUNABLES", tunables);
  ::unsetenv(kReexecGuard);
}

void limit_malloc_arenas() {
#if defined(M_ARENA_MAX)
  const std::optional<std::string> tunables = variable("GLIBC_TUNABLES");
  if (std::getenv("MALLOC_ARENA_MAX") != nullptr ||
      (tunables && tunables->find("glibc.malloc.arena_max") != std::string::npos))
    return;
  if (std::thread::hardware_concurrency() > kOneArenaCores) return;  // the lock could be contended
  ::mallopt(M_ARENA_MAX, 1);
#endif
}

namespace {

// The arenas malloc_info() lists (one <heap> each) once a second thread has allocated; 0 where it
// cannot tell.
int arenas_after_a_thread_allocates() {
  std::thread([] {
    void* volatile p = std::malloc(4096);
    std::free(p);
  }).join();
  char* text = nullptr;
  std::size_t size = 0;
  FILE* out = ::open_memstream(&text, &size);
  if (out == nullptr) return 0;
  const bool listed = ::malloc_info(0, out) == 0;
  std::fclose(out);
  int heaps = 0;
  for (const char* at = text; listed && (at = std::strstr(at, "<heap nr=")) != nullptr; ++at) ++heaps;
  std::free(text);
  return heaps;
}

}  // namespace

void report_runtime_settings() {
  if (std::getenv("BRINK_TEST_RUNTIME_SETTINGS") == nullptr) return;
  const auto shown = [](const char* name) { return variable(name).value_or("(unset)"); };
  fmt::print(stderr, "brink: test: OMP_WAIT_POLICY={} GLIBC_TUNABLES={} re-executed={} malloc-arenas={}\n",
             shown("OMP_WAIT_POLICY"), shown("GLIBC_TUNABLES"), std::getenv(kReexecGuard) ? "yes" : "no",
             arenas_after_a_thread_allocates());
}

}  // namespace brink::cli
