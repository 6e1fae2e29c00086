// The registry's entry for Orthmann et al. 2013: each particle's SPH estimate of surface area.
#include "methods/fields.hpp"
#include "registry/entry.hpp"

namespace brink::registry {

const MethodEntry& orthmann_entry() {
  using O = OrthmannOptions;
  static const MethodEntry entry{
      Method::orthmann,
      "orthmann",
      "per-particle surface area above a fraction of a particle's cross-section (Orthmann et al. 2013)",
      [](double rho, int threads) -> MethodOptions { return O{.h = rho, .threads = threads}; },
      kernel_method_parameters<O>(
          {number<O>("area_threshold", &O::area_threshold, "in units of one particle's cross-section"),
           flag<O>("isolated_is_boundary", &O::isolated_is_boundary, "flag particles with no neighbour")}),
      run_flags<O, methods::orthmann_boundary>};
  return entry;
}

}  // namespace brink::registry
