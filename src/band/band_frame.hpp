// The band's frame, the same for the 2D curves and the 3D surfaces: its origin lies on a grid vertex
// below every particle by more than the band and two cells, so that every block the band reaches has
// non-negative indices and the local coordinates stay small (precision for data far from zero).
#pragma once

#include <span>

#include "spatial/vec.hpp"

namespace brink::band {

// The origin for `coordinates` (D interleaved per particle, finite, at least one particle), a grid of
// spacing `cell` and a band of `band` (data units).
template <int D>
Vec<D> band_origin(std::span<const double> coordinates, double cell, double band, int threads);

extern template Vec<2> band_origin<2>(std::span<const double>, double, double, int);
extern template Vec<3> band_origin<3>(std::span<const double>, double, double, int);

}  // namespace brink::band
