#include "band/band_frame.hpp"

#include <cmath>

#include "spatial/point_copy.hpp"

namespace brink::band {

template <int D>
Vec<D> band_origin(std::span<const double> coordinates, double cell, double band, int threads) {
  Vec<D> origin = lower_corner<D>(coordinates, threads);
  for (int k = 0; k < D; ++k) origin[k] = std::floor(origin[k] / cell) * cell - (band + 2.0 * cell);
  return origin;
}

template Vec<2> band_origin<2>(std::span<const double>, double, double, int);
template Vec<3> band_origin<3>(std::span<const double>, double, double, int);

}  // namespace brink::band
