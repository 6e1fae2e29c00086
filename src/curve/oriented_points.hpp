// The boundary particles that a curve is fitted to, with their unit normals, checked.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "brink/points.hpp"
#include "spatial/vec.hpp"

namespace brink::curve {

struct OrientedPoints {
  std::vector<Vec<2>> points;      // boundary particles with a normal, in input order
  std::vector<Vec<2>> normals;     // their unit outward normals
  std::vector<Vec<2>> unoriented;  // boundary particles whose normal was zero
  std::size_t particles = 0;       // all particles
  std::size_t boundary = 0;        // all boundary particles
};

// Throws InputError "<stage>: closed curves need 2D particles ..." unless `particles` are 2D (a view
// checked for another stage may be 3D).
void check_two_dimensional(std::string_view stage, const ValidatedPoints& particles);

// Validates the sizes and values (see reconstruct_curves; `particles` are 2D and checked) and gathers the
// boundary particles with a non-zero normal. Throws InputError for bad sizes, non-finite values (naming the
// particle), fewer than 3 usable boundary particles, every particle a boundary particle, or collinear
// boundary particles.
OrientedPoints gather_oriented_points(const ValidatedPoints& particles,
                                      std::span<const std::uint8_t> is_boundary,
                                      std::span<const double> normals);

}  // namespace brink::curve
