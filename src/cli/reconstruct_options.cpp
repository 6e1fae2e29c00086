#include "cli/reconstruct_options.hpp"

#include <fmt/format.h>

#include <cmath>
#include <exception>
#include <stdexcept>
#include <string>

namespace brink::cli {
namespace {

using Kind = ParameterInfo::Kind;

// A number CLI11 can check before any work; NaN or an infinity typed in is refused, never taken for
// "not given" (issue 27).
CLI::Validator number_in(const ReconstructParameter& p) {
  return CLI::Validator(
      [p](const std::string& text) -> std::string {
        double value = 0.0;
        std::size_t used = 0;
        try {
          value = std::stod(text, &used);
        } catch (const std::out_of_range&) {
          return fmt::format("'{}' is not a finite number", text);
        } catch (const std::exception&) {
          return fmt::format("'{}' is not a number", text);
        }
        if (used != text.size()) return fmt::format("'{}' is not a number", text);
        if (!std::isfinite(value)) return fmt::format("'{}' is not a finite number", text);
        if (p.kind == Kind::integer && value != std::floor(value))
          return fmt::format("'{}' is not an integer", text);
        if (value < p.min || value > p.max) return fmt::format("{} is outside [{}, {}]", text, p.min, p.max);
        return "";
      },
      p.kind == Kind::integer ? "INT" : "NUMBER");
}

std::string long_names(const std::string& flags) {
  std::string out;
  std::size_t from = 0;
  while (from <= flags.size()) {
    const std::size_t comma = std::min(flags.find(',', from), flags.size());
    out += (out.empty() ? "--" : ",--") + flags.substr(from, comma - from);
    from = comma + 1;
  }
  return out;
}

std::string help_of(const ReconstructParameter& p) {
  if (p.kind == Kind::flag) return p.help;
  return fmt::format("{} (unset: {})", p.help, p.default_text);
}

}  // namespace

void add_reconstruct_flags(CLI::App* cmd, ReconstructFlags& flags) {
  for (const ReconstructParameter& p : reconstruct_parameters()) {
    if (p.name == "threads") continue;
    const std::string names = long_names(p.flag);
    if (p.kind == Kind::flag) {
      cmd->add_flag_callback(
          names, [&flags, name = p.name] { flags.switches[name] = true; }, help_of(p));
      continue;
    }
    CLI::Option* option = cmd->add_option_function<std::string>(
        names, [&flags, name = p.name](const std::string& text) { flags.values[name] = text; }, help_of(p));
    if (p.kind == Kind::choice)
      option->check(CLI::IsMember(p.choices));
    else
      option->check(number_in(p));
  }
}

ReconstructOptions reconstruct_options(const ReconstructFlags& flags, double rho, int threads,
                                       const MethodOptions& detector) {
  ReconstructOptions options;
  options.rho = rho;
  options.threads = threads;
  options.detector = detector;
  options.return_normals = false;  // the CLI writes no particle normals: the surface computes what it needs
  for (const auto& [name, text] : flags.values) set_reconstruct_parameter(options, name, text);
  for (const auto& [name, on] : flags.switches) set_reconstruct_parameter(options, name, on);
  return options;
}

std::string flag_of(const std::string& name) {
  for (const ReconstructParameter& p : reconstruct_parameters())
    if (p.name == name) return "--" + p.flag.substr(0, p.flag.find(','));
  return name;
}

}  // namespace brink::cli
