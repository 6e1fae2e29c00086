// Surface benchmark (not a test): per particle file, the time of each stage of `brink reconstruct`
// (detect, normals, surface, cleanup) and their ratio to the detection, the mesh's topology, and with
// a reference mesh the distances both ways in units of rho and the enclosed volume against it.
//   surface_bench FILE RHO [--reference OBJ] [--surface poisson|apss|imls|colorfield|none] [--depth N]
//                 [--cell-size C] [--band B] [--kernel H] [--support S] [--threads T] [--repeat R]
//                 [--output MESH]
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "brink/detect.hpp"
#include "brink/io.hpp"
#include "brink/mesh_io.hpp"
#include "brink/surface.hpp"
#include "mesh_distance.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

struct Args {
  std::string file, reference, surface = "poisson", output;
  double rho = 0.0, cell_size = 0.5, support = 3.0, band = 0.0, kernel = 0.0;
  int depth = 0, threads = 0, repeat = 1;
};

Args parse(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(
        stderr,
        "usage: surface_bench FILE RHO [--reference OBJ] [--surface poisson|apss|imls|colorfield|none] "
        "[--depth N] [--cell-size C] [--band B] [--kernel H] [--support S] [--threads T] [--repeat R] "
        "[--output MESH]\n");
    std::exit(2);
  }
  Args a;
  a.file = argv[1];
  a.rho = std::atof(argv[2]);
  for (int i = 3; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--reference")
      a.reference = v;
    else if (k == "--surface")
      a.surface = v;
    else if (k == "--depth")
      a.depth = std::atoi(v.c_str());
    else if (k == "--cell-size")
      a.cell_size = std::atof(v.c_str());
    else if (k == "--band")
      a.band = std::atof(v.c_str());
    else if (k == "--kernel")
      a.kernel = std::atof(v.c_str());
    else if (k == "--support")
      a.support = std::atof(v.c_str());
    else if (k == "--threads")
      a.threads = std::atoi(v.c_str());
    else if (k == "--repeat")
      a.repeat = std::atoi(v.c_str());
    else if (k == "--output")
      a.output = v;
    else {
      std::fprintf(stderr, "unknown option %s\n", k.c_str());
      std::exit(2);
    }
  }
  return a;
}

double cpu_now() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Wall-clock and CPU seconds of a stage, each the median of `repeat` runs: this machine is shared,
// and the median is steadier than one run while not picking the luckiest.
struct Seconds {
  double wall = 0.0, cpu = 0.0;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

template <class F>
auto median_of(int repeat, Seconds& t, F&& f) {
  std::vector<double> wall, cpu;
  auto run = [&] {
    const auto start = Clock::now();
    const double c = cpu_now();
    auto result = f();
    wall.push_back(since(start));
    cpu.push_back(cpu_now() - c);
    return result;
  };
  auto result = run();
  for (int r = 1; r < repeat; ++r) result = run();
  t = {median(wall), median(cpu)};
  return result;
}

}  // namespace

