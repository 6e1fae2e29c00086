// The neighbour machinery the four kernel-based detectors share: checked input, the particles in the
// sparse grid, the loop over a particle's neighbours and the parallel loop over particles.
#pragma once

#include <omp.h>

#include <cstdint>
#include <span>
#include <type_traits>
#include <vector>

#include "spatial/grid.hpp"
#include "spatial/vec.hpp"
#include "sph/sph_kernels.hpp"
#include "validation/team.hpp"

namespace brink::sph {

// Calls f(std::integral_constant<int, D>) for dim = D (2 or 3; checked before).
template <class F>
decltype(auto) with_dim(int dim, F&& f) {
  if (dim == 2) return f(std::integral_constant<int, 2>{});
  return f(std::integral_constant<int, 3>{});
}

// Calls f(std::integral_constant<int, D>, kernel) for the data's dimension and the chosen kernel, so
// each method writes its computation once as a template over both.
template <class F>
decltype(auto) with_dim_and_kernel(int dim, SphKernel kind, double h, F&& f) {
  return with_dim(dim, [&](auto d) {
    return with_kernel<decltype(d)::value>(kind, h, [&](const auto& w) { return f(d, w); });
  });
}

// The particles sorted into grid cells. Work runs in slot order (cell by cell, which keeps
// neighbours close in memory); to_input_order() hands results back in the caller's order.
template <int D>
class ParticleSet {
 public:
  // `cell_size` should be the largest radius the caller will search, so a search touches 3^D cells.
  ParticleSet(std::span<const double> coordinates, double cell_size);

  std::uint32_t size() const { return static_cast<std::uint32_t>(grid_.point_count()); }
  // Position of slot s relative to the grid origin (the lower corner of the data).
  const Vec<D>& point(std::uint32_t s) const { return grid_.local_point(s); }

  // Calls f(t, r, r2) for every slot t within `radius` of slot s, s itself included (r = 0), with
  // r = x_s - x_t and r2 = |r|^2. The order is fixed by the grid, so sums over it are reproducible.
  template <class F>
  void for_each_neighbour(std::uint32_t s, double radius, F&& f) const {
    const Vec<D>& xs = grid_.local_point(s);
    grid_.for_each_within(xs, radius,
                          [&](std::uint32_t t, double r2) { f(t, xs - grid_.local_point(t), r2); });
  }

  // Per-slot values (`width` per slot) in input order.
  template <class T>
  std::vector<T> to_input_order(const std::vector<T>& per_slot, int width = 1) const {
    std::vector<T> out(per_slot.size());
    for (std::uint32_t s = 0; s < size(); ++s)
      for (int k = 0; k < width; ++k)
        out[std::size_t(grid_.input_index(s)) * width + k] = per_slot[std::size_t(s) * width + k];
    return out;
  }

 private:
  SparseGrid<D> grid_;
};

extern template class ParticleSet<2>;
extern template class ParticleSet<3>;

// Runs f(s) for s in [0, n) on `threads` OpenMP threads (0: OpenMP's default). f must not throw.
template <class F>
void parallel_for(std::uint32_t n, int threads, F&& f) {
  const int team = team_size(threads);
#pragma omp parallel for num_threads(team) schedule(dynamic, 256)
  for (std::int64_t s = 0; s < static_cast<std::int64_t>(n); ++s) f(static_cast<std::uint32_t>(s));
}

}  // namespace brink::sph
