// The registry's entry for Marrone et al. 2010: the renormalisation matrix's eigenvalue, then a scan.
#include "methods/fields.hpp"
#include "registry/entry.hpp"

namespace brink::registry {

const MethodEntry& marrone_entry() {
  using O = MarroneOptions;
  static const MethodEntry entry{
      Method::marrone,
      "marrone",
      "smallest eigenvalue of the renormalisation matrix, then a scan region along the normal (Marrone et "
      "al. 2010)",
      [](double rho, int threads) -> MethodOptions { return O{.h = rho, .threads = threads}; },
      kernel_method_parameters<O>(
          {number<O>("lambda_surface", &O::lambda_surface, "at or below: free surface"),
           number<O>("lambda_interior", &O::lambda_interior,
                     "above: interior; in between the scan decides")}),
      run_flags<O, methods::marrone_boundary>};
  return entry;
}

}  // namespace brink::registry
