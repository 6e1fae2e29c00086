// compare(): every method scored against the exact rho-boundary, computed once (the paper's Table 2).
#include <chrono>

#include "brink/method.hpp"
#include "exact/boundary_flags.hpp"
#include "registry/entry.hpp"

namespace brink {

Comparison compare(std::span<const double> coordinates, int dim, const ExactOptions& truth_options,
                   std::span<const MethodOptions> methods) {
  // Every option and the positions checked once, before the first (long) run.
  for (const MethodOptions& m : methods) validate(m);
  validate(truth_options);
  const ValidatedPoints points = check_points(coordinates, dim, "exact");
  Comparison out;
  const auto start = std::chrono::steady_clock::now();
  out.truth = exact::boundary_flags(points, truth_options);
  out.truth_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  registry::RunState state;
  for (const MethodOptions& m : methods) {
    const MethodResult r = registry::run_method(state, points, m);
    out.scores.push_back({r.method, classify(r.is_boundary, out.truth), r.boundary_count, r.seconds});
  }
  return out;
}

Comparison compare(std::span<const double> coordinates, int dim, double rho, std::span<const Method> methods,
                   int threads) {
  std::vector<MethodOptions> options;
  for (Method m : methods) options.push_back(default_options(m, rho, threads));
  return compare(coordinates, dim, ExactOptions{.rho = rho, .threads = threads}, options);
}

}  // namespace brink
