// The registry's entry for He et al. 2012: offset from the neighbours' centre of mass, or low density.
#include "methods/fields.hpp"
#include "registry/entry.hpp"

namespace brink::registry {

const MethodEntry& he_entry() {
  using O = HeOptions;
  static const MethodEntry entry{
      Method::he,
      "he",
      "distance to the neighbours' centre of mass, or a low SPH density (He et al. 2012)",
      [](double rho, int threads) -> MethodOptions { return O{.h = rho, .threads = threads}; },
      kernel_method_parameters<O>(
          {number<O>("offset_threshold", &O::offset_threshold,
                     "surface when |x - xbar| exceeds this times h"),
           number<O>("density_threshold", &O::density_threshold,
                     "surface when the density is below this times the rest density")}),
      run_flags<O, methods::he_boundary>};
  return entry;
}

}  // namespace brink::registry
