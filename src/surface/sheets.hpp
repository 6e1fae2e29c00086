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
// least a quarter of the largest) and all lie within rho / 4 of that plane. A particle on a face of a
// volume has the layer below it among its neighbours, about rho / 1.4 deep at the usual spacings;
// a lattice sheet jittered by 0.15 spacings across itself stays within 0.3 spacings. And within rho
// of its normal line and 2 rho of it, no particle lies more than rho / 2 off that plane on one side only (a surface sampled so sparsely
// that its next layer lies beyond rho; a sheet along a volume's face, one spacing above it, is not one
// particle thick). Deterministic; the threads share the particles.
// kSheet for a sheet particle; kSheetRim for a boundary particle within rho of one that is not one
// itself (where a sheet joins a volume: it keeps its normal and also gets the envelope); 0 otherwise.
constexpr std::uint8_t kSheet = 1, kSheetRim = 2;
std::vector<std::uint8_t> sheet_particles(const std::vector<Vec<3>>& particles,
                                          std::span<const std::uint8_t> is_boundary, double rho, int threads);

}  // namespace brink::surface
