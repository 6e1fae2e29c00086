#include "surface/handle_sources.hpp"

#include <cmath>
#include <functional>
#include <queue>
#include <utility>

#include "spatial/vec.hpp"

namespace brink::surface {

namespace {

// Whether two of v's triangles' normals are more than acos(spread) apart.
bool bent(const EditMesh& mesh, std::uint32_t v, double spread, std::vector<std::uint32_t>& around,
          std::vector<Vec<3>>& normals) {
  mesh.triangles_of(v, around);
  normals.clear();
  for (const std::uint32_t t : around) {
    const std::uint32_t* x = mesh.triangle(t);
    const Vec<3> a = mesh.position(x[0]);
    const Vec<3> m = cross(mesh.position(x[1]) - a, mesh.position(x[2]) - a);
    const double length = std::sqrt(dot(m, m));
    if (length > 0.0) normals.push_back((1.0 / length) * m);
  }
  for (std::size_t i = 0; i < normals.size(); ++i)
    for (std::size_t j = i + 1; j < normals.size(); ++j)
      if (dot(normals[i], normals[j]) < spread) return true;
  return false;
}

}  // namespace

std::vector<std::uint8_t> near_bends(const EditMesh& mesh, double perimeter, double bend) {
  const std::size_t n = mesh.vertex_count();
  const double spread = std::cos(bend), reach = perimeter / (2.0 * M_PI);
  std::vector<double> dist(n, INFINITY);
  using Entry = std::pair<double, std::uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> front;
  std::vector<std::uint32_t> around, ring;
  std::vector<Vec<3>> normals;
  for (std::uint32_t v = 0; v < n; ++v)
    if (bent(mesh, v, spread, around, normals)) dist[v] = 0.0, front.push({0.0, v});
  // Along the edges out to `reach` from the bent vertices (Dijkstra from all of them at once).
  while (!front.empty()) {
    const auto [d, v] = front.top();
    front.pop();
    if (d > dist[v]) continue;
    mesh.triangles_of(v, around);
    mesh.neighbours(v, around, ring);
    for (const std::uint32_t u : ring) {
      const Vec<3> e = mesh.position(u) - mesh.position(v);
      const double du = d + std::sqrt(dot(e, e));
      if (du <= reach && du < dist[u]) dist[u] = du, front.push({du, u});
    }
  }
  std::vector<std::uint8_t> near(n, 0);
  for (std::size_t v = 0; v < n; ++v) near[v] = dist[v] <= reach;
  return near;
}

}  // namespace brink::surface
