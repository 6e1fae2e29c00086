#include "cli/common_options.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "brink/formats.hpp"
#include "brink/sampling.hpp"
#include "cli/standard_streams.hpp"

namespace brink::cli {

io::ReadOptions CommonArgs::read_options() const {
  io::ReadOptions read;
  read.format = input_format;
  read.dim = dim;
  read.array = array;
  read.columns = columns;
  read.drop_z = drop_z;
  return read;
}

double CommonArgs::rho_for(const io::ParticleData& data, const std::string& path) const {
  if (!rho_auto()) return rho;
  const RhoChoice choice = naming_file(path, [&] { return choose_rho(data); });
  std::fputs(
      fmt::format("brink: {}: --rho auto: rho = {:.6g}, {}\n", path, choice.rho, choice.source).c_str(),
      stderr);
  std::fflush(stderr);
  return choice.rho;
}

namespace {

struct ParameterItem {
  Method method;
  std::string name;
  std::string value;
};

// Splits "METHOD.NAME=VALUE" and checks both names against the registry.
ParameterItem parse_item(const std::string& item) {
  const auto eq = item.find('=');
  const auto dot = item.find('.');
  if (eq == std::string::npos || dot > eq || dot == 0 || eq == dot + 1 || eq + 1 == item.size())
    throw InputError(
        fmt::format("--param '{}': expected METHOD.NAME=VALUE, e.g. marrone.lambda_surface=0.2", item));
  try {
    ParameterItem p{parse_method(item.substr(0, dot)), item.substr(dot + 1, eq - dot - 1),
                    item.substr(eq + 1)};
    MethodOptions probe = default_options(p.method, 1.0);
    set_parameter(probe, p.name, p.value);
    return p;
  } catch (const InputError& e) {
    throw InputError(fmt::format("--param '{}': {}", item, e.what()));
  }
}

}  // namespace

MethodOptions CommonArgs::options(Method method, double rho) const {
  MethodOptions o = default_options(method, rho, threads);
  const bool hpr = method == Method::hpr;
  auto hpr_flag = [&](const char* flag, const char* name, const ParameterValue& value) {
    if (!hpr)
      throw InputError(fmt::format("{} applies to --method hpr only (got {})", flag, method_name(method)));
    set_parameter(o, name, value);
  };
  if (gamma) hpr_flag("--gamma", "gamma", *gamma);
  if (flip) hpr_flag("--flip", "flip", *flip);
  if (spherical_radius) hpr_flag("--spherical-radius", "spherical_radius", *spherical_radius);
  if (no_cavities) hpr_flag("--no-cavities", "cavity_viewpoints", false);
  for (const std::string& item : parameters) {
    const ParameterItem p = parse_item(item);
    if (p.method == method) set_parameter(o, p.name, p.value);
  }
  return o;
}

namespace {

// "--param" help: every method's parameter names, from the registry.
std::string parameter_help() {
  std::string text =
      "A parameter of a method, METHOD.NAME=VALUE (repeatable), e.g. marrone.lambda_surface=0.2. Names:";
  for (Method m : all_methods()) {
    text += fmt::format("\n  {}:", method_name(m));
    for (const ParameterInfo& p : parameters(m)) text += " " + p.name;
  }
  return text;
}

}  // namespace

std::string input_help() {
  // One entry per reader: its extensions, then what the first of them is ("text: .xyz .txt ...").
  std::string text = "Particle file:";
  std::vector<std::string> done;
  for (const io::FileFormat& f : io::file_formats()) {
    if (f.reads_as.empty() || std::find(done.begin(), done.end(), f.reads_as) != done.end()) continue;
    done.emplace_back(f.reads_as);
    std::string extensions;
    for (const io::FileFormat& g : io::file_formats())
      if (g.reads_as == f.reads_as)
        extensions += std::string(extensions.empty() ? "" : " ") + std::string(g.extension);
    text += fmt::format("{} {} ({})", done.size() == 1 ? "" : ",", extensions, f.what);
  }
  text += fmt::format(
      "; gzip-compressed: {} (bombs and truncations refused); - reads standard input "
      "(with --format)",
      fmt::join(io::gzip_extensions(), " "));
  return text;
}

void add_common_options(CLI::App* cmd, CommonArgs& args) {
  CLI::Option* rho =
      cmd->add_option(
             "--rho", args.rho_text,
             "Sampling radius rho in the data's length unit (SPH: the smoothing length h, about 2 particle "
             "radii), or auto: the file's h / smoothing_length / 2 x radius, else estimated from the "
             "sampling (see the README's 'Choosing rho')")
          ->each([&args](const std::string& text) {
            // Converted here as CLI11 converts a double (so 1e-311 stays a subnormal, for the validator to
            // refuse with its own message), with "auto" beside the numbers.
            if (text != "auto" && !CLI::detail::lexical_cast(text, args.rho))
              throw CLI::ConversionError("--rho", std::vector<std::string>{text});
          });
  // splashsurf's name for the same length: a particle radius r is half the spacing, rho = 2r.
  CLI::Option* radius =
      cmd->add_option_function<double>(
             "-r,--particle-radius",
             [&args](double r) {
               if (!(r > 0.0) || !std::isfinite(r))
                 throw CLI::ValidationError("-r/--particle-radius", fmt::format("{} is not a radius > 0", r));
               args.rho = 2.0 * r;
               args.rho_text = "2r";
             },
             "The particles' radius r (splashsurf's -r, half the spacing): rho = 2r")
          ->excludes(rho);
  rho->excludes(radius);
  // One of the two is required; checked once the subcommand's options are all read.
  cmd->parse_complete_callback([rho, radius] {
    if (rho->count() == 0 && radius->count() == 0)
      throw CLI::RequiredError("--rho (or -r/--particle-radius)");
  });
  cmd->add_option("--threads", args.threads, "Worker threads (0 = all cores); results do not depend on it")
      ->capture_default_str();
  cmd->add_option("--dim", args.dim, "Force 2 or 3 dimensions (default: from the file)")
      ->check(CLI::IsMember({2, 3}));
  cmd->add_option("--format", args.input_format,
                  "Input format, overriding the extension: " +
                      fmt::format("{}", fmt::join(io::format_names(&io::FileFormat::reads_as), ", ")) +
                      " (vtu and vtp also name vtkxml)");
  cmd->add_option("--array", args.array, "PySPH .hdf5/.npz input: the particle array to read")
      ->capture_default_str();
  cmd->add_option(
         "--columns", args.columns,
         "Text input: the coordinate columns, x,y[,z], as header names (Pos.x or 'Pos.x [m]') or column "
         "numbers from 1 (default: the header's x/X/Pos.x/Points:0 columns, or the first 2-3)")
      ->delimiter(',');
  cmd->add_flag(
      "--drop-z", args.drop_z,
      "With --dim 2: drop z even when it varies (by default --dim 2 drops only a coordinate that is the "
      "same for every particle, z, x or y)");
  cmd->add_option("--gamma", args.gamma, "HPR: exponent of the exponential flip (> 1; default 1.3)");
  cmd->add_option("--flip", args.flip,
                  "HPR: inversion, exponential (the paper's, default) or spherical (Katz et al.)");
  cmd->add_option(
      "--spherical-radius", args.spherical_radius,
      "HPR: radius R of the spherical flip, in units of the 4*rho neighbourhood (> 1; default 10)");
  cmd->add_flag("--no-cavities", args.no_cavities,
                "HPR: skip the cavity viewpoints of Eq. 3 (only empty-cell viewpoints)");
  cmd->add_option("--param", args.parameters, parameter_help());
}

void add_method_option(CLI::App* cmd, std::string& method, const std::string& what) {
  std::string help = what + ":";
  for (Method m : all_methods()) help += fmt::format("\n  {}: {}", method_name(m), method_summary(m));
  cmd->add_option("--method", method, help)->capture_default_str()->check([](const std::string& name) {
    try {
      parse_method(name);
      return std::string();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
  });
}

io::ParticleData read_input(const std::string& path, const CommonArgs& args) {
  io::ParticleData data = path == kStandardStream
                              ? io::read_particles_from(standard_input_bytes(),
                                                        std::string(kStandardInputName), args.read_options())
                              : io::read_particles(path, args.read_options());
  naming_file(path, [&] { refuse_planar(data.coordinates, data.dim, kPlanarRemedy); });
  return data;
}

void warn_boundary_fraction(const std::string& path, std::size_t boundary, std::size_t total, double rho) {
  const std::string warning = boundary_fraction_warning(boundary, total, rho, "--rho auto");
  if (warning.empty()) return;
  std::fputs(fmt::format("brink: warning: {}: {}\n", path, warning).c_str(), stderr);
  std::fflush(stderr);
}

}  // namespace brink::cli
