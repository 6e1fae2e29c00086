// Which components of a reconstructed mesh the particles support: each particle counts for the
// component of its nearest mesh vertex within a radius.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "brink/surface.hpp"

namespace brink::surface {

// For each of the `count` components (per-triangle labels `component`), the number of points
// (3 values each) whose nearest mesh vertex within `radius` belongs to it.
std::vector<std::size_t> component_support(const SurfaceMesh& mesh,
                                           const std::vector<std::uint32_t>& component, std::size_t count,
                                           const std::vector<double>& points, double radius, int threads);

}  // namespace brink::surface
