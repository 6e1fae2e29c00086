// Boundary particles in a sheet one particle thick (the thin front of a splash): fluid lies on both of
// their sides, so no single outward normal describes them, and the band surface wraps them in an
// envelope of their own (sheet_field.hpp) instead of fitting spheres to their normals.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "spatial/grid.hpp"

namespace brink::surface {

// Whether each of `particles` is a sheet particle: a boundary particle with at least 3 neighbours
// within rho, all of them boundary particles, that span a plane through it (the middle eigenvalue of
// their offsets' second moment at least a quarter of the largest) and lie within rho / 4 of it; and
// within 2 rho, balanced across that plane: their mean offset across it at most a quarter of their
// mean distance, and as many more than rho / 2 above it as below, within a factor of 4, counting
// those within rho of its normal line (not the sheet's own bend). A particle on a face of a volume
// has the layer below it among its neighbours, about rho / 1.4 deep at the usual spacings, or, where
// that layer lies beyond rho (a surface sampled more densely than the inside, as gmsh's bunny), the
// inside within 2 rho on one side; a lattice sheet jittered by 0.15 spacings across itself stays
// within 0.3 spacings of its plane. Deterministic; the threads share the particles.
// kSheet for a sheet particle; kSheetRim for a boundary particle within rho of one that is not one
// itself (where a sheet joins a volume: it keeps its normal and also gets the envelope); kThin for
// any other boundary particle with at least 3 neighbours within rho, all boundary particles, and no
// interior particle within 1.5 rho, where the particles are flatter than a ball: a part about two
// layers thick (a splash's front), where the particles of both sides, and those between them that
// the detector flags with the normals of neither, meet in one fit, which leaves holes through it; it
// keeps its normal and also gets the envelope. 0 otherwise.
constexpr std::uint8_t kSheet = 1, kSheetRim = 2, kThin = 3;
// `grid` holds all the particles (any cell size; rho is quickest); the flags are by input index.
std::vector<std::uint8_t> sheet_particles(const SparseGrid<3>& grid,
                                          std::span<const std::uint8_t> is_boundary, double rho, int threads);

}  // namespace brink::surface
