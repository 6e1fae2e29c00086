// SPH number density n_i = sum_j W(x_i - x_j) (self included) and the rest density taken from it.
// With equal masses m, the mass density is m n_i and the volume m / rho_i is 1 / n_i, so the mass
// never enters.
#pragma once

#include <vector>

#include "sph/particles.hpp"

namespace brink::sph {

// Per-slot number density with `kernel`.
template <int D, class Kernel>
std::vector<double> number_density(const ParticleSet<D>& set, const Kernel& kernel, int threads) {
  std::vector<double> n(set.size());
  parallel_for(set.size(), threads, [&](std::uint32_t s) {
    double sum = 0.0;
    set.for_each_neighbour(s, kernel.support(),
                           [&](std::uint32_t, const Vec<D>&, double r2) { sum += kernel.value(r2); });
    n[s] = sum;
  });
  return n;
}

// The `fraction` quantile (nearest rank) of the densities, or `given` when it is > 0. 0 for no data.
double reference_density(std::vector<double> densities, double fraction, double given);

// The rest density: `given` when it is > 0, else the `fraction` quantile of the number densities
// (computed only then).
template <int D, class Kernel>
double rest_density(const ParticleSet<D>& set, const Kernel& kernel, double fraction, double given,
                    int threads) {
  return given > 0.0 ? given : reference_density(number_density(set, kernel, threads), fraction, 0.0);
}

}  // namespace brink::sph
