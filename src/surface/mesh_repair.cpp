#include "surface/mesh_repair.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "surface/edges.hpp"
#include "surface/mesh_measures.hpp"
#include "surface/union_find.hpp"

namespace brink::surface {
namespace {

// The corner of vertex v in the triangle of half-edge e (which starts or ends at v).
std::uint32_t corner_of(const SurfaceMesh& mesh, const HalfEdge& e, std::uint32_t v) {
  return mesh.triangles[e.corner] == v ? e.corner : next_corner(e.corner);
}

std::array<double, 3> position(const SurfaceMesh& mesh, std::uint32_t v) {
  const double* p = &mesh.vertices[3 * std::size_t(v)];
  return {p[0], p[1], p[2]};
}

// Pairs the half-edges of one edge on more than two triangles; calls pair(a, b) for each pair.
template <class Pair>
void pair_around_edge(const SurfaceMesh& mesh, const HalfEdge* h, std::uint32_t n, Pair&& pair) {
  const auto lo = position(mesh, h[0].lo), hi = position(mesh, h[0].hi);
  const std::array<double, 3> axis = {hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]};
  // Two directions across the axis: u along the axis' smallest component crossed out, w = axis x u.
  int m = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(axis[k]) < std::abs(axis[m])) m = k;
  std::array<double, 3> e{};
  e[m] = 1.0;
  const auto u = cross(axis, e), w = cross(axis, u);
  struct Wing {
    double angle;
    bool up;  // runs lo -> hi
    std::uint32_t index;
  };
  std::vector<Wing> wings;
  for (std::uint32_t i = 0; i < n; ++i) {
    const auto c = position(mesh, mesh.triangles[prev_corner(h[i].corner)]);
    const std::array<double, 3> d = {c[0] - lo[0], c[1] - lo[1], c[2] - lo[2]};
    const double x = d[0] * u[0] + d[1] * u[1] + d[2] * u[2], y = d[0] * w[0] + d[1] * w[1] + d[2] * w[2];
    wings.push_back({std::atan2(y, x), runs_up(mesh, h[i]), i});
  }
  // Wings at one angle (coincident sheets, as Screened Poisson leaves where a thin sheet's two sides
  // meet on one octree face): the one running lo -> hi first, so that the zero-width wedge between
  // them counts as outside and each sheet keeps its own side.
  std::sort(wings.begin(), wings.end(), [](const Wing& a, const Wing& b) {
    if (a.angle != b.angle) return a.angle < b.angle;
    return a.up != b.up ? a.up : a.index < b.index;
  });
  // A triangle running lo -> hi faces towards larger angles about the axis lo -> hi, so the solid lies
  // just below it: pair it with the wing below, which should run the other way. Try both alignments
  // of the alternation; an edge that does not alternate is paired in sorted order.
  for (std::uint32_t start = 0; start < 2; ++start) {
    bool alternates = n % 2 == 0;
    for (std::uint32_t i = 0; alternates && i < n; i += 2)
      alternates = !wings[(start + i) % n].up && wings[(start + i + 1) % n].up;
    if (!alternates) continue;
    for (std::uint32_t i = 0; i < n; i += 2)
      pair(wings[(start + i) % n].index, wings[(start + i + 1) % n].index);
    return;
  }
  for (std::uint32_t i = 0; i + 1 < n; i += 2) pair(wings[i].index, wings[i + 1].index);
}

}  // namespace

