// The run-time settings the CLI gives itself where the user has not: libgomp's wait policy and glibc's
// malloc tunables, both read once at start-up, so the process runs again with them set.
#pragma once

namespace brink::cli {

// Set in the environment of the re-executed process, so that it never re-executes itself again.
inline constexpr const char* kReexecGuard = "BRINK_REEXECUTED";

// When OMP_WAIT_POLICY is unset (idle OpenMP threads then spin: a fifth of the CPU of a 2-thread
// reconstruct on the 113K bunny, more on a loaded machine) or GLIBC_TUNABLES names no glibc.malloc.hugetlb
// (malloc's large blocks then fault in 4 KiB pages: about a seventh of a reconstruct), sets
// OMP_WAIT_POLICY=passive and adds glibc.malloc.hugetlb=1 (transparent huge pages where the system grants
// them on request) and re-executes itself (/proc/self/exe) with the same arguments; not under valgrind. Call
// first in main, before MPI_Init. Returns only when nothing was to change, the guard is set, or the exec
// failed (the environment is then restored and the run goes on with the settings it has).
void reexec_with_runtime_settings(char** argv);

// A test hook (tests/cli/environment_cli_test.cpp): with BRINK_TEST_RUNTIME_SETTINGS set, prints the
// two variables as this process started with them, and whether it is the re-executed one.
void report_runtime_settings();

}  // namespace brink::cli
