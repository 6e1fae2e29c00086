// rho from a file's own smoothing length or particle radius, else from the sampling.
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <vector>

#include "brink/error.hpp"
#include "brink/sampling.hpp"
#include "io/core/attribute_store.hpp"

namespace brink {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

const io::Attribute* find(const io::ParticleData& data, std::initializer_list<const char*> names) {
  if (!data.attributes) return nullptr;
  for (const char* name : names)
    for (const io::Attribute& a : data.attributes->items)
      if (a.components == 1 && lower(a.name) == name) return &a;
  return nullptr;
}

// The median of a one-component attribute; 0 when any value is not positive and finite.
double positive_median(const io::Attribute& a) {
  std::vector<double> v(a.count());
  for (std::size_t i = 0; i < v.size(); ++i) {
    v[i] = a.as_double(i, 0);
    if (!(v[i] > 0) || !std::isfinite(v[i])) return 0;
  }
  if (v.empty()) return 0;
  auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

}  // namespace

std::optional<RhoChoice> rho_from_attributes(const io::ParticleData& data) {
  if (const io::Attribute* h = find(data, {"h", "smoothing_length", "smoothinglength"})) {
    if (const double m = positive_median(*h); m > 0)
      return RhoChoice{m, fmt::format("the file's smoothing length '{}' (median)", h->name)};
  }
  if (const io::Attribute* r = find(data, {"radius", "particle_radius"})) {
    if (const double m = positive_median(*r); m > 0)
      return RhoChoice{2 * m, fmt::format("2 x the file's particle radius '{}' (median)", r->name)};
  }
  return std::nullopt;
}

RhoChoice rho_from_sampling(std::span<const double> coordinates, int dim) {
  return {estimate_rho(coordinates, dim),
          fmt::format("estimated from the sampling (2 x the median distance to the {}th nearest particle)",
                      2 * dim)};
}

RhoChoice choose_rho(const io::ParticleData& data) {
  if (auto from_file = rho_from_attributes(data)) return *from_file;
  return rho_from_sampling(data.coordinates, data.dim);
}

int constant_axis(std::span<const double> coordinates, int dim) {
  const std::size_t n = dim > 0 ? coordinates.size() / static_cast<std::size_t>(dim) : 0;
  if (n < 2) return -1;
  for (int a = 0; a < dim; ++a) {
    bool same = true;
    for (std::size_t i = 1; i < n && same; ++i) same = coordinates[i * dim + a] == coordinates[a];
    if (same) return a;
  }
  return -1;
}

std::string planar_message(int axis, double value, std::string_view remedy) {
  return fmt::format("planar: every particle has {} = {}, and a 3-D run would flag every particle; {}",
                     "xyz"[axis], value, remedy);
}

void refuse_planar(std::span<const double> coordinates, int dim, std::string_view remedy) {
  if (dim != 3) return;
  if (const int axis = constant_axis(coordinates, 3); axis >= 0)
    throw InputError(planar_message(axis, coordinates[static_cast<std::size_t>(axis)], remedy));
}

std::string boundary_fraction_warning(std::size_t boundary, std::size_t total, double rho,
                                      std::string_view rho_auto) {
  if (total < 1000) return {};
  const double fraction = static_cast<double>(boundary) / static_cast<double>(total);
  if (fraction > 0.9)
    return fmt::format(
        "{} of {} particles ({:.1f}%) are boundary: rho = {:g} is probably below the particle spacing (a "
        "particle radius given instead of the smoothing length h? brink's rho is h, about 2 radii; try {})",
        boundary, total, 100 * fraction, rho, rho_auto);
  if (fraction < 0.001)
    return fmt::format(
        "only {} of {} particles ({:.2f}%) are boundary: rho = {:g} is probably far above the particle "
        "spacing (try {})",
        boundary, total, 100 * fraction, rho, rho_auto);
  return {};
}

}  // namespace brink
