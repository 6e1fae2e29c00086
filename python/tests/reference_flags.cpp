// The C++ library called directly, without the registry, the CLI or Python: prints one 0/1 per
// particle of FILE (one line) for the Python tests to compare with the module's flags.
// Usage: brink_python_reference FILE RHO hpr|exact [THREADS]
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "brink/detect.hpp"
#include "brink/exact.hpp"
#include "brink/io.hpp"

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s FILE RHO hpr|exact [THREADS]\n", argv[0]);
    return 2;
  }
  try {
    const brink::io::ParticleData data = brink::io::read_particles(argv[1]);
    const double rho = std::strtod(argv[2], nullptr);
    const std::string method = argv[3];
    const int threads = argc > 4 ? std::atoi(argv[4]) : 0;
    std::vector<std::uint8_t> flags;
    if (method == "hpr") {
      brink::DetectOptions options;
      options.rho = rho;
      options.threads = threads;
      flags = brink::detect_boundary(data.coordinates, data.dim, options).is_boundary;
    } else if (method == "exact") {
      brink::ExactOptions options;
      options.rho = rho;
      options.threads = threads;
      flags = brink::exact_boundary(data.coordinates, data.dim, options);
    } else {
      std::fprintf(stderr, "unknown method %s\n", method.c_str());
      return 2;
    }
    std::string line;
    for (const auto flag : flags) line += flag ? '1' : '0';
    std::puts(line.c_str());
  } catch (const std::exception& error) {
    std::fprintf(stderr, "error: %s\n", error.what());
    return 1;
  }
  return 0;
}
