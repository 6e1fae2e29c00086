// Orthmann et al. 2013 detector: the SPH surface area a particle carries, above an area threshold.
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
OrthmannFields compute(std::span<const double> coordinates, const Kernel& w, const OrthmannOptions& o) {
  const ParticleSet<D> set(coordinates, w.support());
  OrthmannFields f;
  f.reference_density = rest_density(set, w, o.reference_percentile, o.reference_density, o.threads);
  const double volume = 1.0 / f.reference_density;
  // A particle's cross-section: the face of the cube (square) of its rest volume.
  const double cross_section = std::pow(volume, (D - 1.0) / D);
  std::vector<double> area(set.size()), ratio(set.size());
  std::vector<std::uint32_t> neighbours(set.size());
  parallel_for(set.size(), o.threads, [&](std::uint32_t s) {
    Vec<D> g{};
    std::uint32_t count = 0;
    set.for_each_neighbour(s, w.support(), [&](std::uint32_t t, const Vec<D>& r, double r2) {
      if (t == s) return;
      if (r2 < w.support() * w.support()) ++count;
      const double gf = w.grad_factor(r2);
      for (int k = 0; k < D; ++k) g[k] += gf * r[k];
    });
    // grad c_i = V_0 sum_j grad W_ij and a_i = 2 V_0 |grad c_i|. The factor 2: c falls from 1 to 0
    // across the surface, but the particles only sample its inner half (c is about 1/2 at the
    // outermost layer), so sum_i V_0 |grad c_i| is half the area; on a lattice slab the sum over one
    // face is exactly half the face area times the full-kernel moment sum_j -W'_ij z_ij^2 / r_ij V_0 = 1.
    area[s] = 2.0 * volume * volume * std::sqrt(squared_norm<D>(g));
    ratio[s] = area[s] / cross_section;
    neighbours[s] = count;
  });
  f.area = set.to_input_order(area);
  f.area_ratio = set.to_input_order(ratio);
  f.neighbours = set.to_input_order(neighbours);
  return f;
}

}  // namespace

OrthmannFields orthmann_fields(const ValidatedPoints& points, const OrthmannOptions& options) {
  return with_dim_and_kernel(points.dim(), options.kernel, options.h, [&](auto d, const auto& w) {
    return compute<decltype(d)::value>(points.coordinates(), w, options);
  });
}

OrthmannFields orthmann_fields(std::span<const double> coordinates, int dim, const OrthmannOptions& options) {
  const ValidatedPoints points = check_points(coordinates, dim, "orthmann");
  validate(options);
  return orthmann_fields(points, options);
}

}  // namespace brink::methods

namespace brink {

std::vector<std::uint8_t> methods::orthmann_boundary(const ValidatedPoints& points,
                                                     const OrthmannOptions& options) {
  const OrthmannFields f = orthmann_fields(points, options);
  std::vector<std::uint8_t> flag(f.area.size());
  for (std::size_t i = 0; i < flag.size(); ++i)
    flag[i] =
        f.area_ratio[i] > options.area_threshold || (options.isolated_is_boundary && f.neighbours[i] == 0);
  return flag;
}

std::vector<std::uint8_t> orthmann_boundary(std::span<const double> coordinates, int dim,
                                            const OrthmannOptions& options) {
  const ValidatedPoints points = check_points(coordinates, dim, "orthmann");
  validate(options);
  return methods::orthmann_boundary(points, options);
}

}  // namespace brink
