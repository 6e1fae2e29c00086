// Benchmark driver (not a test): per frame, the stage timings of the HPR detector with 1 thread and with
// all threads, beside one SPH density summation (the yardstick, h = rho) and the ratio. Frames: a synthetic
// 100K-particle 3D volume, the bundled samples, and any `FILE RHO` pairs given on the command line.
#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "brink/detect.hpp"
#include "brink/exact.hpp"
#include "brink/io.hpp"
#include "density_yardstick.hpp"

namespace {

struct Frame {
  std::string name;
  int dim;
  double rho;
  std::vector<double> coordinates;
};

// Jittered cubic lattice filling a ball, spacing 1, rho = 1: ~100K particles for radius 29.
Frame lattice_ball(int radius) {
  Frame f{fmt::format("jittered ball r={}", radius), 3, 1.0, {}};
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> jitter(-0.15, 0.15);
  for (int i = -radius; i <= radius; ++i)
    for (int j = -radius; j <= radius; ++j)
      for (int k = -radius; k <= radius; ++k)
        if (i * i + j * j + k * k <= radius * radius)
          for (int axis : {i, j, k}) f.coordinates.push_back(axis + jitter(rng));
  return f;
}

Frame from_file(const std::string& path, double rho) {
  const auto data = brink::io::read_particles(path);
  return {std::filesystem::path(path).filename().string(), data.dim, rho, data.coordinates};
}

double seconds_of_exact(const Frame& f, int threads, int repeats) {
  double best = 1e300;
  brink::ExactOptions options;
  options.rho = f.rho;
  options.threads = threads;
  for (int r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    const auto flags = brink::exact_boundary(f.coordinates, f.dim, options);
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    if (flags.size() * f.dim != f.coordinates.size()) std::abort();
  }
  return best;
}

double seconds_of_density(const Frame& f, int threads, int repeats) {
  double best = 1e300;
  for (int r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    const auto rho = brink::bench::sph_density(f.coordinates, f.dim, f.rho, threads);
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    if (rho.empty() && !f.coordinates.empty()) std::abort();
  }
  return best;
}

// Best of `repeats` runs, so a busy machine disturbs the figure less.
brink::DetectResult best_of(const Frame& f, int threads, int repeats) {
  brink::DetectOptions options;
  options.rho = f.rho;
  options.threads = threads;
  brink::Detector detector(options);
  brink::DetectResult best = detector.detect(f.coordinates, f.dim);
  for (int r = 1; r < repeats; ++r) {
    const brink::DetectResult& next = detector.detect(f.coordinates, f.dim);
    if (next.seconds.total < best.seconds.total) best = next;
  }
  return best;
}

}  // namespace

int env_int(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::max(1, std::atoi(v)) : fallback;
}

int main(int argc, char** argv) {
  // BRINK_BENCH_REPEATS: runs per figure (best taken), default 3. BRINK_BENCH_FILES_ONLY=1: only the
  // frames named on the command line.
  const int repeats = env_int("BRINK_BENCH_REPEATS", 3);
  const bool files_only = env_int("BRINK_BENCH_FILES_ONLY", 0) == 1;
  std::vector<Frame> frames;
  const std::string source = BRINK_SOURCE_DIR;
  if (!files_only) {
    frames.push_back(lattice_ball(29));
    for (const auto& [file, rho] : {std::pair{"data/sandim_vortex_frame100.dat", 0.022105},
                                    std::pair{"data/dam_break_2d_t0.4.xyz", 0.038973316441317865},
                                    std::pair{"data/bunny_volume_14k.ply", 0.30269443325815193}}) {
      const std::string path = source + "/" + file;
      if (std::filesystem::exists(path)) frames.push_back(from_file(path, rho));
    }
  }
  for (int a = 1; a + 1 < argc; a += 2) frames.push_back(from_file(argv[a], std::stod(argv[a + 1])));

  const int all = omp_get_max_threads();
  fmt::print(
      "{:<28} {:>3} {:>9} {:>7} {:>6} {:>10} {:>9} {:>8} {:>8} {:>8} {:>8} {:>8} {:>8} {:>7} {:>8} {:>7}\n",
      "frame", "thr", "particles", "views", "cavity", "hull in", "boundary", "grid s", "views s", "visib s",
      "total s", "speedup", "dens s", "ratio", "exact s", "ex/hpr");
  for (const auto& f : frames) {
    double single = 0.0;
    for (int threads : {1, all}) {
      const auto r = best_of(f, threads, repeats);
      const double density = seconds_of_density(f, threads, repeats);
      const double exact = seconds_of_exact(f, threads, repeats);
      if (threads == 1) single = r.seconds.total;
      fmt::print(
          "{:<28} {:>3} {:>9} {:>7} {:>6} {:>10} {:>9} {:>8.4f} {:>8.4f} {:>8.4f} {:>8.4f} {:>7.2f}x "
          "{:>8.4f} {:>6.2f}x {:>8.4f} {:>6.2f}x\n",
          f.name, threads, r.particle_count, r.viewpoint_count(), r.cavity_viewpoint_count,
          r.hull_input_count, r.boundary_count, r.seconds.grid, r.seconds.viewpoints, r.seconds.visibility,
          r.seconds.total, single / r.seconds.total, density, r.seconds.total / density, exact,
          exact / r.seconds.total);
      std::fflush(stdout);  // a row at a time: the large frames take minutes
      if (all == 1) break;
    }
  }
  return 0;
}
