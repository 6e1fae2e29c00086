// The visibility test (paper, Sec. 3.2): from each viewpoint, the particles within the visibility
// radius are flipped and those whose images are corners of the hull of images + viewpoint are visible.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "brink/options.hpp"
#include "hpr/viewpoints.hpp"
#include "spatial/grid.hpp"

namespace brink {

template <int D>
struct VisibilityScratch {
  std::vector<Vec<D>> images;
  std::vector<std::uint32_t> slots;
  std::vector<std::uint32_t> corners;
};

// Appends to `visible` the slots (in no particular order) seen from one viewpoint (local coordinates). Slots
// marked in `duplicate_of_previous` are left out (their twin stands for them). The viewpoint itself is never
// reported; a particle sitting exactly on it takes its place in the hull. Returns how many particles
// went into the hull.
template <int D>
std::size_t visible_from(const SparseGrid<D>& grid, std::span<const std::uint8_t> duplicate_of_previous,
                         const Vec<D>& viewpoint, const DetectOptions& options, VisibilityScratch<D>& scratch,
                         std::vector<std::uint32_t>& visible);

// Runs the test from every viewpoint in parallel and sets slot_flags[s] = 1 for every visible slot.
// Returns the total hull input count. The flags are a union, so they do not depend on the schedule.
template <int D>
std::size_t mark_visible(const SparseGrid<D>& grid, std::span<const std::uint8_t> duplicate_of_previous,
                         const ViewpointSet<D>& viewpoints, const DetectOptions& options, int threads,
                         std::vector<std::uint8_t>& slot_flags);

}  // namespace brink
