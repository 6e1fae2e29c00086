// The registry's entry for the exact rho-boundary, the ground truth (Voronoi cells reaching rho).
#include "exact/boundary_flags.hpp"
#include "registry/entry.hpp"

namespace brink::registry {
const MethodEntry& exact_entry() {
  using O = ExactOptions;
  static const MethodEntry entry{
      Method::exact,
      "exact",
      "the exact rho-boundary: particles whose Voronoi cell reaches distance rho (the ground truth)",
      [](double rho, int threads) -> MethodOptions { return O{.rho = rho, .threads = threads}; },
      {number<O>("rho", &O::rho, "sampling radius, data length unit"),
       number<O>(
           "tie_tolerance", &O::tie_tolerance,
           "relative tolerance: a Voronoi vertex at rho (1 - tie_tolerance) or beyond counts, in [0, 1)"),
       threads_parameter<O>()},
      run_flags<O, exact::boundary_flags>};
  return entry;
}

}  // namespace brink::registry
