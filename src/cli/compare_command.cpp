// brink compare: every method on one frame against the exact rho-boundary, as the paper's Table 2.
#include <fmt/format.h>

#include <sstream>
#include <string>

#include "brink/error.hpp"
#include "brink/method.hpp"
#include "cli/commands.hpp"
#include "cli/common_options.hpp"

namespace brink::cli {
namespace {

struct CompareArgs {
  std::string input;
  std::string methods;  // empty: every method
  bool json = false;
  CommonArgs common;
};

std::vector<MethodOptions> chosen_methods(const CompareArgs& args, double rho) {
  std::vector<Method> methods;
  if (args.methods.empty()) methods.assign(all_methods().begin(), all_methods().end());
  std::stringstream in(args.methods);
  for (std::string name; std::getline(in, name, ',');) try {
      methods.push_back(parse_method(name));
    } catch (const InputError& e) {
      throw InputError(fmt::format("--methods: {}", e.what()));
    }
  if (methods.empty()) throw InputError("--methods: no method given");
  std::vector<MethodOptions> options;
  for (Method m : methods) options.push_back(args.common.options(m, rho));
  return options;
}

void run_compare(const CompareArgs& args) {
  chosen_methods(args, args.common.rho_auto() ? 1.0 : args.common.rho);  // names checked before reading
  const io::ParticleData data = read_input(args.input, args.common);
  const double rho = args.common.rho_for(data, args.input);
  const std::vector<MethodOptions> methods = chosen_methods(args, rho);
  const Comparison c = naming_file(args.input, [&] {
    return compare(data.coordinates, data.dim, {.rho = rho, .threads = args.common.threads}, methods);
  });
  if (!args.json)
    fmt::print("{}: {} particles, rho {}, against the exact rho-boundary\n{:<10} {:>8} {:>8} {:>8} {:>9}\n",
               args.input, data.size(), rho, "method", "recall", "FPR", "MC", "seconds");
  std::vector<std::string> rows;
  for (const MethodScore& s : c.scores) {
    const ClassificationCounts& k = s.counts;
    if (args.json)
      rows.push_back(fmt::format(
          R"({{"method": "{}", "recall": {:.6f}, "fpr": {:.6f}, "mc": {:.6f}, "seconds": {:.6f}}})",
          method_name(s.method), k.recall(), k.fpr(), k.mc(), s.seconds));
    else
      fmt::print("{:<10} {:>8.4f} {:>8.4f} {:>8.4f} {:>9.4f}\n", method_name(s.method), k.recall(), k.fpr(),
                 k.mc(), s.seconds);
  }
  if (args.json) fmt::print("[{}]\n", fmt::join(rows, ", "));
}

}  // namespace

void register_compare(CLI::App& app) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* cmd = app.add_subcommand("compare",
                                     "Run several methods on one frame and score each against the exact "
                                     "rho-boundary (the paper's Table 2)");
  cmd->add_option("input", args->input, input_help())->required();
  std::string all;
  for (Method m : all_methods()) all += (all.empty() ? "" : ",") + std::string(method_name(m));
  cmd->add_option("--methods", args->methods, "Comma-separated methods (default: " + all + ")");
  cmd->add_flag("--json", args->json, "A JSON list of objects: method recall fpr mc seconds");
  add_common_options(cmd, args->common);
  cmd->callback([args] { run_compare(*args); });
}

}  // namespace brink::cli
