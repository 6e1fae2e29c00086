// Options shared by detect, eval and compare: how to read the input and how to configure the methods.
// The CLI turns them into the library's MethodOptions and leaves every decision to the registry.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "brink/error.hpp"
#include "brink/io.hpp"
#include "brink/method.hpp"

namespace brink::cli {

struct CommonArgs {
  std::string rho_text;  // a number or "auto"
  double rho = 0.0;      // the number, when rho_text is one
  int threads = 0;
  // HPR's own flags; unset unless given, so another method can refuse them.
  std::optional<double> gamma;
  std::optional<std::string> flip;
  std::optional<double> spherical_radius;
  bool no_cavities = false;
  std::vector<std::string> parameters;  // raw --param items, METHOD.NAME=VALUE
  std::string input_format;
  std::string array = "fluid";
  int dim = 0;
  std::vector<std::string> columns;  // --columns x,y,z (names or 1-based numbers)
  bool drop_z = false;

  io::ReadOptions read_options() const;

  bool rho_auto() const { return rho_text == "auto"; }

  // The rho for one frame: --rho's number, or with --rho auto the file's h / smoothing_length /
  // 2 x radius, else the estimate from the sampling (brink::choose_rho); the value and where it came
  // from are printed on stderr. Throws InputError naming the file.
  double rho_for(const io::ParticleData& data, const std::string& path) const;

  // The options of `method` at `rho`: the registry's defaults at rho and --threads, then the HPR flags
  // and the --param items for this method. Every --param item is checked (method and parameter
  // names) even when it is for another method. Throws InputError naming the flag or item.
  MethodOptions options(Method method, double rho) const;
  // The same at --rho (1 for --rho auto: for checking the flags before any frame is read).
  MethodOptions options(Method method) const { return options(method, rho_auto() ? 1.0 : rho); }
};

// Input files the readers take, for the commands' help: from the format table (brink/formats.hpp).
std::string input_help();

// Adds --rho, --threads, --dim, --format, --array, the HPR flags (--gamma, --flip, --spherical-radius,
// --no-cavities) and --param to a subcommand.
void add_common_options(CLI::App* cmd, CommonArgs& args);

// Adds --method (any registered method, case-insensitive) storing the name in `method`.
void add_method_option(CLI::App* cmd, std::string& method, const std::string& what);

// The way out of brink::refuse_planar's refusal, in the CLI's terms.
inline constexpr const char* kPlanarRemedy = "use --dim 2";

// Reads a particle file; errors name the file. 3-D data with a constant coordinate is refused (a 3-D run
// would flag every particle), naming the coordinate and the way out (--dim 2).
io::ParticleData read_input(const std::string& path, const CommonArgs& args);

// Prints brink::boundary_fraction_warning's warning, if any, on stderr (the run still exits 0).
void warn_boundary_fraction(const std::string& path, std::size_t boundary, std::size_t total, double rho);

// Runs `work` on the particles of `path`; an InputError it throws (bad rho, a NaN at some index) comes
// back with the file's name in front.
template <class Work>
decltype(auto) naming_file(const std::string& path, Work&& work) {
  try {
    return work();
  } catch (const InputError& e) {
    throw InputError(path + ": " + e.what());
  }
}

}  // namespace brink::cli