int main(int argc, char** argv) {
  const Args a = parse(argc, argv);
  const brink::io::ParticleData data = brink::io::read_particles(a.file);
  const std::size_t n = data.size();

  brink::DetectOptions detect;
  detect.rho = a.rho;
  detect.threads = a.threads;
  detect.keep_viewpoints = false;
  Seconds t_detect, t_normals, t_surface;
  const brink::DetectResult flags = median_of(
      a.repeat, t_detect, [&] { return brink::detect_boundary(data.coordinates, data.dim, detect); });
  const std::size_t boundary = std::count(flags.is_boundary.begin(), flags.is_boundary.end(), 1);
  const std::vector<double> normals = median_of(a.repeat, t_normals, [&] {
    return brink::boundary_normals(data.coordinates, data.dim, flags.is_boundary,
                                   {.rho = a.rho, .support = a.support, .threads = a.threads});
  });
  if (a.surface == "none") {
    const std::vector<double> wide = brink::boundary_normals(
        data.coordinates, data.dim, flags.is_boundary, {.rho = a.rho, .support = 4.0, .threads = a.threads});
    double mean = 0, worst = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!flags.is_boundary[i]) continue;
      double d = 0;
      for (int k = 0; k < 3; ++k) d += wide[3 * i + k] * normals[3 * i + k];
      const double ang = std::acos(std::min(1.0, d)) * 180 / 3.141592653589793;
      mean += ang / boundary;
      worst = std::max(worst, ang);
    }
    fmt::print("  against support 4: mean {:.3f} deg, max {:.3f} deg\n", mean, worst);
    fmt::print(
        "{}: {} particles, {} boundary, threads {}: detect {:.4f} s (cpu {:.4f}), normals {:.4f} s (cpu "
        "{:.4f}): {:.2f}x detect (cpu {:.2f}x)\n",
        a.file, n, boundary, a.threads, t_detect.wall, t_detect.cpu, t_normals.wall, t_normals.cpu,
        t_normals.wall / t_detect.wall, t_normals.cpu / t_detect.cpu);
    return 0;
  }
  brink::SurfaceStats stats;
  const brink::SurfaceMesh mesh = median_of(a.repeat, t_surface, [&] {
    if (a.surface == "colorfield")
      return brink::colorfield_surface(
          data.coordinates, 3, {.rho = a.rho, .cell_size = a.cell_size, .threads = a.threads}, &stats);
    brink::SurfaceOptions o;
    o.rho = a.rho;
    o.method = brink::SurfaceMethod::poisson;
    if (a.surface == "apss") o.method = brink::SurfaceMethod::apss;
    if (a.surface == "imls") o.method = brink::SurfaceMethod::imls;
    o.band_radius = a.band * a.rho;
    o.kernel_radius = a.kernel * a.rho;
    o.depth = a.depth;
    o.cell_size = a.cell_size;
    o.threads = a.threads;
    return brink::reconstruct_surface(data.coordinates, 3, flags.is_boundary, normals, o, &stats);
  });
  const brink::MeshTopology top = brink::inspect_mesh(mesh);
  const bool poisson = a.surface != "colorfield";
  const double total = poisson ? t_detect.wall + t_normals.wall + t_surface.wall : t_surface.wall;
  const double total_cpu = poisson ? t_detect.cpu + t_normals.cpu + t_surface.cpu : t_surface.cpu;

  fmt::print("{}: {} particles, {} boundary, rho {:.6g}, threads {}, {}{}\n", a.file, n, boundary, a.rho,
             a.threads, a.surface, poisson ? fmt::format(" depth {}", stats.depth) : "");
  fmt::print(
      "  wall: detect {:.3f} s | normals {:.3f} s ({:.2f}x detect) | surface {:.3f} s (reconstruct "
      "{:.3f}, cleanup {:.3f}) | whole {:.3f} s = {:.1f}x detect\n",
      t_detect.wall, t_normals.wall, t_normals.wall / t_detect.wall, t_surface.wall,
      stats.reconstruction_seconds, stats.cleanup_seconds, total, total / t_detect.wall);
  fmt::print(
      "  cpu:  detect {:.3f} s | normals {:.3f} s ({:.2f}x detect) | surface {:.3f} s | whole {:.3f} s = "
      "{:.1f}x detect | {:.2f} us per particle and core\n",
      t_detect.cpu, t_normals.cpu, t_normals.cpu / t_detect.cpu, t_surface.cpu, total_cpu,
      total_cpu / t_detect.cpu, 1e6 * total_cpu / static_cast<double>(n));
  fmt::print(
      "  mesh: {} vertices, {} triangles, closed {}, manifold {}, {} components (removed {}, {} vertex "
      "copies), euler {}, volume {:.6g}, area {:.6g}\n",
      top.vertices, top.triangles, top.closed() ? "yes" : "no", top.manifold() ? "yes" : "no", top.components,
      stats.removed_components, stats.split_vertices, top.euler_characteristic, top.volume, top.area);
  if (stats.field_values > 0)
    fmt::print("  field computed at {} grid vertices; {} particles in one-particle-thick sheets\n",
               stats.field_values, stats.sheet_points);
  if (!a.reference.empty()) {
    const brink::SurfaceMesh ref = brink::test::read_obj(a.reference);
    const brink::MeshTopology rt = brink::inspect_mesh(ref);
    const auto there = brink::test::distances(mesh, ref, 400000),
               back = brink::test::distances(ref, mesh, 400000);
    brink::SurfaceMesh cloud;  // the boundary particles themselves, as vertices
    for (std::size_t i = 0; i < n; ++i)
      if (flags.is_boundary[i])
        cloud.vertices.insert(cloud.vertices.end(), &data.coordinates[3 * i], &data.coordinates[3 * i + 3]);
    const auto particles = brink::test::distances(cloud, ref, cloud.vertex_count());
    fmt::print("  boundary particles to the reference (rho units): mean {:.4f} p95 {:.4f} max {:.3f}\n",
               particles.mean / a.rho, particles.p95 / a.rho, particles.max / a.rho);
    fmt::print(
        "  to reference (rho units): mesh->ref mean {:.4f} p95 {:.4f} max {:.3f} | ref->mesh mean {:.4f} "
        "p95 {:.4f} max {:.3f} | volume {:+.3f}% of the reference's {:.6g}\n",
        there.mean / a.rho, there.p95 / a.rho, there.max / a.rho, back.mean / a.rho, back.p95 / a.rho,
        back.max / a.rho, 100.0 * (top.volume / rt.volume - 1.0), rt.volume);
  }
  if (!a.output.empty()) brink::io::write_mesh(a.output, mesh);
  return 0;
}
