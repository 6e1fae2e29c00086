// What the per-vertex passes add to a reconstruction: vertex normals, particle attributes
// interpolated onto the vertices (a 3-component float32 and a scalar, synthetic) and Taubin smoothing
// with the volume correction, each against the reconstruction itself, on one frame.
//
//   vertex_data_bench FILE RHO [--threads T] [--repeat R] [--smooth N]
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <random>
#include <string>
#include <vector>

#include "brink/brink.hpp"

namespace {

double cpu_now() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Seconds {
  double wall = 0.0, cpu = 0.0;
};

// The median of `repeat` runs of f (the machine is shared: steadier than one, not the luckiest).
template <class F>
Seconds median_of(int repeat, F&& f) {
  std::vector<double> wall, cpu;
  for (int r = 0; r < repeat; ++r) {
    const auto start = std::chrono::steady_clock::now();
    const double c = cpu_now();
    f();
    wall.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    cpu.push_back(cpu_now() - c);
  }
  std::sort(wall.begin(), wall.end());
  std::sort(cpu.begin(), cpu.end());
  return {wall[wall.size() / 2], cpu[cpu.size() / 2]};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: vertex_data_bench FILE RHO [--threads T] [--repeat R] [--smooth N]\n");
    return 1;
  }
  const double rho = std::atof(argv[2]);
  int threads = 1, repeat = 5, smooth = 10;
  for (int i = 3; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    const int v = std::atoi(argv[i + 1]);
    if (k == "--threads")
      threads = v;
    else if (k == "--repeat")
      repeat = std::max(1, v);
    else if (k == "--smooth")
      smooth = v;
  }
  const brink::io::ParticleData data = brink::io::read_particles(argv[1]);
  const std::vector<std::uint8_t> flags =
      brink::detect_boundary(data.coordinates, data.dim, {.rho = rho, .threads = threads}).is_boundary;
  const std::vector<double> normals =
      brink::boundary_normals(data.coordinates, data.dim, flags, {.rho = rho, .threads = threads});
  brink::SurfaceOptions plain{.rho = rho, .threads = threads}, with_normals = plain;
  with_normals.vertex_normals = true;
  brink::SurfaceMesh mesh;
  const Seconds surface = median_of(
      repeat, [&] { mesh = brink::reconstruct_surface(data.coordinates, 3, flags, normals, plain); });
  brink::SurfaceStats stats;
  const Seconds surface_normals = median_of(
      repeat, [&] { brink::reconstruct_surface(data.coordinates, 3, flags, normals, with_normals, &stats); });

  std::mt19937 rng(1);
  std::normal_distribution<double> g;
  std::vector<double> velocity(3 * data.size()), pressure(data.size());
  for (double& v : velocity) v = static_cast<float>(g(rng));
  for (double& p : pressure) p = g(rng);
  const brink::ParticleAttribute attributes[] = {{"velocity", 3, true, velocity},
                                                 {"pressure", 1, false, pressure}};
  const Seconds interpolate = median_of(repeat, [&] {
    brink::SurfaceMesh m = mesh;
    brink::interpolate_attributes(m, data.coordinates, 3, attributes, {.rho = rho, .threads = threads});
  });
  brink::SmoothingStats smoothing;
  const Seconds smoothed = median_of(repeat, [&] {
    brink::SurfaceMesh m = mesh;
    smoothing = brink::smooth_mesh(m, smooth);
  });

  fmt::print("{}: {} particles, {} vertices, {} triangles, threads {}, median of {}\n", argv[1], data.size(),
             mesh.vertex_count(), mesh.triangle_count(), threads, repeat);
  fmt::print("  reconstruct (apss, after detect and normals): {:.3f} s wall, {:.3f} s cpu\n", surface.wall,
             surface.cpu);
  fmt::print(
      "  + vertex normals: {:.3f} s wall, {:.3f} s cpu (+{:.0f}%; {} of the vertices from the triangles)\n",
      surface_normals.wall, surface_normals.cpu, 100.0 * (surface_normals.cpu / surface.cpu - 1.0),
      stats.face_normal_vertices);
  fmt::print(
      "  interpolate velocity (3, float32) + pressure: {:.3f} s wall, {:.3f} s cpu ({:.2f} us per vertex)\n",
      interpolate.wall, interpolate.cpu, 1e6 * interpolate.cpu / static_cast<double>(mesh.vertex_count()));
  fmt::print("  smooth x{}: {:.3f} s wall, {:.3f} s cpu; volume {:+.2e} by Taubin, {:+.1e} corrected\n",
             smooth, smoothed.wall, smoothed.cpu,
             (smoothing.volume_taubin - smoothing.volume_before) / smoothing.volume_before,
             (smoothing.volume_after - smoothing.volume_before) / smoothing.volume_before);
  return 0;
}
