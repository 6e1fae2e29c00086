// Sliver removal benchmark (not a test): the default band surface of a particle file up to marching
// tetrahedra's own mesh, then the sliver removal alone on copies of it at each thread count: its
// seconds (median of --repeat), what it did, and whether the mesh is the same for every count.
// --block 0 gives the removal as it was before it ran in blocks (all one after another).
//   sliver_bench FILE RHO [--threads 1,2,4] [--repeat R] [--block CELLS]
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "brink/detect.hpp"
#include "brink/io.hpp"
#include "brink/points.hpp"
#include "brink/surface.hpp"
#include "surface/marching_tetrahedra.hpp"
#include "surface/reconstruct_with.hpp"
#include "surface/sliver_removal.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    fmt::print(stderr, "usage: sliver_bench FILE RHO [--threads 1,2,4] [--repeat R] [--block CELLS]\n");
    return 2;
  }
  const std::string file = argv[1];
  const double rho = std::atof(argv[2]);
  std::vector<int> threads = {1, 2};
  int repeat = 3;
  double block = brink::surface::kContourBlock;
  for (int i = 3; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--threads") {
      threads.clear();
      std::stringstream list(v);
      for (std::string t; std::getline(list, t, ',');) threads.push_back(std::atoi(t.c_str()));
    } else if (k == "--block") {
      block = std::atof(v.c_str());
    } else if (k == "--repeat") {
      repeat = std::max(1, std::atoi(v.c_str()));
    } else {
      fmt::print(stderr, "unknown option {}\n", k);
      return 2;
    }
  }
  const brink::io::ParticleData data = brink::io::read_particles(file);
  brink::DetectOptions detect;
  detect.rho = rho;
  detect.keep_viewpoints = false;
  const brink::DetectResult flags = brink::detect_boundary(data.coordinates, data.dim, detect);
  const std::vector<double> normals =
      brink::boundary_normals(data.coordinates, data.dim, flags.is_boundary, {.rho = rho});
  // The default surface, keeping marching tetrahedra's mesh before the removal.
  brink::SurfaceMesh raw;
  double cell = 0.0;
  const brink::surface::ImplicitContour keep_raw =
      [&](const auto& points, const auto& point_normals, const auto& sheets, const auto& droplets,
          const auto& particles, const auto& settings, std::size_t* evaluated) {
        const brink::surface::BlockField field = brink::surface::band_field(
            points, point_normals, sheets, droplets, particles, settings,
            brink::surface::band_blocks(points, sheets, droplets, settings), evaluated);
        raw = brink::surface::contour_unrefined(field, 0.0, settings.threads);
        cell = field.spacing();
        return raw;
      };
  brink::SurfaceOptions options;
  options.rho = rho;
  options.method = brink::SurfaceMethod::apss;
  brink::surface::reconstruct_surface_with(brink::check_points(data.coordinates, 3, "surface"),
                                           flags.is_boundary, normals, options, nullptr, keep_raw);
  fmt::print("{}: {} particles, marching tetrahedra's mesh {} triangles, cell {:.6g}, blocks of {} cells\n",
             file, data.size(), raw.triangle_count(), cell, block);
  brink::SurfaceMesh first;
  for (const int t : threads) {
    std::vector<double> seconds;
    brink::SurfaceMesh mesh;
    brink::surface::SliverStats stats;
    for (int r = 0; r < repeat; ++r) {
      mesh = raw;
      const auto start = Clock::now();
      namespace s = brink::surface;
      stats = s::remove_slivers(mesh, {.short_edge = s::kContourShortEdge * cell,
                                       .needle_edge = s::kContourNeedleEdge * cell,
                                       .max_offset = s::kContourMaxOffset * cell,
                                       .tunnel_perimeter = s::kContourTunnelPerimeter * cell,
                                       .block = block * cell,
                                       .threads = t});
      seconds.push_back(std::chrono::duration<double>(Clock::now() - start).count());
    }
    if (first.triangles.empty()) first = mesh;
    const bool same = mesh.triangles == first.triangles && mesh.vertices == first.vertices;
    fmt::print(
        "  threads {}: {:.3f} s (median of {}; best {:.3f} s), {:.2f} us per triangle, {} triangles left, "
        "same "
        "mesh as threads {}: {}\n",
        t, median(seconds), repeat, *std::min_element(seconds.begin(), seconds.end()),
        1e6 * median(seconds) / static_cast<double>(raw.triangle_count()), mesh.triangle_count(),
        threads.front(), same ? "yes" : "NO");
    fmt::print("    {} collapsed, {} flipped, {} cycles cut; {} candidates left to the sequential pass\n",
               stats.collapsed, stats.flipped, stats.cut, stats.deferred);
  }
  return 0;
}
