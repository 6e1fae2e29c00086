#include "hpr/visibility.hpp"

#include <algorithm>
#include <atomic>

#include "hpr/flip.hpp"
#include "hull/hull_corners.hpp"
#include "validation/interrupt.hpp"

namespace brink {

template <int D>
std::size_t visible_from(const SparseGrid<D>& grid, std::span<const std::uint8_t> duplicate_of_previous,
                         const Vec<D>& viewpoint, const DetectOptions& options, VisibilityScratch<D>& scratch,
                         std::vector<std::uint32_t>& visible) {
  const double radius = options.visibility_radius * options.rho;
  const double scale = 1.0 / radius;
  scratch.slots.clear();
  scratch.images.clear();
  bool particle_on_viewpoint = false;
  grid.for_each_within(viewpoint, radius, [&](std::uint32_t s, double d2) {
    if (duplicate_of_previous[s]) return;
    scratch.slots.push_back(s);
    scratch.images.push_back(flip<D>(scale * (grid.local_point(s) - viewpoint), options));
    particle_on_viewpoint = particle_on_viewpoint || d2 == 0.0;
  });
  const std::size_t n = scratch.slots.size();
  // Fewer than D + 1 particles span no full-dimensional hull with the viewpoint: all are visible.
  if (n < static_cast<std::size_t>(D) + 1) {
    visible.insert(visible.end(), scratch.slots.begin(), scratch.slots.end());
    return n;
  }
  // The viewpoint (the origin) joins the hull as index n; a particle on the viewpoint already is it.
  if (!particle_on_viewpoint) scratch.images.push_back(Vec<D>{});
  scratch.corners.clear();
  hull_corners(std::span<const Vec<D>>(scratch.images), scratch.corners);
  for (const std::uint32_t c : scratch.corners)
    if (c < n) visible.push_back(scratch.slots[c]);
  return n;
}

template <int D>
std::size_t mark_visible(const SparseGrid<D>& grid, std::span<const std::uint8_t> duplicate_of_previous,
                         const ViewpointSet<D>& viewpoints, const DetectOptions& options, int threads,
                         std::vector<std::uint8_t>& slot_flags) {
  slot_flags.assign(grid.point_count(), 0);
  const std::int64_t count = static_cast<std::int64_t>(viewpoints.local_positions.size());
  std::size_t hull_inputs = 0;
  InterruptCheck stop;  // Ctrl-C from Python: the rest of the viewpoints are skipped
#pragma omp parallel num_threads(threads) reduction(+ : hull_inputs)
  {
    // Per thread and kept between frames (OpenMP reuses its threads), like the hull's own buffers.
    thread_local VisibilityScratch<D> scratch;
    thread_local std::vector<std::uint32_t> visible;
    // Hull sizes vary by an order of magnitude between viewpoints: hand them out in small chunks.
#pragma omp for schedule(dynamic, 16)
    for (std::int64_t v = 0; v < count; ++v) {
      if (stop.requested()) continue;
      visible.clear();
      hull_inputs += visible_from<D>(grid, duplicate_of_previous, viewpoints.local_positions[v], options,
                                     scratch, visible);
      for (const std::uint32_t s : visible)
        std::atomic_ref<std::uint8_t>(slot_flags[s]).store(1, std::memory_order_relaxed);
    }
  }
  stop.throw_if_requested("hpr");
  return hull_inputs;
}

template std::size_t visible_from<2>(const SparseGrid<2>&, std::span<const std::uint8_t>, const Vec<2>&,
                                     const DetectOptions&, VisibilityScratch<2>&,
                                     std::vector<std::uint32_t>&);
template std::size_t visible_from<3>(const SparseGrid<3>&, std::span<const std::uint8_t>, const Vec<3>&,
                                     const DetectOptions&, VisibilityScratch<3>&,
                                     std::vector<std::uint32_t>&);
template std::size_t mark_visible<2>(const SparseGrid<2>&, std::span<const std::uint8_t>,
                                     const ViewpointSet<2>&, const DetectOptions&, int,
                                     std::vector<std::uint8_t>&);
template std::size_t mark_visible<3>(const SparseGrid<3>&, std::span<const std::uint8_t>,
                                     const ViewpointSet<3>&, const DetectOptions&, int,
                                     std::vector<std::uint8_t>&);

}  // namespace brink
