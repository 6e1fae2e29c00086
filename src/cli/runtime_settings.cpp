#include "cli/runtime_settings.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdlib>
#include <optional>
#include <string>

namespace brink::cli {

namespace {

constexpr const char* kHugePages = "glibc.malloc.hugetlb";

std::optional<std::string> variable(const char* name) {
  const char* value = std::getenv(name);
  return value ? std::optional<std::string>(value) : std::nullopt;
}

void restore(const char* name, const std::optional<std::string>& value) {
  if (value)
    ::setenv(name, value->c_str(), 1);
  else
    ::unsetenv(name);
}

}  // namespace

void reexec_with_runtime_settings(char** argv) {
  if (std::getenv(kReexecGuard) != nullptr || argv == nullptr || argv[0] == nullptr) return;
  const std::optional<std::string> policy = variable("OMP_WAIT_POLICY"),
                                   tunables = variable("GLIBC_TUNABLES");
  const bool set_policy = !policy;  // any value the user gave is theirs, "active" included
  const bool set_tunables = !tunables || tunables->find(kHugePages) == std::string::npos;
  if (!set_policy && !set_tunables) return;
  if (set_policy) ::setenv("OMP_WAIT_POLICY", "passive", 1);
  if (set_tunables) {
    const std::string added = std::string(kHugePages) + "=1";
    ::setenv("GLIBC_TUNABLES", (tunables && !tunables->empty() ? *tunables + ":" + added : added).c_str(), 1);
  }
  ::setenv(kReexecGuard, "1", 1);
  ::execv("/proc/self/exe", argv);
  // No /proc, or no permission: this process runs on, with libgomp's and malloc's defaults.
  restore("OMP_WAIT_POLICY", policy);
  restore("GLIBC_TUNABLES", tunables);
  ::unsetenv(kReexecGuard);
}

void report_runtime_settings() {
  if (std::getenv("BRINK_TEST_RUNTIME_SETTINGS") == nullptr) return;
  const auto shown = [](const char* name) { return variable(name).value_or("(unset)"); };
  fmt::print(stderr, "brink: test: OMP_WAIT_POLICY={} GLIBC_TUNABLES={} re-executed={}\n",
             shown("OMP_WAIT_POLICY"), shown("GLIBC_TUNABLES"), std::getenv(kReexecGuard) ? "yes" : "no");
}

}  // namespace brink::cli