namespace {

// Removes pairs of quads (two triangles each, on one edge) over the same four vertices facing opposite
// ways with different diagonals: the two sides of a zero-thickness sheet triangulated differently,
// which triangle-by-triangle cancelling cannot see. Returns the number of triangles removed.
std::size_t remove_coincident_quads(SurfaceMesh& mesh) {
  const EdgeTable table = edge_table(mesh);
  struct Quad {
    std::array<std::uint32_t, 4> cycle;  // boundary, smallest vertex first, in the smaller direction
    bool reversed;                       // the quad runs the other way round
    std::uint32_t t1, t2;
  };
  std::vector<Quad> quads;
  for (const Edge& edge : table.edges)
    for (std::uint32_t i = edge.begin; i < edge.end; ++i)
      for (std::uint32_t j = i + 1; j < edge.end; ++j) {
        const HalfEdge &a = table.half_edges[i], &b = table.half_edges[j];
        if (runs_up(mesh, a) == runs_up(mesh, b)) continue;
        // a runs p -> q with third vertex r; b runs q -> p with third vertex s: boundary p s q r.
        const std::uint32_t p = mesh.triangles[a.corner], q = mesh.triangles[next_corner(a.corner)];
        const std::uint32_t r = mesh.triangles[prev_corner(a.corner)],
                            t = mesh.triangles[prev_corner(b.corner)];
        if (r == t) continue;
        std::array<std::uint32_t, 4> c = {p, t, q, r};
        std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());
        const bool reversed = c[3] < c[1];
        if (reversed) std::swap(c[1], c[3]);
        quads.push_back({c, reversed, a.corner / 3, b.corner / 3});
      }
  std::sort(quads.begin(), quads.end(), [](const Quad& x, const Quad& y) {
    if (x.cycle != y.cycle) return x.cycle < y.cycle;
    return x.reversed != y.reversed ? y.reversed : std::minmax(x.t1, x.t2) < std::minmax(y.t1, y.t2);
  });
  std::vector<std::uint8_t> drop(mesh.triangle_count(), 0);
  std::size_t removed = 0;
  for (std::size_t i = 0; i < quads.size();) {
    std::size_t j = i;
    while (j < quads.size() && quads[j].cycle == quads[i].cycle) ++j;
    for (std::size_t a = i; a < j; ++a)
      for (std::size_t b = a + 1; b < j; ++b) {
        const Quad &x = quads[a], &y = quads[b];
        if (x.reversed == y.reversed || drop[x.t1] || drop[x.t2] || drop[y.t1] || drop[y.t2]) continue;
        drop[x.t1] = drop[x.t2] = drop[y.t1] = drop[y.t2] = 1;
        removed += 4;
      }
    i = j;
  }
  if (removed == 0) return 0;
  std::vector<std::uint32_t> out;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
    if (!drop[t]) out.insert(out.end(), &mesh.triangles[3 * t], &mesh.triangles[3 * t + 3]);
  mesh.triangles.swap(out);
  return removed;
}

}  // namespace

std::size_t remove_degenerate_and_doubled(SurfaceMesh& mesh) {
  const std::size_t nt = mesh.triangle_count();
  struct Key {
    std::array<std::uint32_t, 3> sorted;
    bool even;  // a rotation of the sorted order
    std::uint32_t t;
  };
  std::vector<Key> keys;
  keys.reserve(nt);
  for (std::uint32_t t = 0; t < nt; ++t) {
    if (degenerate(mesh, t)) continue;
    const std::uint32_t* v = &mesh.triangles[3 * std::size_t(t)];
    std::array<std::uint32_t, 3> s = {v[0], v[1], v[2]};
    std::sort(s.begin(), s.end());
    const int r = v[0] == s[0] ? 0 : v[1] == s[0] ? 1 : 2;  // rotate the smallest to the front
    keys.push_back({s, v[(r + 1) % 3] == s[1], t});
  }
  std::sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) {
    return a.sorted != b.sorted ? a.sorted < b.sorted : a.t < b.t;
  });
  std::vector<std::uint8_t> keep(nt, 0);
  for (std::size_t i = 0; i < keys.size();) {
    std::size_t j = i;
    std::ptrdiff_t balance = 0;
    for (; j < keys.size() && keys[j].sorted == keys[i].sorted; ++j) balance += keys[j].even ? 1 : -1;
    for (std::size_t k = i; k < j && balance != 0; ++k)
      if (keys[k].even == (balance > 0)) {
        keep[keys[k].t] = 1;
        break;
      }
    i = j;
  }
  std::vector<std::uint32_t> out;
  out.reserve(mesh.triangles.size());
  for (std::size_t t = 0; t < nt; ++t)
    if (keep[t]) out.insert(out.end(), &mesh.triangles[3 * t], &mesh.triangles[3 * t + 3]);
  const std::size_t removed = nt - out.size() / 3;
  mesh.triangles.swap(out);
  return removed + remove_coincident_quads(mesh);
}

