// He et al. 2012 detector: distance to the neighbours' kernel-weighted centre of mass, or low density.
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
HeFields compute(std::span<const double> coordinates, const Kernel& w, const HeOptions& o) {
  const ParticleSet<D> set(coordinates, w.support());
  std::vector<double> offset_h(set.size()), density(set.size());
  std::vector<std::uint32_t> neighbours(set.size());
  parallel_for(set.size(), o.threads, [&](std::uint32_t s) {
    // x_i - xbar_i = sum_j W_ij (x_i - x_j) / sum_j W_ij over j != i, which needs no absolute position.
    Vec<D> moment{};
    double weight = 0.0, n = w.value(0.0);
    std::uint32_t count = 0;
    set.for_each_neighbour(s, w.support(), [&](std::uint32_t t, const Vec<D>& r, double r2) {
      if (t == s) return;
      const double wt = w.value(r2);
      if (wt <= 0.0) return;
      ++count;
      weight += wt;
      for (int k = 0; k < D; ++k) moment[k] += wt * r[k];
    });
    n += weight;
    offset_h[s] = weight > 0.0 ? std::sqrt(squared_norm<D>(moment)) / weight / w.h : 0.0;
    density[s] = n;
    neighbours[s] = count;
  });
  HeFields f;
  f.reference_density = reference_density(density, o.reference_percentile, o.reference_density);
  for (double& n : density) n /= f.reference_density;
  f.offset_h = set.to_input_order(offset_h);
  f.density_ratio = set.to_input_order(density);
  f.neighbours = set.to_input_order(neighbours);
  return f;
}

}  // namespace

HeFields he_fields(const ValidatedPoints& points, const HeOptions& options) {
  return with_dim_and_kernel(points.dim(), options.kernel, options.h, [&](auto d, const auto& w) {
    return compute<decltype(d)::value>(points.coordinates(), w, options);
  });
}

HeFields he_fields(std::span<const double> coordinates, int dim, const HeOptions& options) {
  const ValidatedPoints points = check_points(coordinates, dim, "he");
  validate(options);
  return he_fields(points, options);
}

}  // namespace brink::methods

namespace brink {

std::vector<std::uint8_t> methods::he_boundary(const ValidatedPoints& points, const HeOptions& options) {
  const HeFields f = he_fields(points, options);
  std::vector<std::uint8_t> flag(f.offset_h.size());
  // A particle with no neighbour has no centre of mass to compare with: it is a boundary particle.
  for (std::size_t i = 0; i < flag.size(); ++i)
    flag[i] = f.neighbours[i] == 0 || f.offset_h[i] > options.offset_threshold ||
              f.density_ratio[i] < options.density_threshold;
  return flag;
}

std::vector<std::uint8_t> he_boundary(std::span<const double> coordinates, int dim,
                                      const HeOptions& options) {
  const ValidatedPoints points = check_points(coordinates, dim, "he");
  validate(options);
  return methods::he_boundary(points, options);
}

}  // namespace brink
