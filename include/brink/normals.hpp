// Implemented in src/surface/ (normals.cpp).
// Outward normals at the boundary particles (Sandim et al. 2016, Sec. 5, after Müller et al. 2003):
// the direction in which the particles' Gaussian-smoothed colour field falls fastest. They orient the
// point set that a surface reconstruction (brink/surface.hpp) is built from.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "brink/points.hpp"

namespace brink {

struct NormalOptions {
  double rho = 0.0;  // required, > 0: the sampling radius the boundary was found with (data length unit)
  double h = 0.0;    // smoothing length of the Gaussian W = exp(-r^2 / h^2) (data length unit); 0: rho
  // The kernel is cut at support * h: exp(-9) = 1.2e-4 of the peak at 3 h, so farther particles would
  // not turn a normal by more than a fraction of a degree. Must lie in [1, 10].
  double support = 3.0;
  int threads = 0;  // 0: OpenMP's default
};

// The normal of every boundary particle: n_i = -u_i / |u_i| with u_i = sum_j grad W_h(p_i - p_j) over
// all particles j (boundary or not) within support * h. The gradient of the summed kernel points into
// the particles, so n_i points out of the volume: away from the fluid at a free surface, into the
// hole at a cavity. Returns dim values per particle in input order (nx ny [nz]), unit length at
// boundary particles and zero at interior ones; also zero at a boundary particle whose neighbourhood
// is balanced (|u_i| below 1e-9 of sum_j |grad W_h|: a particle with no neighbour, or the centre of
// a symmetric cluster), where no direction is defined.
//
// Every sum runs in a fixed order, so the result does not depend on the number of threads.
// Throws InputError for a dimension other than 2 or 3, a coordinate count that is not a multiple of
// dim, a NaN or infinite coordinate (naming the particle), an is_boundary size other than the
// particle count, or an option out of range (naming it).
std::vector<double> boundary_normals(std::span<const double> coordinates, int dim,
                                     std::span<const std::uint8_t> is_boundary, const NormalOptions& options);

// The same for positions checked once by check_points() (brink/points.hpp): not checked again.
std::vector<double> boundary_normals(const ValidatedPoints& points, std::span<const std::uint8_t> is_boundary,
                                     const NormalOptions& options);

}  // namespace brink