namespace {

// Numbers the sets of a union-find over triangles from 0 in the order of their first triangles.
std::vector<std::uint32_t> number_sets(UnionFind& sets, std::uint32_t n, std::size_t& count) {
  std::vector<std::uint32_t> label(n), number(n, UINT32_MAX);
  count = 0;
  for (std::uint32_t t = 0; t < n; ++t) {
    const std::uint32_t r = sets.find(t);
    if (number[r] == UINT32_MAX) number[r] = static_cast<std::uint32_t>(count++);
    label[t] = number[r];
  }
  return label;
}

}  // namespace

SplitResult split_non_manifold(SurfaceMesh& mesh) {
  const EdgeTable table = edge_table(mesh);
  const auto nt = static_cast<std::uint32_t>(mesh.triangle_count());
  UnionFind corners(mesh.triangles.size()), triangles(nt);
  auto join = [&](const HalfEdge& a, const HalfEdge& b) {
    for (const std::uint32_t v : {a.lo, a.hi}) corners.join(corner_of(mesh, a, v), corner_of(mesh, b, v));
    triangles.join(a.corner / 3, b.corner / 3);
  };
  for (const Edge& edge : table.edges) {
    const HalfEdge* h = &table.half_edges[edge.begin];
    if (edge.size() == 2)
      join(h[0], h[1]);
    else if (edge.size() > 2)
      pair_around_edge(mesh, h, edge.size(), [&](std::uint32_t a, std::uint32_t b) { join(h[a], h[b]); });
  }
  // One vertex per (vertex, fan); the first fan of a vertex keeps its index.
  struct Fan {
    std::uint32_t vertex, root, corner;
  };
  std::vector<Fan> fans;
  fans.reserve(mesh.triangles.size());
  for (std::uint32_t c = 0; c < mesh.triangles.size(); ++c)
    fans.push_back({mesh.triangles[c], corners.find(c), c});
  std::sort(fans.begin(), fans.end(), [](const Fan& a, const Fan& b) {
    if (a.vertex != b.vertex) return a.vertex < b.vertex;
    return a.root != b.root ? a.root < b.root : a.corner < b.corner;
  });
  SplitResult result;
  std::size_t& copies = result.copies;
  for (std::size_t i = 0; i < fans.size();) {
    std::size_t j = i;
    while (j < fans.size() && fans[j].vertex == fans[i].vertex) ++j;
    std::uint32_t target = fans[i].vertex;
    for (std::size_t k = i; k < j; ++k) {
      if (k > i && fans[k].root != fans[k - 1].root) {
        target = static_cast<std::uint32_t>(mesh.vertex_count());
        const auto p = position(mesh, fans[i].vertex);
        mesh.vertices.insert(mesh.vertices.end(), p.begin(), p.end());
        ++copies;
      }
      mesh.triangles[fans[k].corner] = target;
    }
    i = j;
  }
  result.component = number_sets(triangles, nt, result.components);
  return result;
}

std::vector<std::uint32_t> triangle_components(const SurfaceMesh& mesh, std::size_t& count) {
  const EdgeTable table = edge_table(mesh);
  const auto nt = static_cast<std::uint32_t>(mesh.triangle_count());
  UnionFind sets(nt);
  for (const Edge& edge : table.edges)
    for (std::uint32_t i = edge.begin + 1; i < edge.end; ++i)
      sets.join(table.half_edges[edge.begin].corner / 3, table.half_edges[i].corner / 3);
  return number_sets(sets, nt, count);
}

