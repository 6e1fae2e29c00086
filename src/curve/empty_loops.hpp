// Counter-clockwise loops around no particle are artefacts of the field far from reliable normals
// (beside a filament one particle thick): the test that finds them.
#pragma once

#include <vector>

#include "spatial/vec.hpp"

namespace brink::curve {

// For each loop: true when it is counter-clockwise (signed area > 0) and no particle lies inside it.
// Each loop reads only the particles in its bounding box and stops at the first one inside.
std::vector<char> empty_outer_loops(const std::vector<std::vector<Vec<2>>>& loops,
                                    const std::vector<double>& areas, const std::vector<Vec<2>>& particles,
                                    double cell, int threads);

}  // namespace brink::curve
