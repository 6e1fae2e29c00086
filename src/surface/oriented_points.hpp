// The boundary particles as the band methods and Poisson take them: positions with outward normals,
// and apart from them the sheets, the thin parts' envelope points, the particles without a normal and
// the droplets. With the colour field's normals given, or (the band methods) with the planes' normals
// first and the colour field's computed only where the planes need them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "brink/normals.hpp"
#include "brink/points.hpp"
#include "spatial/grid.hpp"
#include "spatial/vec.hpp"

namespace brink::surface {

// The boundary particles with a normal, as two interleaved arrays, and those in one-particle-thick
// sheets, which the band methods wrap in an envelope instead (their normals lie in the sheet or
// vanish).
struct OrientedPoints {
  std::vector<double> points, normals, sheets;
  // In `points` too: boundary particles next to a sheet, and those of thin parts moved inward
  // (sheets.hpp); both get the envelope.
  std::vector<double> rims;
  // Boundary particles without a normal (no neighbour within the normals' reach: a droplet of one
  // particle), which the band methods wrap in the envelope alone and never drop as too small.
  std::vector<double> lone;
  // Droplets (droplets.hpp), each its particles' coordinates: their hulls instead of fits, never
  // dropped; their particles are in none of the lists above.
  std::vector<std::vector<double>> droplets;
  std::size_t droplet_particles() const {
    std::size_t n = 0;
    for (const std::vector<double>& d : droplets) n += d.size() / 3;
    return n;
  }
  std::size_t size() const { return points.size() / 3; }
  std::size_t sheet_count() const { return sheets.size() / 3; }
};

// The particles' roles that sheets.hpp and droplets.hpp found: `sheet` per particle (or empty), and
// the droplets' particle indices.
struct ParticleRoles {
  std::span<const std::uint8_t> is_boundary;
  std::span<const std::uint8_t> sheet;
  const std::vector<std::vector<std::uint32_t>>& droplets;
};

// With the colour field's `normals` (3 per particle, zero where none) as they are: Poisson's points.
OrientedPoints oriented_points(std::span<const double> coordinates, const ParticleRoles& roles,
                               std::span<const double> normals, double cell);

// The band methods' points with the given `normals` replaced by the planes' (plane_normals.hpp), the
// planes' radius rho, each side found against the interior `particles` (a grid whose local frame is the
// positions minus `origin`).
OrientedPoints planes_oriented_points(std::span<const double> coordinates, const ParticleRoles& roles,
                                      std::span<const double> normals, double cell, double rho, int threads,
                                      const SparseGrid<3>& particles, const Vec<3>& origin);

// The same without given normals: the colour field's (boundary_normals with `colour_field`) computed
// only for the particles whose planes need them and for the thin parts' (their envelope points move
// inward along it); `computed` and `seconds` receive their count and the time that took. The same points and
// normals as the call above with every normal given, to the bit, unless a particle whose plane and interior
// decide its normal has a colour-field normal of exactly zero (its neighbours balance), which this keeps and
// that drops.
OrientedPoints planes_oriented_points(const ValidatedPoints& points, const ParticleRoles& roles,
                                      const NormalOptions& colour_field, double cell, double rho, int threads,
                                      const SparseGrid<3>& particles, const Vec<3>& origin,
                                      std::size_t& computed, double& seconds);

}  // namespace brink::surface