std::vector<std::uint32_t> manifold_components(const SurfaceMesh& mesh, std::size_t& count) {
  const auto nt = static_cast<std::uint32_t>(mesh.triangle_count());
  // Triangles of one fan share a vertex, so joining each triangle to the sets of its corners joins
  // the triangles across every shared edge, and across nothing else when the mesh is manifold.
  UnionFind triangles(nt);
  std::vector<std::uint32_t> owner(mesh.vertex_count(), UINT32_MAX);  // a triangle on the vertex
  for (std::uint32_t t = 0; t < nt; ++t)
    for (int k = 0; k < 3; ++k) {
      std::uint32_t& o = owner[mesh.triangles[3 * t + k]];
      if (o == UINT32_MAX)
        o = t;
      else
        triangles.join(o, t);
    }
  return number_sets(triangles, nt, count);
}

std::size_t keep_components(SurfaceMesh& mesh, const std::vector<std::uint32_t>& component,
                            const std::vector<std::uint8_t>& keep) {
  std::vector<std::uint32_t> out;
  out.reserve(mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
    if (keep[component[t]]) out.insert(out.end(), &mesh.triangles[3 * t], &mesh.triangles[3 * t + 3]);
  const std::size_t removed = mesh.triangle_count() - out.size() / 3;
  mesh.triangles.swap(out);
  return removed;
}

void remove_unused_vertices(SurfaceMesh& mesh) {
  std::vector<std::uint32_t> index(mesh.vertex_count(), UINT32_MAX);
  for (const std::uint32_t v : mesh.triangles) index[v] = 0;
  // Every vertex used (a second call, after a cleanup that removed nothing): nothing would move.
  if (std::find(index.begin(), index.end(), UINT32_MAX) == index.end()) return;
  std::uint32_t next = 0;
  for (std::size_t v = 0; v < index.size(); ++v)
    if (index[v] == 0) {
      for (int k = 0; k < 3; ++k) mesh.vertices[3 * std::size_t(next) + k] = mesh.vertices[3 * v + k];
      index[v] = next++;
    }
  mesh.vertices.resize(3 * std::size_t(next));
  for (std::uint32_t& v : mesh.triangles) v = index[v];
}

bool closed_manifold(const SurfaceMesh& mesh) {
  // Each half-edge u -> v as (u, v) with the triangle's third corner w: the next half-edge out of u
  // round the fan is u -> w.
  struct Half {
    std::uint32_t u, v, w;
  };
  std::vector<Half> halves;
  halves.reserve(mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const std::uint32_t* x = &mesh.triangles[3 * t];
    if (x[0] == x[1] || x[1] == x[2] || x[2] == x[0]) return false;
    for (int k = 0; k < 3; ++k) halves.push_back({x[k], x[(k + 1) % 3], x[(k + 2) % 3]});
  }
  auto before = [](const Half& a, const Half& b) { return a.u != b.u ? a.u < b.u : a.v < b.v; };
  std::sort(halves.begin(), halves.end(), before);
  auto find = [&](std::uint32_t u, std::uint32_t v) -> const Half* {
    const auto it = std::lower_bound(halves.begin(), halves.end(), Half{u, v, 0}, before);
    return it != halves.end() && it->u == u && it->v == v ? &*it : nullptr;
  };
  for (std::size_t i = 0; i < halves.size(); ++i) {
    if (i > 0 && halves[i].u == halves[i - 1].u && halves[i].v == halves[i - 1].v) return false;  // doubled
    if (!find(halves[i].v, halves[i].u)) return false;  // no opposite: open or misoriented
  }
  // One fan per vertex: the walk u -> v, u -> w, ... from its first half-edge meets all of them.
  for (std::size_t first = 0; first < halves.size();) {
    std::size_t end = first;
    while (end < halves.size() && halves[end].u == halves[first].u) ++end;
    std::size_t steps = 0;
    const Half* h = &halves[first];
    do {
      h = find(h->u, h->w);
      ++steps;
    } while (h != &halves[first] && steps <= end - first);
    if (steps != end - first) return false;
    first = end;
  }
  return true;
}

}  // namespace brink::surface
