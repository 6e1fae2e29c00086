// The band's frame, the same for the 2D curves and the 3D surfaces: its origin lies on a grid vertex
// below every particle by more than the band and two cells, so that every block the band reaches has
// non-negative indices and the local coordinates stay small (precision for data far from zero).
#pragma once

#include "spatial/vec.hpp"

namespace brink::band {

// The origin for particles whose lower corner is `lower` (ValidatedPoints::lower, found by the check),
// a grid of spacing `cell` and a band of `band` (data units).
template <int D>
Vec<D> band_origin(const Vec<D>& lower, double cell, double band);

extern template Vec<2> band_origin<2>(const Vec<2>&, double, double);
extern template Vec<3> band_origin<3>(const Vec<3>&, double, double);

}  // namespace brink::band
