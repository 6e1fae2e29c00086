#include "surface/component_support.hpp"

#include <limits>

#include "spatial/grid.hpp"
#include "spatial/point_copy.hpp"
#include "sph/particles.hpp"

namespace brink::surface {

std::vector<std::size_t> component_support(const SurfaceMesh& mesh,
                                           const std::vector<std::uint32_t>& component, std::size_t count,
                                           const std::vector<double>& points, double radius, int threads) {
  std::vector<std::size_t> support(count, 0);
  if (mesh.triangles.empty() || points.empty()) return support;
  std::vector<std::uint32_t> vertex_component(mesh.vertex_count(), UINT32_MAX);
  for (std::size_t c = 0; c < mesh.triangles.size(); ++c)
    vertex_component[mesh.triangles[c]] = component[c / 3];

  std::vector<Vec<3>> vertices;
  const Vec<3> origin = copy_points<3>(mesh.vertices, threads, vertices);
  SparseGrid<3> grid;
  grid.build(vertices, origin, radius, threads);
  const auto n = static_cast<std::uint32_t>(points.size() / 3);
  std::vector<std::uint32_t> nearest(n, UINT32_MAX);
  // Half the radius first: a ball that wide meets at most two cells a side instead of three, and
  // holds the nearest vertex of most points (a particle lies within a fraction of a cell of the
  // surface). Where it holds one, every vertex as near lies in it and is met in the same slot order,
  // so the first nearest is the one the whole ball gives.
  const double half = radius / 2.0;
  sph::parallel_for(n, threads, [&](std::uint32_t i) {
    const Vec<3> local = {points[3 * i] - origin[0], points[3 * i + 1] - origin[1],
                          points[3 * i + 2] - origin[2]};
    double best = std::numeric_limits<double>::infinity();
    auto nearer = [&](std::uint32_t s, double d2) {
      const std::uint32_t c = vertex_component[grid.input_index(s)];
      if (d2 < best && c != UINT32_MAX) best = d2, nearest[i] = c;
    };
    grid.for_each_within(local, half, nearer);
    if (nearest[i] == UINT32_MAX) grid.for_each_within(local, radius, nearer);
  });
  for (const std::uint32_t c : nearest)
    if (c != UINT32_MAX) ++support[c];
  return support;
}

}  // namespace brink::surface
