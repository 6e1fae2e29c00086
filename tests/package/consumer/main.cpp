// A brink user's program: reads a particle file, finds its boundary with HPR, computes the exact
// rho-boundary, scores one against the other, and runs both again through the method registry.
// Exits 0 only when the results make sense.
// Usage: consumer FILE RHO
#include <brink/brink.hpp>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

bool check(bool ok, const char* what) {
  if (!ok) std::fprintf(stderr, "consumer: failed: %s\n", what);
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: consumer FILE RHO\n");
    return 2;
  }
  try {
    const brink::io::ParticleData data = brink::io::read_particles(argv[1]);
    const double rho = std::strtod(argv[2], nullptr);
    brink::DetectOptions options;
    options.rho = rho;
    const brink::DetectResult hpr = brink::detect_boundary(data.coordinates, data.dim, options);
    brink::Detector detector(options);
    const brink::DetectResult& again = detector.detect(data.coordinates, data.dim);
    const std::vector<std::uint8_t> truth = brink::exact_boundary(data.coordinates, data.dim, {.rho = rho});
    const brink::ClassificationCounts scores = brink::classify(hpr.is_boundary, truth);
    const brink::MethodResult registry_hpr =
        brink::find_boundary(data.coordinates, data.dim, brink::default_options(brink::Method::hpr, rho));
    const brink::MethodResult registry_exact =
        brink::find_boundary(data.coordinates, data.dim, brink::default_options(brink::Method::exact, rho));

    const std::size_t n = data.size();
    const std::size_t exact_count = scores.tp + scores.fn;
    std::printf("%zu particles, HPR %zu boundary, exact %zu boundary, MC %.4f\n", n, hpr.boundary_count,
                exact_count, scores.mc());
    bool ok = check(n > 0 && hpr.is_boundary.size() == n && truth.size() == n, "one label per particle");
    ok &= check(again.is_boundary == hpr.is_boundary, "Detector and detect_boundary agree");
    ok &= check(registry_hpr.is_boundary == hpr.is_boundary && registry_exact.is_boundary == truth,
                "find_boundary and the per-method functions agree");
    ok &= check(hpr.boundary_count > 0 && hpr.boundary_count < n, "HPR flags some but not all particles");
    ok &= check(exact_count > 0 && exact_count < n, "the exact boundary is neither empty nor everything");
    // On a well-sampled set HPR is close to the exact answer (the bundled bunny: MC 0.998).
    ok &= check(scores.mc() > 0.95, "HPR matches the exact rho-boundary (MC > 0.95)");
    // brink's exceptions cross the shared library's boundary as their own types.
    bool refused = false;
    try {
      brink::io::read_particles(std::string(argv[1]) + ".missing");
    } catch (const brink::InputError&) {
      refused = true;
    }
    ok &= check(refused, "a missing file throws brink::InputError");
    return ok ? 0 : 1;
  } catch (const brink::Error& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 1;
  }
}
