// smooth_mesh(): Taubin lambda/mu smoothing with a per-component volume correction.
#include "brink/mesh_smoothing.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "brink/error.hpp"
#include "surface/mesh_measures.hpp"
#include "surface/union_find.hpp"

namespace brink {
namespace {

// Each vertex's distinct edge neighbours, compressed: neighbours[first[v] .. first[v + 1]).
struct Neighbours {
  std::vector<std::size_t> first;
  std::vector<std::uint32_t> list;
};

Neighbours edge_neighbours(const SurfaceMesh& mesh) {
  const std::size_t n = mesh.vertex_count();
  std::vector<std::vector<std::uint32_t>> around(n);
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = mesh.triangles[3 * t + k], b = mesh.triangles[3 * t + (k + 1) % 3];
      around[a].push_back(b);
      around[b].push_back(a);
    }
  Neighbours out;
  out.first.push_back(0);
  for (auto& a : around) {
    std::sort(a.begin(), a.end());
    a.erase(std::unique(a.begin(), a.end()), a.end());
    out.list.insert(out.list.end(), a.begin(), a.end());
    out.first.push_back(out.list.size());
  }
  return out;
}

// x += factor * (mean of the neighbours - x), all vertices from the same old positions.
void umbrella_step(std::vector<double>& x, const Neighbours& nb, double factor, std::vector<double>& next) {
  next = x;
  for (std::size_t v = 0; v + 1 < nb.first.size(); ++v) {
    const std::size_t count = nb.first[v + 1] - nb.first[v];
    if (count == 0) continue;
    double mean[3] = {};
    for (std::size_t i = nb.first[v]; i < nb.first[v + 1]; ++i)
      for (int k = 0; k < 3; ++k) mean[k] += x[3 * std::size_t(nb.list[i]) + k];
    for (int k = 0; k < 3; ++k)
      next[3 * v + k] += factor * (mean[k] / static_cast<double>(count) - x[3 * v + k]);
  }
  x.swap(next);
}

// Component of each vertex (through its triangles) and of each triangle.
std::vector<std::uint32_t> vertex_components(const SurfaceMesh& mesh, std::size_t& count) {
  surface::UnionFind sets(mesh.vertex_count());
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    sets.join(mesh.triangles[3 * t], mesh.triangles[3 * t + 1]);
    sets.join(mesh.triangles[3 * t], mesh.triangles[3 * t + 2]);
  }
  std::vector<std::uint32_t> label(mesh.vertex_count()), id(mesh.vertex_count(), UINT32_MAX);
  count = 0;
  for (std::uint32_t v = 0; v < mesh.vertex_count(); ++v) {
    const std::uint32_t r = sets.find(v);
    if (id[r] == UINT32_MAX) id[r] = static_cast<std::uint32_t>(count++);
    label[v] = id[r];
  }
  return label;
}

// Signed volume and area of each component, about its first-found vertex for precision.
void measure(const SurfaceMesh& mesh, const std::vector<std::uint32_t>& label, std::size_t count,
             std::vector<double>& volume, std::vector<double>& area) {
  volume.assign(count, 0.0);
  area.assign(count, 0.0);
  std::vector<std::array<double, 3>> origin(count);
  std::vector<std::uint8_t> has(count, 0);
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const std::uint32_t* c = &mesh.triangles[3 * t];
    const std::uint32_t comp = label[c[0]];
    if (!has[comp]) {
      has[comp] = 1;
      origin[comp] = {mesh.vertices[3 * std::size_t(c[0])], mesh.vertices[3 * std::size_t(c[0]) + 1],
                      mesh.vertices[3 * std::size_t(c[0]) + 2]};
    }
    const auto a = surface::corner_position(mesh, c[0], origin[comp]);
    const auto b = surface::corner_position(mesh, c[1], origin[comp]);
    const auto d = surface::corner_position(mesh, c[2], origin[comp]);
    const auto n = brink::cross(b, d);
    volume[comp] += (a[0] * n[0] + a[1] * n[1] + a[2] * n[2]) / 6.0;
    const std::array<double, 3> u = {b[0] - a[0], b[1] - a[1], b[2] - a[2]},
                                w = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
    const auto x = brink::cross(u, w);
    area[comp] += 0.5 * std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
  }
}

}  // namespace

SmoothingStats smooth_mesh(SurfaceMesh& mesh, int iterations) {
  if (iterations < 0 || iterations > 1000)
    throw InputError(fmt::format("smoothing: iterations must be 0 to 1000 (got {})", iterations));
  for (const std::uint32_t v : mesh.triangles)
    if (v >= mesh.vertex_count())
      throw InputError(fmt::format("smoothing: a triangle names vertex {} of {}", v, mesh.vertex_count()));
  SmoothingStats s;
  s.volume_before = s.volume_taubin = s.volume_after = surface::signed_volume(mesh);
  if (iterations == 0 || mesh.triangles.empty()) return s;
  std::size_t components = 0;
  const std::vector<std::uint32_t> label = vertex_components(mesh, components);
  std::vector<double> target, area;
  measure(mesh, label, components, target, area);

  const std::vector<double> original = mesh.vertices;
  const Neighbours nb = edge_neighbours(mesh);
  constexpr double lambda = 0.5, mu = -0.53;
  std::vector<double> scratch;
  for (int i = 0; i < iterations; ++i) {
    umbrella_step(mesh.vertices, nb, lambda, scratch);
    umbrella_step(mesh.vertices, nb, mu, scratch);
  }
  s.volume_taubin = surface::signed_volume(mesh);
  // Newton on each component's volume: moving vertex v by d along its unit normal changes the volume
  // by d |N_v| / 3, N_v the sum of its triangles' area vectors, so dV/dd = sum |N_v| / 3 (a little
  // under the area); three steps reach round-off.
  for (int pass = 0; pass < 3; ++pass) {
    std::vector<double> volume;
    measure(mesh, label, components, volume, area);
    std::vector<double> around(mesh.vertices.size(), 0.0), slope(components, 0.0);
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
      const std::uint32_t* c = &mesh.triangles[3 * t];
      const auto a = surface::corner_position(mesh, c[0], {0.0, 0.0, 0.0});
      const auto b = surface::corner_position(mesh, c[1], a), d = surface::corner_position(mesh, c[2], a);
      const auto x = brink::cross(b, d);
      for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 3; ++j) around[3 * std::size_t(c[k]) + j] += 0.5 * x[j];
    }
    std::vector<double> length(mesh.vertex_count());
    for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
      length[v] = std::hypot(around[3 * v], around[3 * v + 1], around[3 * v + 2]);
      slope[label[v]] += length[v] / 3.0;
    }
    for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
      const std::uint32_t c = label[v];
      if (!(slope[c] > 0.0) || !(length[v] > 0.0)) continue;
      const double offset = (target[c] - volume[c]) / slope[c];
      for (int k = 0; k < 3; ++k) mesh.vertices[3 * v + k] += offset * around[3 * v + k] / length[v];
    }
  }
  s.volume_after = surface::signed_volume(mesh);
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v)
    s.largest_move = std::max(s.largest_move, std::hypot(mesh.vertices[3 * v] - original[3 * v],
                                                         mesh.vertices[3 * v + 1] - original[3 * v + 1],
                                                         mesh.vertices[3 * v + 2] - original[3 * v + 2]));
  mesh.normals.clear();
  return s;
}

}  // namespace brink
