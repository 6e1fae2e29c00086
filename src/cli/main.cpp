// brink: boundary particles of particle fluids. The commands are thin calls into the library.
#include <fmt/format.h>
#include <omp.h>
#include <signal.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <iostream>
#include <new>
#include <string>
#include <string_view>

#include "brink/error.hpp"
#include "brink/features.hpp"
#include "cli/commands.hpp"
#include "cli/flag_terms.hpp"
#include "cli/mpi_cli.hpp"
#include "cli/runtime_settings.hpp"
#include "cli/shell_completion.hpp"
#include "cli/suggestions.hpp"
#include "io/core/atomic_file.hpp"
#include "validation/check_count.hpp"
#include "validation/checks.hpp"

namespace {

// "brink 0.1.0", then one line per optional part (brink/features.hpp), built or not, so that a user
// can tell why a format or --surface poisson is refused and what would bring it.
std::string version_text() {
  std::string text = "brink 0.1.0\noptional parts:";
  for (const brink::Feature& f : brink::features())
    text += fmt::format("\n  {:<7}{:<4}{}{}", f.name, f.built ? "ON" : "OFF", f.serves,
                        f.built ? "" : fmt::format(" (rebuild with {}, {}=ON)", f.package, f.option));
  return text;
}

// OMP_NUM_THREADS past the --threads limit crashed libgomp starting its team (issue 27): --threads 0
// uses omp_get_max_threads(), which the environment sets, so the same cap applies to it.
void cap_openmp_threads() {
  if (omp_get_max_threads() <= brink::kMaxThreads) return;
  omp_set_num_threads(brink::kMaxThreads);
  brink::cli::print_error(
      fmt::format("brink: note: OMP_NUM_THREADS asks for more than {} threads; using {}\n",
                  brink::kMaxThreads, brink::kMaxThreads));
}

// Output that never reached stdout (a full disk, a closed pipe) is a failure, not exit 0 (issue 27).
// The reason, "" when every write reached stdout; an earlier failed flush leaves only the error flag.
std::string stdout_error() {
  std::cout.flush();
  errno = 0;
  if (std::fflush(stdout) == 0 && !std::ferror(stdout) && !std::cout.fail()) return "";
  return errno != 0 ? std::strerror(errno) : "a write failed";
}

// A test hook (tests/cli/check_once_cli_test.cpp): with BRINK_TEST_COUNT_CHECKS set, how many times
// this run checked positions and validated a method's options.
void report_checks() {
  if (std::getenv("BRINK_TEST_COUNT_CHECKS") == nullptr) return;
  brink::cli::print_error(fmt::format("brink: test: {} position checks, {} option checks\n",
                                      brink::position_checks_made(), brink::option_checks_made()));
}

int run(int argc, char** argv) {
  cap_openmp_threads();
  CLI::App app{
      "brink: finds the boundary (free-surface) particles of particle fluids and volumetric point sets "
      "(Sandim et al., Eurographics 2016)"};
  app.require_subcommand(1);
  // CLI11's own usage errors carry brink's prefix too, so scripts can grep one form.
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return fmt::format("brink: error: {}\nRun with --help for more information.\n", e.what());
  });
  app.set_version_flag("--version", version_text());
  brink::cli::register_detect(app);
  brink::cli::register_eval(app);
  brink::cli::register_compare(app);
  brink::cli::register_reconstruct(app);
  brink::cli::add_generate_option(app);        // the completion scripts and man page sections, for the build
  brink::io::remove_temporaries_on_signals();  // Ctrl-C during a write leaves no temporary behind
  // Past `ulimit -f`, SIGXFSZ would kill brink mid-write with no message and its temporary left; ignored,
  // the write fails with EFBIG, which AtomicFile reports naming the output, and removes the temporary.
  ::signal(SIGXFSZ, SIG_IGN);
  // CLI11 answers a mistyped subcommand with "A subcommand is required" and a mistyped option with
  // the required option then missing: name the typo, and the nearest valid name.
  if (const auto message = brink::cli::unknown_name_message(app, argc, argv)) {
    brink::cli::print_error(fmt::format("brink: error: {}\n", *message));
    return brink::cli::exit_bad_input;
  }
  // Help, version and usage errors: printed once under mpirun (every rank parses the same command).
  const auto answer = [&](const CLI::Error& e) {
    return brink::cli::mpi_rank() == 0 ? app.exit(e) : e.get_exit_code();
  };
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return answer(e);
  } catch (const CLI::CallForAllHelp& e) {
    return answer(e);
  } catch (const CLI::CallForVersion& e) {
    return answer(e);
  } catch (const CLI::Success& e) {  // --generate printed its text
    return answer(e);
  } catch (const CLI::ParseError& e) {
    answer(e);
    return brink::cli::exit_bad_input;
  } catch (const brink::InputError& e) {
    brink::cli::print_error(fmt::format("brink: error: {}\n", brink::cli::in_flag_terms(e.what())));
    return brink::cli::exit_bad_input;
  } catch (const std::filesystem::filesystem_error& e) {  // the environment: a path, a permission
    brink::cli::print_error(fmt::format("brink: error: {}\n", e.what()));
    return brink::cli::exit_bad_input;
  } catch (const std::bad_alloc&) {
    brink::cli::print_error(fmt::format("brink: error: not enough memory for this input\n"));
    return brink::cli::exit_bad_input;
  } catch (const std::exception& e) {
    if (!stdout_error().empty()) {  // fmt::print throws when stdout cannot take the output
      brink::cli::print_error(fmt::format("brink: error: standard output: cannot write: {}\n", e.what()));
      return brink::cli::exit_bad_input;
    }
    brink::cli::print_error(fmt::format("brink: internal error: {}\n", e.what()));
    return brink::cli::exit_internal;
  }
  return brink::cli::exit_ok;
}

}  // namespace

int main(int argc, char** argv) {
  // libgomp and malloc read their settings before main: a run without them set starts again with them.
  brink::cli::reexec_with_runtime_settings(argv);
  brink::cli::limit_malloc_arenas();
  brink::cli::report_runtime_settings();
  // Under mpirun every rank runs the same command; the session prints one error message for all.
  brink::cli::MpiSession mpi(argc, argv);
  int code = run(argc, argv);
  report_checks();
  if (const std::string error = stdout_error(); !error.empty() && code == brink::cli::exit_ok) {
    brink::cli::print_error(fmt::format("brink: error: standard output: cannot write: {}\n", error));
    code = brink::cli::exit_bad_input;
  }
  return mpi.finish(code);
}
