// Boundary particles in a sheet one particle thick (the thin front of a splash): fluid lies on both of
// their sides, so no single outward normal describes them, and the band surface wraps them in an
// envelope of their own (sheet_field.hpp) instead of fitting spheres to their normals.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "spatial/vec.hpp"

namespace brink::surface {

// Whether each of `particles` is a sheet particle: a boundary particle with at least 3 neighbours
// within rho that span a plane through it (the middle eigenvalue of their offsets' second moment at
// least a quarter of the largest), with an out-of-plane offset of at most 0.2 rho root-mean-square.
// A particle on a face of a volume has the layer below it among its neighbours: at a spacing of
// rho / 1.5 its out-of-plane RMS is 0.41 rho, twice the limit; a lattice sheet jittered by a quarter
// spacing gives about 0.12 rho. Deterministic; the threads share the particles.
std::vector<std::uint8_t> sheet_particles(const std::vector<Vec<3>>& particles,
                                          std::span<const std::uint8_t> is_boundary, double rho, int threads);

}  // namespace brink::surface
