#include "methods/particles.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "brink/error.hpp"
#include "spatial/point_copy.hpp"

namespace brink::methods {

void check_coordinates(std::span<const double> coordinates, int dim) {
  if (dim != 2 && dim != 3) throw InputError(fmt::format("dimension must be 2 or 3 (got {})", dim));
  if (coordinates.size() % static_cast<std::size_t>(dim) != 0)
    throw InputError(
        fmt::format("{} coordinates are not a whole number of {}D points", coordinates.size(), dim));
  for (std::size_t i = 0; i < coordinates.size(); ++i)
    if (!std::isfinite(coordinates[i]))
      throw InputError(fmt::format("particle {} has a non-finite coordinate ({})", i / dim, coordinates[i]));
  // Slots are 32-bit; one value stays free as a sentinel.
  if (coordinates.size() / dim >= std::numeric_limits<std::uint32_t>::max())
    throw InputError(fmt::format("{} particles exceed the supported 2^32 - 2", coordinates.size() / dim));
}

template <int D>
ParticleSet<D>::ParticleSet(std::span<const double> coordinates, double cell_size) {
  std::vector<Vec<D>> points;
  const Vec<D> lo = copy_points<D>(coordinates, 1, points);
  // Origin at the lower corner: local coordinates stay small, which keeps precision for data far
  // from zero.
  grid_.build(points, lo, cell_size);
}

template class ParticleSet<2>;
template class ParticleSet<3>;

}  // namespace brink::methods
