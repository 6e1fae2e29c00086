#include "methods/fields.hpp"
#include "sph/density.hpp"
#include "sph/sph_kernels.hpp"
#include "validation/checks.hpp"

namespace brink::methods {
using namespace brink::sph;  // the SPH pieces shared with src/surface (src/sph/)

std::vector<double> sph_number_density(std::span<const double> coordinates, int dim, double h,
                                       SphKernel kernel, int threads) {
  const ValidatedPoints points = check_points(coordinates, dim, "number density");
  const Checks c{"number density"};
  c.positive("h", h);
  c.kernel(static_cast<int>(kernel), 3);
  c.threads(threads);
  return with_dim_and_kernel(points.dim(), kernel, h, [&](auto d, const auto& w) {
    const ParticleSet<decltype(d)::value> set(coordinates, w.support());
    return set.to_input_order(number_density(set, w, threads));
  });
}

}  // namespace brink::methods
