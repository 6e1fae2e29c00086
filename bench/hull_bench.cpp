// Times the 3D hull-corner routine on the point sets the visibility test really hands it: the flipped
// 4 rho neighbourhoods of every viewpoint of a frame. Prints microseconds per set for brink's own
// routine and for CGAL's extreme_points_3 (the reference), and checks that they agree.
// Usage: hull_bench FILE RHO [repeats]
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <vector>

#include "brink/detect.hpp"
#include "brink/io.hpp"
#include "hpr/flip.hpp"
#include "hull/hull_corners.hpp"
#include "spatial/grid.hpp"

namespace {
using namespace brink;  // the Vec operators

using brink::Vec;
using Sets = std::vector<std::vector<Vec<3>>>;

Sets flipped_neighbourhoods(const std::vector<double>& coordinates, double rho) {
  brink::DetectOptions options;
  options.rho = rho;
  options.keep_viewpoints = true;
  const auto result = brink::detect_boundary(coordinates, 3, options);
  std::vector<Vec<3>> points(coordinates.size() / 3);
  for (std::size_t i = 0; i < points.size(); ++i)
    points[i] = {coordinates[3 * i], coordinates[3 * i + 1], coordinates[3 * i + 2]};
  brink::SparseGrid<3> grid;
  grid.build(points, Vec<3>{}, 2.0 * rho);
  const double radius = options.visibility_radius * rho;
  Sets sets;
  for (const auto& viewpoint : result.viewpoints) {
    const Vec<3> view = viewpoint.position;
    std::vector<Vec<3>> images;
    grid.for_each_within(view, radius, [&](std::uint32_t s, double) {
      images.push_back(brink::flip<3>((1.0 / radius) * (grid.local_point(s) - view), options));
    });
    if (images.size() < 4) continue;
    images.push_back(Vec<3>{});
    sets.push_back(std::move(images));
  }
  return sets;
}

template <class Hull>
double best_seconds(const Sets& sets, int repeats, Hull&& hull, std::size_t& corners) {
  double best = 1e300;
  std::vector<std::uint32_t> out;
  for (int r = 0; r < repeats; ++r) {
    corners = 0;
    const auto start = std::chrono::steady_clock::now();
    for (const auto& s : sets) {
      out.clear();
      hull(s, out);
      corners += out.size();
    }
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    fmt::print(stderr, "usage: hull_bench FILE RHO [repeats]\n");
    return 2;
  }
  const auto particles = brink::io::read_particles(argv[1]);
  if (particles.dim != 3) {
    fmt::print(stderr, "{}: hull_bench needs a 3D frame\n", argv[1]);
    return 2;
  }
  const int repeats = argc > 3 ? std::max(1, std::atoi(argv[3])) : 5;
  const Sets sets = flipped_neighbourhoods(particles.coordinates, std::stod(argv[2]));
  std::size_t points = 0;
  for (const auto& s : sets) points += s.size();
  std::size_t ours = 0, reference = 0;
  const double t_ours = best_seconds(
      sets, repeats, [](const auto& s, auto& out) { brink::hull_corners(s, out); }, ours);
  const double t_ref = best_seconds(
      sets, std::max(1, repeats / 2), [](const auto& s, auto& out) { brink::reference_hull_corners(s, out); },
      reference);
  fmt::print("{} sets, {:.1f} points and {:.1f} corners per set\n", sets.size(), double(points) / sets.size(),
             double(ours) / sets.size());
  fmt::print("brink hull  {:8.2f} us/set\nCGAL        {:8.2f} us/set ({:.2f}x)\n", 1e6 * t_ours / sets.size(),
             1e6 * t_ref / sets.size(), t_ref / t_ours);
  if (ours != reference) {
    fmt::print(stderr, "corner counts differ: {} against CGAL's {}\n", ours, reference);
    return 1;
  }
  return 0;
}
