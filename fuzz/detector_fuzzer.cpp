// The detectors: a small point set and options from the fuzz input through brink::find_boundary for
// Method::hpr and Method::exact. Either an InputError (options out of range, say) or one label per
// particle, the same for 1 and 2 threads.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "brink/error.hpp"
#include "brink/method.hpp"

namespace {

struct Bytes {
  const std::uint8_t* data;
  std::size_t size;
  std::size_t at = 0;
  std::uint8_t byte() { return at < size ? data[at++] : 0; }
  double real() {
    double v = 0;
    for (std::size_t i = 0; i < sizeof v; ++i) reinterpret_cast<std::uint8_t*>(&v)[i] = byte();
    return v;
  }
};

// Mostly lattice-like or clustered values (where ties and degeneracies live), sometimes raw doubles.
double coordinate(Bytes& in, std::uint8_t mode) {
  switch (mode % 4) {
    case 0:
      return static_cast<double>(in.byte() % 16) * 0.5;
    case 1:
      return static_cast<double>(static_cast<std::int8_t>(in.byte())) / 37.0;
    case 2:
      return std::ldexp(static_cast<double>(in.byte()), static_cast<int>(in.byte() % 64) - 32);
    default:
      return in.real();
  }
}

double rho_from(Bytes& in) {
  const std::uint8_t r = in.byte();
  if (r < 8) return in.real();  // anything, validation's business
  return std::ldexp(1.0 + (r % 32) / 32.0, static_cast<int>(r >> 5) - 3);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* input, std::size_t size) {
  Bytes in{input, size};
  const std::uint8_t head = in.byte();
  const int dim = 2 + (head & 1);
  const brink::Method method = (head & 2) ? brink::Method::exact : brink::Method::hpr;
  const std::size_t n = in.byte() % 48;
  const std::uint8_t mode = in.byte();
  std::vector<double> coordinates(n * dim);
  for (double& c : coordinates) c = coordinate(in, mode);
  const double rho = rho_from(in);

  brink::MethodOptions options = brink::default_options(method, rho, 1);
  if (method == brink::Method::hpr) {
    auto& hpr = std::get<brink::DetectOptions>(options);
    const std::uint8_t o = in.byte();
    if (o & 1) hpr.gamma = 1.0 + (in.byte() + 1) / 64.0;
    if (o & 2) hpr.flip = brink::FlipKind::spherical;
    if (o & 4) hpr.spherical_radius = 1.0 + (in.byte() + 1) / 8.0;
    if (o & 8) hpr.visibility_radius = (in.byte() + 1) / 16.0;
    if (o & 16) hpr.cavity_clearance = (in.byte() % 100 + 1) / 100.0;
    hpr.cavity_viewpoints = !(o & 32);
    if (o & 64) hpr.gamma = in.real();  // out of range now and then
  } else {
    auto& exact = std::get<brink::ExactOptions>(options);
    if (in.byte() & 1) exact.tie_tolerance = in.byte() / 512.0;
  }

  brink::MethodResult one;
  try {
    one = brink::find_boundary(coordinates, dim, options);
  } catch (const brink::InputError&) {
    return 0;
  }
  if (one.is_boundary.size() != n || one.particle_count != n) std::abort();
  std::size_t count = 0;
  for (std::uint8_t b : one.is_boundary) {
    if (b > 1) std::abort();
    count += b;
  }
  if (count != one.boundary_count) std::abort();

  std::visit([](auto& o) { o.threads = 2; }, options);
  const brink::MethodResult two = brink::find_boundary(coordinates, dim, options);
  if (two.is_boundary != one.is_boundary) {
    std::fprintf(stderr, "labels differ between 1 and 2 threads\n");
    std::abort();
  }
  return 0;
}
