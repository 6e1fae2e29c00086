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

// Where neither MALLOC_ARENA_MAX nor GLIBC_TUNABLES' glibc.malloc.arena_max is set, has every thread
// allocate from malloc's main arena (mallopt, which, unlike the tunables above, takes effect at run
// time): a thread's own arena is a fresh mapping, faulted in 4 KiB pages that no freed memory of the
// main arena's can serve (2-thread reconstruct of the 113K bunny: 2,100 to 3,070 page faults against
// 1,800 with one arena, and about 3 % of its CPU). The stages allocate little inside their parallel
// loops, so the arena's lock is seldom contended at 2 threads; only on machines of up to
// kOneArenaCores hardware threads, as many threads on one lock were not measured. Call in main before
// any thread starts.
constexpr unsigned kOneArenaCores = 4;
void limit_malloc_arenas();

// A test hook (tests/cli/environment_cli_test.cpp): with BRINK_TEST_RUNTIME_SETTINGS set, prints the
// two variables as this process started with them, whether it is the re-executed one, and how many
// malloc arenas exist after a second thread has allocated.
void report_runtime_settings();

}  // namespace brink::cli
