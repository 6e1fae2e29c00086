// Benchmark (not a test): on 2D frames, the time of the curve stage beside detection (HPR) and the
// normals, for each implicit field, at 1 thread and at 2. Least of BRINK_BENCH_REPEATS runs (default 5).
// Frames: the bundled Zalesak, vortex and dam-break samples, and any `FILE RHO` pairs given.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "brink/curve.hpp"
#include "brink/detect.hpp"
#include "brink/io.hpp"
#include "brink/normals.hpp"

namespace {

struct Frame {
  std::string name;
  double rho;
  std::vector<double> xy;
};

// Least wall-clock and least CPU seconds (all threads of the process) over the runs: on a shared machine
// the CPU figure is the steadier one.
struct Time {
  double wall = 1e300, cpu = 1e300;
};

template <class F>
Time best_of(int repeats, F&& work) {
  Time best;
  for (int r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    const std::clock_t cpu = std::clock();
    work();
    best.cpu = std::min(best.cpu, static_cast<double>(std::clock() - cpu) / CLOCKS_PER_SEC);
    best.wall =
        std::min(best.wall, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  return best;
}

void bench(const Frame& f, int threads, int repeats) {
  brink::DetectOptions d;
  d.rho = f.rho;
  d.threads = threads;
  brink::DetectResult detected;
  const Time detect = best_of(repeats, [&] { detected = brink::detect_boundary(f.xy, 2, d); });
  std::vector<double> normals;
  const Time normal = best_of(repeats, [&] {
    normals = brink::boundary_normals(f.xy, 2, detected.is_boundary, {.rho = f.rho, .threads = threads});
  });
  fmt::print("{:<28} {:>6} {:>5} {:>2} | {:>6.2f} {:>6.2f} {:>6.2f} |", f.name, f.xy.size() / 2,
             detected.boundary_count, threads, 1e3 * detect.wall, 1e3 * detect.cpu, 1e3 * normal.wall);
  for (brink::CurveField field : {brink::CurveField::apss, brink::CurveField::imls, brink::CurveField::rbf}) {
    brink::CurveOptions o;
    o.rho = f.rho;
    o.field = field;
    o.threads = threads;
    brink::CurveSet set;
    const Time curve =
        best_of(repeats, [&] { set = brink::reconstruct_curves(f.xy, detected.is_boundary, normals, o); });
    fmt::print(" {:>7.2f} {:>7.2f} {:>5.1f}x", 1e3 * curve.wall, 1e3 * curve.cpu, curve.cpu / detect.cpu);
  }
  fmt::print("\n");
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  const char* env = std::getenv("BRINK_BENCH_REPEATS");
  const int repeats = env ? std::max(1, std::atoi(env)) : 5;
  const std::filesystem::path root = BRINK_SOURCE_DIR;
  std::vector<std::pair<std::string, double>> files = {
      {(root / "data/zalesak_turn1.xyz").string(), 0.017061755926470475},
      {(root / "data/sandim_vortex_frame100.dat").string(), 0.022105},
      {(root / "data/dam_break_2d_t0.4.xyz").string(), 0.038973316441317865}};
  for (int a = 1; a + 1 < argc; a += 2) files.emplace_back(argv[a], std::atof(argv[a + 1]));
  fmt::print(
      "2D curves, least of {} runs, milliseconds (wall, cpu); N particles, B boundary, T threads; 'x' = the "
      "curve "
      "stage's CPU time over detect's\n",
      repeats);
  fmt::print("{:<28} {:>6} {:>5} {:>2} | {:>13} {:>6} | {:>22} {:>22} {:>22}\n", "frame", "N", "B", "T",
             "detect", "normal", "apss", "imls", "rbf");
  try {
    for (const auto& [path, rho] : files) {
      brink::io::ReadOptions ro;
      ro.dim = 2;
      const Frame f{std::filesystem::path(path).filename().string(), rho,
                    brink::io::read_particles(path, ro).coordinates};
      for (int threads : {1, 2}) bench(f, threads, repeats);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "curve_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
