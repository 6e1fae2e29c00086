// boundary_normals (brink/normals.hpp) at a few particles only, for the band surfaces that read the
// colour field's normal where their planes need it (oriented_points.hpp).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "brink/normals.hpp"
#include "brink/points.hpp"
#include "spatial/grid.hpp"
#include "spatial/vec.hpp"

namespace brink::surface {

// boundary_normals' values at the 3D particles `at` (input indices, each once), 3 per particle in
// that order, to the bit (zero where theirs is), without an array for all of them: its grid built
// over only the particles within the support of one of `at`, which `particles` (every particle, local
// positions: the coordinates minus `origin`) finds (on the 1.9M Enright frame 761K particles for 6,964
// normals).
std::vector<double> boundary_normals_at(const ValidatedPoints& points, std::span<const std::uint32_t> at,
                                        const NormalOptions& options, const SparseGrid<3>& particles,
                                        const Vec<3>& origin);

}  // namespace brink::surface
