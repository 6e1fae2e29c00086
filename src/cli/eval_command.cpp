// brink eval: a method's flags against the exact rho-boundary (or given labels), with the metrics of
// the paper's Sec. 4.
#include <fmt/format.h>

#include <string>

#include "brink/error.hpp"
#include "brink/exact.hpp"
#include "brink/io.hpp"
#include "brink/method.hpp"
#include "brink/metrics.hpp"
#include "cli/commands.hpp"
#include "cli/common_options.hpp"
#include "cli/labels.hpp"
#include "cli/paths.hpp"

namespace brink::cli {
namespace {

struct EvalArgs {
  std::string input;
  std::string truth;
  std::string output;
  bool json = false;
  std::string method = "hpr";
  CommonArgs common;
};

// Per-particle outcome for viewing: 0 TN, 1 TP, 2 FP, 3 FN.
std::vector<std::uint8_t> outcome_classes(const std::vector<std::uint8_t>& predicted,
                                          const std::vector<std::uint8_t>& truth) {
  std::vector<std::uint8_t> c(predicted.size());
  for (std::size_t i = 0; i < c.size(); ++i)
    c[i] = truth[i] ? (predicted[i] ? 1 : 3) : (predicted[i] ? 2 : 0);
  return c;
}

void run_eval(const EvalArgs& args) {
  if (!args.output.empty()) {
    ReadFiles reads;
    reads.add_input(args.input, args.common.input_format);
    if (!args.truth.empty()) reads.add(args.truth, fmt::format("the --truth file {}", args.truth));
    check_outputs(reads, {args.output}, "");
  }
  const Method method = parse_method(args.method);
  args.common.options(method);  // flags checked before reading
  const io::ParticleData data = read_input(args.input, args.common);
  const double rho = args.common.rho_for(data, args.input);
  const MethodOptions options = args.common.options(method, rho);
  std::vector<std::uint8_t> truth;
  if (!args.truth.empty()) truth = read_labels(args.truth, data.size());
  const auto [outcome, counts] = naming_file(args.input, [&] {
    if (truth.empty())
      truth = exact_boundary(data.coordinates, data.dim, {.rho = rho, .threads = args.common.threads});
    MethodResult result = find_boundary(data.coordinates, data.dim, options);
    const ClassificationCounts scores = classify(result.is_boundary, truth);
    return std::pair{std::move(result), scores};
  });
  if (args.json) {
    fmt::print(
        R"({{"method": "{}", "particles": {}, "tp": {}, "tn": {}, "fp": {}, "fn": {}, "recall": {:.6f}, )"
        R"("fpr": {:.6f}, "mc": {:.6f}, "seconds": {:.6f}}})"
        "\n",
        method_name(method), data.size(), counts.tp, counts.tn, counts.fp, counts.fn, counts.recall(),
        counts.fpr(), counts.mc(), outcome.seconds);
  } else {
    fmt::print("{}: {} particles, method {} against {}\n", args.input, data.size(), method_name(method),
               args.truth.empty() ? "the exact rho-boundary" : args.truth);
    fmt::print("  TP {}  TN {}  FP {}  FN {}\n", counts.tp, counts.tn, counts.fp, counts.fn);
    fmt::print("  recall {:.4f}  FPR {:.4f}  MC {:.4f}  ({:.3f} s)\n", counts.recall(), counts.fpr(),
               counts.mc(), outcome.seconds);
  }
  if (!args.output.empty()) {
    const auto classes = outcome_classes(outcome.is_boundary, truth);
    const io::LabelColumn columns[] = {
        {"outcome", classes}, {"boundary", outcome.is_boundary}, {"truth", truth}};
    io::write_particles(args.output, data, columns);
  }
}

}  // namespace

void register_eval(CLI::App& app) {
  auto args = std::make_shared<EvalArgs>();
  CLI::App* cmd =
      app.add_subcommand("eval", "Score a method against the exact rho-boundary (Recall, FPR, MC)");
  cmd->add_option("input", args->input, input_help())->required();
  add_method_option(cmd, args->method, "Method to score");
  cmd->add_option("--truth", args->truth,
                  "Reference labels, one 0/1 per line (default: the exact rho-boundary)");
  cmd->add_flag("--json", args->json, "One JSON object: tp tn fp fn recall fpr mc seconds");
  cmd->add_option("-o,--output", args->output,
                  "Per-particle file (.ply/.vtk, or .xyz with positions, .txt labels only) with 'outcome' (0 "
                  "TN, 1 TP, 2 FP, 3 FN), 'boundary', 'truth'");
  add_common_options(cmd, args->common);
  cmd->callback([args] { run_eval(*args); });
}

}  // namespace brink::cli
