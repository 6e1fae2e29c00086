// The registry's entry for Müller et al. 2003: the colour field's gradient above a threshold.
#include "methods/fields.hpp"
#include "registry/entry.hpp"

namespace brink::registry {

const MethodEntry& muller_entry() {
  using O = MullerOptions;
  static const MethodEntry entry{
      Method::muller, "muller", "colour-field gradient |grad c| h above a threshold (Müller et al. 2003)",
      // The poly6 support is Müller's h: 2 rho, the support the other kernels get from h = rho.
      [](double rho, int threads) -> MethodOptions { return O{.h = 2.0 * rho, .threads = threads}; },
      kernel_method_parameters<O>(
          {number<O>("gradient_threshold", &O::gradient_threshold,
                     "threshold on the dimensionless |grad c| h"),
           flag<O>("isolated_is_boundary", &O::isolated_is_boundary, "flag particles with no neighbour")}),
      run_flags<O, methods::muller_boundary>};
  return entry;
}

}  // namespace brink::registry
