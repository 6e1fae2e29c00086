// boundary_normals (brink/normals.hpp) at a few particles only, for the band surfaces that read the
// colour field's normal where their planes need it (oriented_points.hpp).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "brink/normals.hpp"
#include "brink/points.hpp"

namespace brink::surface {

// boundary_normals' values at the 3D particles `at` (input indices, each once), 3 per particle in
// that order, to the bit (zero where theirs is): the same grid over every particle, without an array
// for all of them.
std::vector<double> boundary_normals_at(const ValidatedPoints& points, std::span<const std::uint32_t> at,
                                        const NormalOptions& options);

}  // namespace brink::surface
