#include "band/band_frame.hpp"

#include <cmath>

namespace brink::band {

template <int D>
Vec<D> band_origin(const Vec<D>& lower, double cell, double band) {
  Vec<D> origin = lower;
  for (int k = 0; k < D; ++k) origin[k] = std::floor(origin[k] / cell) * cell - (band + 2.0 * cell);
  return origin;
}

template Vec<2> band_origin<2>(const Vec<2>&, double, double);
template Vec<3> band_origin<3>(const Vec<3>&, double, double);

}  // namespace brink::band
