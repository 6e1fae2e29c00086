// compare(): every method scored against the exact rho-boundary, computed once (the paper's Table 2).
#include <chrono>

#include "brink/method.hpp"

namespace brink {

Comparison compare(std::span<const double> coordinates, int dim, const ExactOptions& truth_options,
                   std::span<const MethodOptions> methods) {
  for (const MethodOptions& m : methods) validate(m);
  Comparison out;
  const auto start = std::chrono::steady_clock::now();
  out.truth = exact_boundary(coordinates, dim, truth_options);
  out.truth_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  BoundaryFinder finder;
  for (const MethodOptions& m : methods) {
    const MethodResult r = finder.run(coordinates, dim, m);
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
