#include "sph/density.hpp"

#include <algorithm>
#include <cmath>

namespace brink::sph {

double reference_density(std::vector<double> densities, double fraction, double given) {
  if (given > 0.0) return given;
  if (densities.empty()) return 0.0;
  // Nearest rank: the smallest value with at least `fraction` of the data at or below it.
  const double rank = std::ceil(fraction * static_cast<double>(densities.size()));
  const std::size_t k =
      static_cast<std::size_t>(std::clamp(rank, 1.0, static_cast<double>(densities.size()))) - 1;
  std::nth_element(densities.begin(), densities.begin() + static_cast<std::ptrdiff_t>(k), densities.end());
  return densities[k];
}

}  // namespace brink::sph
