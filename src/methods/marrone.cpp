// Marrone et al. 2010 detector: the smallest eigenvalue of the renormalisation matrix, with the
// normal-oriented scan region for the undecided band.

#include <algorithm>
#include <cmath>

#include "brink/methods.hpp"
#include "methods/fields.hpp"
#include "sph/density.hpp"
#include "sph/small_matrix.hpp"
#include "sph/sph_kernels.hpp"
#include "validation/option_ranges.hpp"

namespace brink::methods {
using namespace brink::sph;  // the SPH pieces shared with src/surface (src/sph/)
namespace {

// True when some neighbour lies in the scan region of the particle at the origin with outward unit
// normal n: the cone of half-angle pi/4 about n for |r| < sqrt(2) h, the ball of radius h about h n
// beyond. r = x_j - x_i.
template <int D>
bool in_scan_region(const Vec<D>& r, double r2, const Vec<D>& n, double h) {
  double along = 0.0;
  for (int k = 0; k < D; ++k) along += n[k] * r[k];
  if (r2 < 2.0 * h * h) return along > std::sqrt(0.5 * r2);  // cos(pi/4) |r|
  // |r - h n|^2 = r2 - 2 h (n.r) + h^2 < h^2
  return r2 - 2.0 * h * along < 0.0;
}

template <int D, class Kernel>
MarroneFields compute(std::span<const double> coordinates, const Kernel& w, const MarroneOptions& o) {
  const double h = o.h, scan_radius = 2.0 * o.h;
  const ParticleSet<D> set(coordinates, std::max(w.support(), scan_radius));
  MarroneFields f;
  f.reference_density = rest_density(set, w, o.reference_percentile, o.reference_density, o.threads);
  const double volume = 1.0 / f.reference_density;
  std::vector<double> lambda(set.size()), normal(std::size_t(set.size()) * D, 0.0);
  std::vector<std::uint8_t> flag(set.size());
  parallel_for(set.size(), o.threads, [&](std::uint32_t s) {
    Matrix<D> b_inv{};  // -sum_j grad W_ij (x) (x_i - x_j) V_0, symmetric: upper triangle only
    Vec<D> g{};         // sum_j grad W_ij V_0
    set.for_each_neighbour(s, w.support(), [&](std::uint32_t t, const Vec<D>& r, double r2) {
      if (t == s) return;
      const double gf = w.grad_factor(r2) * volume;
      for (int a = 0; a < D; ++a) {
        g[a] += gf * r[a];
        for (int c = a; c < D; ++c) b_inv[a][c] -= gf * r[a] * r[c];
      }
    });
    const double l = smallest_eigenvalue<D>(b_inv);
    lambda[s] = l;
    if (l <= o.lambda_surface || l > o.lambda_interior) {
      flag[s] = l <= o.lambda_surface;
      return;
    }
    // n = -B g / |B g|; B is well conditioned here since lambda > lambda_surface.
    Vec<D> nu = solve<D>(b_inv, g);
    const double len = std::sqrt(squared_norm<D>(nu));
    if (!(len * h > 1e-9)) {  // no preferred direction: nothing to scan along
      flag[s] = 1;
      return;
    }
    for (int k = 0; k < D; ++k) normal[std::size_t(s) * D + k] = nu[k] = -nu[k] / len;
    bool covered = false;
    set.for_each_neighbour(s, scan_radius, [&](std::uint32_t t, const Vec<D>& r, double r2) {
      if (covered || t == s || r2 == 0.0) return;
      covered = in_scan_region<D>(-1.0 * r, r2, nu, h);
    });
    flag[s] = !covered;
  });
  f.lambda = set.to_input_order(lambda);
  f.normal = set.to_input_order(normal, D);
  f.flag = set.to_input_order(flag);
  return f;
}

}  // namespace

MarroneFields marrone_fields(const ValidatedPoints& points, const MarroneOptions& options) {
  return with_dim_and_kernel(points.dim(), options.kernel, options.h, [&](auto d, const auto& w) {
    return compute<decltype(d)::value>(points.coordinates(), w, options);
  });
}

MarroneFields marrone_fields(std::span<const double> coordinates, int dim, const MarroneOptions& options) {
  const ValidatedPoints points = check_points(coordinates, dim, "marrone");
  validate(options);
  return marrone_fields(points, options);
}

}  // namespace brink::methods

namespace brink {

std::vector<std::uint8_t> methods::marrone_boundary(const ValidatedPoints& points,
                                                    const MarroneOptions& options) {
  return marrone_fields(points, options).flag;
}

std::vector<std::uint8_t> marrone_boundary(std::span<const double> coordinates, int dim,
                                           const MarroneOptions& options) {
  const ValidatedPoints points = check_points(coordinates, dim, "marrone");
  validate(options);
  return methods::marrone_boundary(points, options);
}

}  // namespace brink
