#include "sph/particles.hpp"

#include <algorithm>

#include "brink/error.hpp"
#include "spatial/point_copy.hpp"

namespace brink::sph {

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

}  // namespace brink::sph
