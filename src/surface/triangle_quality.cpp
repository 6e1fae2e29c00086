#include "surface/triangle_quality.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "surface/edges.hpp"
#include "surface/mesh_measures.hpp"

namespace brink::surface {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

void measure_triangles(const SurfaceMesh& mesh, MeshTopology& top) {
  constexpr double kNearDegenerate = 1.0;  // degrees
  std::vector<double> lengths;
  lengths.reserve(mesh.triangles.size());
  double least = 180.0;
  for (std::uint32_t t = 0; t < mesh.triangle_count(); ++t) {
    if (degenerate(mesh, t)) continue;
    std::array<std::array<double, 3>, 3> p;
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < 3; ++i) p[k][i] = mesh.vertices[3 * std::size_t(mesh.triangles[3 * t + k]) + i];
    if (CGAL::collinear(Kernel::Point_3(p[0][0], p[0][1], p[0][2]),
                        Kernel::Point_3(p[1][0], p[1][1], p[1][2]),
                        Kernel::Point_3(p[2][0], p[2][1], p[2][2])))
      ++top.zero_area_triangles;
    std::array<std::array<double, 3>, 3> e;  // e[k]: from corner k to the next
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < 3; ++i) e[k][i] = p[(k + 1) % 3][i] - p[k][i];
    const auto n = cross(e[0], e[1]);
    const double area2 = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    double smallest = 180.0;
    for (int k = 0; k < 3; ++k) {
      const auto& out = e[k];
      const auto& in = e[(k + 2) % 3];
      const double d = out[0] * in[0] + out[1] * in[1] + out[2] * in[2];
      smallest = std::min(smallest, std::atan2(area2, -d) * 180.0 / M_PI);
      lengths.push_back(std::sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2]));
    }
    least = std::min(least, smallest);
    top.near_degenerate_triangles += smallest < kNearDegenerate;
  }
  if (lengths.empty()) return;
  top.min_angle_degrees = least;
  const double shortest = *std::min_element(lengths.begin(), lengths.end());
  auto middle = lengths.begin() + static_cast<std::ptrdiff_t>(lengths.size() / 2);
  std::nth_element(lengths.begin(), middle, lengths.end());
  top.shortest_edge_ratio = *middle > 0.0 ? shortest / *middle : 0.0;
}

}  // namespace brink::surface
