// Müller et al. 2003 colour-field detector: |grad c| h above a threshold.
#include <cmath>

#include "brink/methods.hpp"
#include "methods/fields.hpp"
#include "sph/density.hpp"
#include "sph/sph_kernels.hpp"
#include "validation/option_ranges.hpp"

namespace brink::methods {
using namespace brink::sph;  // the SPH pieces shared with src/surface (src/sph/)
namespace {

template <int D, class Kernel>
MullerFields compute(std::span<const double> coordinates, const Kernel& w, int threads) {
  const ParticleSet<D> set(coordinates, w.support());
  // Müller's solver sums densities, so the colour field uses the summation volumes 1 / n_j.
  const std::vector<double> n = number_density(set, w, threads);
  std::vector<double> gradient_h(set.size());
  std::vector<std::uint32_t> neighbours(set.size());
  parallel_for(set.size(), threads, [&](std::uint32_t s) {
    Vec<D> g{};
    std::uint32_t count = 0;
    set.for_each_neighbour(s, w.support(), [&](std::uint32_t t, const Vec<D>& r, double r2) {
      if (t == s) return;
      if (r2 < w.support() * w.support()) ++count;
      const double f = w.grad_factor(r2) / n[t];
      for (int k = 0; k < D; ++k) g[k] += f * r[k];
    });
    gradient_h[s] = std::sqrt(squared_norm<D>(g)) * w.h;
    neighbours[s] = count;
  });
  return {set.to_input_order(gradient_h), set.to_input_order(neighbours)};
}

}  // namespace

MullerFields muller_fields(const ValidatedPoints& points, const MullerOptions& options) {
  return with_dim_and_kernel(points.dim(), options.kernel, options.h, [&](auto d, const auto& w) {
    return compute<decltype(d)::value>(points.coordinates(), w, options.threads);
  });
}

MullerFields muller_fields(std::span<const double> coordinates, int dim, const MullerOptions& options) {
  const ValidatedPoints points = check_points(coordinates, dim, "muller");
  validate(options);
  return muller_fields(points, options);
}

}  // namespace brink::methods

namespace brink {

std::vector<std::uint8_t> methods::muller_boundary(const ValidatedPoints& points,
                                                   const MullerOptions& options) {
  const MullerFields f = muller_fields(points, options);
  std::vector<std::uint8_t> flag(f.gradient_h.size());
  for (std::size_t i = 0; i < flag.size(); ++i)
    flag[i] = f.gradient_h[i] > options.gradient_threshold ||
              (options.isolated_is_boundary && f.neighbours[i] == 0);
  return flag;
}

std::vector<std::uint8_t> muller_boundary(std::span<const double> coordinates, int dim,
                                          const MullerOptions& options) {
  const ValidatedPoints points = check_points(coordinates, dim, "muller");
  validate(options);
  return methods::muller_boundary(points, options);
}

}  // namespace brink
