#include "surface/particle_insertion.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <utility>
#include <vector>

#include "spatial/triangle_nearest.hpp"
#include "surface/mesh_measures.hpp"
#include "surface/triangle_crossing.hpp"

namespace brink::surface {
namespace {

using P3 = std::array<double, 3>;
constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

P3 minus(const P3& a, const P3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
double dot(const P3& a, const P3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
P3 normal(const P3& a, const P3& b, const P3& c) {
  return cross(minus(b, a), minus(c, a));
}
// The nearest triangle to a point, and the barycentric coordinates of the nearest point on it.
struct Nearest {
  double d2 = std::numeric_limits<double>::infinity();
  std::uint32_t triangle = kNone;
  std::array<double, 3> bary{};
};
// A split lands on an edge where the nearest point's barycentric coordinate across it is below this:
// a sliver of the triangle would be left otherwise.
constexpr double kOnEdge = 0.15;
constexpr int kMaxFlips = 64;

class Inserter {
 public:
  Inserter(SurfaceMesh& mesh, const ParticleInsertionOptions& o) : m_(mesh), o_(o) {
    lo_ = {mesh.vertices[0], mesh.vertices[1], mesh.vertices[2]};
    P3 hi = lo_;
    for (std::size_t i = 0; i < mesh.vertices.size(); i += 3)
      for (int k = 0; k < 3; ++k)
        lo_[k] = std::min(lo_[k], mesh.vertices[i + k]), hi[k] = std::max(hi[k], mesh.vertices[i + k]);
    cell_ = 0.5 * o.reach;
    for (;;) {  // at most 2^26 cells: a grid for the mesh's bounding box, not the particles'
      for (int k = 0; k < 3; ++k) dims_[k] = static_cast<std::size_t>((hi[k] - lo_[k]) / cell_) + 1;
      if (dims_[0] * dims_[1] * dims_[2] <= (std::size_t(1) << 26)) break;
      cell_ *= 2.0;
    }
    // The triangles of each cell their bounding box touches, by counting sort.
    start_.assign(dims_[0] * dims_[1] * dims_[2] + 1, 0);
    for (int pass = 0; pass < 2; ++pass) {
      if (pass == 1) {
        for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
        cells_.resize(start_.back());
      }
      for (std::uint32_t t = 0; t < mesh.triangle_count(); ++t)
        for_cells(box(t), [&](std::size_t c) {
          if (pass == 0)
            ++start_[c + 1];
          else
            cells_[start_[c]++] = t;
        });
      if (pass == 1)
        for (std::size_t c = start_.size() - 1; c > 0; --c) start_[c] = start_[c - 1];
    }
    start_[0] = 0;
  }

  // The nearest triangle within `radius` of p (or none).
  Nearest nearest(const P3& p, double radius) const {
    Nearest best;
    const double r2 = radius * radius;
    auto consider = [&](std::uint32_t t) {
      const std::uint32_t* v = tri(t);
      const P3 a = position(v[0]), b = position(v[1]), c = position(v[2]);
      const std::array<double, 3> w = nearest_on_triangle(p, a, b, c).weights;
      P3 q;
      for (int k = 0; k < 3; ++k) q[k] = w[0] * a[k] + w[1] * b[k] + w[2] * c[k];
      const double d2 = dot(minus(p, q), minus(p, q));
      if (d2 <= r2 && (d2 < best.d2 || (d2 == best.d2 && t < best.triangle))) best = {d2, t, w};
    };
    for_cells(
        {P3{p[0] - radius, p[1] - radius, p[2] - radius}, P3{p[0] + radius, p[1] + radius, p[2] + radius}},
        [&](std::size_t c) {
          for (std::size_t i = start_[c]; i < start_[c + 1]; ++i) consider(cells_[i]);
          if (const auto it = extra_.find(c); it != extra_.end())
            for (const std::uint32_t t : it->second) consider(t);
        });
    return best;
  }

  void build_adjacency() {
    around_.assign(m_.vertex_count(), {});
    for (std::uint32_t t = 0; t < m_.triangle_count(); ++t)
      for (int k = 0; k < 3; ++k) around_[tri(t)[k]].push_back(t);
  }

  // Makes p a vertex; false (and the mesh as it was) where it is near enough already or a guard fails.
  enum class Outcome { near, inserted, refused };
  Outcome insert(const P3& p, ParticleInsertionStats& stats) {
    const Nearest n = nearest(p, o_.reach);
    if (n.triangle == kNone || n.d2 <= o_.distance * o_.distance) return Outcome::near;
    triangles0_ = m_.triangle_count();
    vertices0_ = m_.vertex_count();
    saved_.clear();
    region_.clear();
    const auto nv = static_cast<std::uint32_t>(vertices0_);
    m_.vertices.insert(m_.vertices.end(), p.begin(), p.end());
    around_.emplace_back();
    const std::uint32_t t = n.triangle;
    const std::array<std::uint32_t, 3> v = {tri(t)[0], tri(t)[1], tri(t)[2]};
    P3 reference = normal(position(v[0]), position(v[1]), position(v[2]));
    int small = 0, k = 0;
    for (int i = 0; i < 3; ++i)
      if (n.bary[i] < kOnEdge) ++small, k = i;
    if (small == 1) {  // on the edge e0 e1 opposite corner k: its two triangles become four
      const std::uint32_t x = v[k], e0 = v[(k + 1) % 3], e1 = v[(k + 2) % 3];
      const std::uint32_t t2 = across(t, e0, e1);
      if (t2 == kNone) return undo(), Outcome::refused;
      const std::uint32_t y = third(t2, e0, e1);
      const P3 n2 = normal(position(tri(t2)[0]), position(tri(t2)[1]), position(tri(t2)[2]));
      for (int i = 0; i < 3; ++i) reference[i] += n2[i];
      set(t, x, e0, nv);
      add(x, nv, e1);
      set(t2, y, e1, nv);
      add(y, nv, e0);
    } else {  // inside the triangle (or near a corner, where the flips make room)
      set(t, v[0], v[1], nv);
      add(v[1], v[2], nv);
      add(v[2], v[0], nv);
    }
    flip_around(nv, stats);
    if (!acceptable(unit(reference))) return undo(), ++stats.refused, Outcome::refused;
    for (const std::uint32_t r : region_) {  // the nearest-triangle grid learns the new shapes
      for_cells(box(r), [&](std::size_t c) { extra_[c].push_back(r); });
    }
    inserted_.push_back(nv);
    return Outcome::inserted;
  }

  // Joins inserted vertices that face each other across an edge (two particles on one crease, the
  // chamfer's vertices between them): the edge is flipped to run between them where that passes the
  // guards, so the mesh follows the crease from particle to particle instead of sagging between.
  std::size_t join_ridges() {
    std::size_t joined = 0;
    std::sort(inserted_.begin(), inserted_.end());
    for (const std::uint32_t x : inserted_)
      for (const std::uint32_t t : triangles_of(x)) {
        if (!has(t, x)) continue;
        int k = 0;
        while (tri(t)[k] != x) ++k;
        const std::uint32_t a = tri(t)[(k + 1) % 3], b = tri(t)[(k + 2) % 3];
        const std::uint32_t t2 = across(t, a, b);
        if (t2 == kNone) continue;
        const std::uint32_t y = third(t2, a, b);
        if (y == kNone || y == x || !std::binary_search(inserted_.begin(), inserted_.end(), y)) continue;
        bool linked = false;
        for (const std::uint32_t u : triangles_of(x)) linked = linked || has(u, y);
        if (linked) continue;
        P3 reference = normal(position(x), position(a), position(b));
        const P3 n2 = normal(position(b), position(a), position(y));
        for (int i = 0; i < 3; ++i) reference[i] += n2[i];
        triangles0_ = m_.triangle_count();
        vertices0_ = m_.vertex_count();
        saved_.clear();
        region_.clear();
        set(t, x, a, y);
        set(t2, y, b, x);
        if (!acceptable(unit(reference))) {
          undo();
          continue;
        }
        for (const std::uint32_t r : region_)
          for_cells(box(r), [&](std::size_t c) { extra_[c].push_back(r); });
        ++joined;
      }
    return joined;
  }

 private:
  std::vector<std::uint32_t> inserted_;

  const std::uint32_t* tri(std::uint32_t t) const { return &m_.triangles[3 * std::size_t(t)]; }
  P3 position(std::uint32_t v) const {
    const double* p = &m_.vertices[3 * std::size_t(v)];
    return {p[0], p[1], p[2]};
  }
  bool has(std::uint32_t t, std::uint32_t v) const {
    const std::uint32_t* x = tri(t);
    return x[0] == v || x[1] == v || x[2] == v;
  }
  std::uint32_t third(std::uint32_t t, std::uint32_t a, std::uint32_t b) const {
    for (int k = 0; k < 3; ++k)
      if (tri(t)[k] != a && tri(t)[k] != b) return tri(t)[k];
    return kNone;
  }
  // The live triangles on v (its list is a superset: triangles change and undos leave entries behind).
  std::vector<std::uint32_t> triangles_of(std::uint32_t v) const {
    std::vector<std::uint32_t> out;
    for (const std::uint32_t t : around_[v])
      if (t < m_.triangle_count() && has(t, v)) out.push_back(t);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }
  // The other triangle on edge ab.
  std::uint32_t across(std::uint32_t t, std::uint32_t a, std::uint32_t b) const {
    for (const std::uint32_t u : triangles_of(a))
      if (u != t && has(u, b)) return u;
    return kNone;
  }
  void note(std::uint32_t t) {
    region_.push_back(t);
    for (int k = 0; k < 3; ++k) around_[tri(t)[k]].push_back(t);
  }
  void set(std::uint32_t t, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    if (t < triangles0_ && std::find_if(saved_.begin(), saved_.end(),
                                        [&](const auto& s) { return s.first == t; }) == saved_.end())
      saved_.push_back({t, {tri(t)[0], tri(t)[1], tri(t)[2]}});
    std::uint32_t* x = &m_.triangles[3 * std::size_t(t)];
    x[0] = a, x[1] = b, x[2] = c;
    note(t);
  }
  void add(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    m_.triangles.insert(m_.triangles.end(), {a, b, c});
    note(static_cast<std::uint32_t>(m_.triangle_count() - 1));
  }
  void undo() {
    for (const auto& [t, v] : saved_) std::copy(v.begin(), v.end(), &m_.triangles[3 * std::size_t(t)]);
    m_.triangles.resize(3 * triangles0_);
    m_.vertices.resize(3 * vertices0_);
    around_.resize(vertices0_);
  }
  double min_sine(std::uint32_t a, std::uint32_t b, std::uint32_t c) const {
    return smallest_sine(position(a), position(b), position(c));
  }

  // Lawson's flips of the edges opposite nv, where a flip raises the pair's smallest angle and keeps
  // both triangles within 60 degrees of the pair's normal (no fold).
  void flip_around(std::uint32_t nv, ParticleInsertionStats& stats) {
    std::vector<std::uint32_t> stack = triangles_of(nv);
    for (int flips = 0; !stack.empty() && flips < kMaxFlips;) {
      const std::uint32_t t = stack.back();
      stack.pop_back();
      if (!has(t, nv)) continue;
      int k = 0;
      while (tri(t)[k] != nv) ++k;
      const std::uint32_t a = tri(t)[(k + 1) % 3], b = tri(t)[(k + 2) % 3];
      const std::uint32_t t2 = across(t, a, b);
      if (t2 == kNone) continue;
      const std::uint32_t y = third(t2, a, b);
      if (y == nv || y == kNone) continue;
      bool joined = false;
      for (const std::uint32_t u : triangles_of(nv)) joined = joined || has(u, y);
      if (joined) continue;
      const double before = std::min(min_sine(nv, a, b), min_sine(b, a, y));
      const double after = std::min(min_sine(nv, a, y), min_sine(y, b, nv));
      if (!(after > before * (1.0 + 1e-9))) continue;
      const P3 pn = position(nv), pa = position(a), pb = position(b), py = position(y);
      P3 mean = normal(pn, pa, pb);
      const P3 n2 = normal(pb, pa, py);
      for (int i = 0; i < 3; ++i) mean[i] += n2[i];
      mean = unit(mean);
      if (dot(unit(normal(pn, pa, py)), mean) < 0.5 || dot(unit(normal(py, pb, pn)), mean) < 0.5) continue;
      set(t, nv, a, y);
      set(t2, y, b, nv);
      stack.push_back(t);
      stack.push_back(t2);
      ++flips, ++stats.flips;
    }
  }

  // The region's triangles: none too sharp, none turned too far from `reference`, none crossing a
  // triangle nearby.
  bool acceptable(const P3& reference) {
    std::sort(region_.begin(), region_.end());
    region_.erase(std::unique(region_.begin(), region_.end()), region_.end());
    const double sine = std::sin(o_.min_angle_degrees * M_PI / 180.0);
    const double turn = std::cos(o_.max_turn_degrees * M_PI / 180.0);
    std::array<P3, 2> bounds = {position(tri(region_[0])[0]), position(tri(region_[0])[0])};
    for (const std::uint32_t t : region_) {
      const std::uint32_t* v = tri(t);
      if (min_sine(v[0], v[1], v[2]) < sine) return false;
      if (dot(unit(normal(position(v[0]), position(v[1]), position(v[2]))), reference) < turn) return false;
      for (int k = 0; k < 3; ++k)
        for (int i = 0; i < 3; ++i)
          bounds[0][i] = std::min(bounds[0][i], position(v[k])[i]),
          bounds[1][i] = std::max(bounds[1][i], position(v[k])[i]);
    }
    std::vector<std::uint32_t> nearby = region_;
    for_cells(bounds, [&](std::size_t c) {
      for (std::size_t i = start_[c]; i < start_[c + 1]; ++i) nearby.push_back(cells_[i]);
      if (const auto it = extra_.find(c); it != extra_.end())
        nearby.insert(nearby.end(), it->second.begin(), it->second.end());
    });
    std::sort(nearby.begin(), nearby.end());
    nearby.erase(std::unique(nearby.begin(), nearby.end()), nearby.end());
    for (const std::uint32_t t : region_)
      for (const std::uint32_t u : nearby)
        if (u != t && crossing(t, u)) return false;
    return true;
  }

  bool crossing(std::uint32_t t, std::uint32_t u) const {
    return triangles_cross(tri(t), tri(u), [&](std::uint32_t v) { return position(v); });
  }

  std::array<P3, 2> box(std::uint32_t t) const {
    std::array<P3, 2> b = {position(tri(t)[0]), position(tri(t)[0])};
    for (int k = 1; k < 3; ++k)
      for (int i = 0; i < 3; ++i)
        b[0][i] = std::min(b[0][i], position(tri(t)[k])[i]),
        b[1][i] = std::max(b[1][i], position(tri(t)[k])[i]);
    return b;
  }
  template <class F>
  void for_cells(const std::array<P3, 2>& b, F&& f) const {
    std::array<std::size_t, 3> from, to;
    for (int k = 0; k < 3; ++k) {
      const double l = std::floor((b[0][k] - lo_[k]) / cell_), h = std::floor((b[1][k] - lo_[k]) / cell_);
      const double top = static_cast<double>(dims_[k] - 1);
      if (h < 0.0 || l > top) return;
      from[k] = static_cast<std::size_t>(std::max(l, 0.0));
      to[k] = static_cast<std::size_t>(std::min(h, top));
    }
    for (std::size_t z = from[2]; z <= to[2]; ++z)
      for (std::size_t y = from[1]; y <= to[1]; ++y)
        for (std::size_t x = from[0]; x <= to[0]; ++x) f((z * dims_[1] + y) * dims_[0] + x);
  }

  SurfaceMesh& m_;
  const ParticleInsertionOptions& o_;
  P3 lo_{};
  double cell_ = 1.0;
  std::array<std::size_t, 3> dims_{};
  std::vector<std::size_t> start_;
  std::vector<std::uint32_t> cells_;
  std::unordered_map<std::size_t, std::vector<std::uint32_t>> extra_;  // triangles changed since
  std::vector<std::vector<std::uint32_t>> around_;                     // per vertex, a superset
  // The insertion under way: the counts before it, the triangles it changed (as they were) and touched.
  std::size_t triangles0_ = 0, vertices0_ = 0;
  std::vector<std::pair<std::uint32_t, std::array<std::uint32_t, 3>>> saved_;
  std::vector<std::uint32_t> region_;
};

}  // namespace

ParticleInsertionStats insert_particle_vertices(SurfaceMesh& mesh, std::span<const double> points,
                                                const ParticleInsertionOptions& options, int threads) {
  ParticleInsertionStats stats;
  if (mesh.triangle_count() == 0 || points.empty() || !(options.distance > 0.0) ||
      !(options.reach > options.distance))
    return stats;
  Inserter inserter(mesh, options);
  // Which points are too far, in parallel (reads only); then farthest first, by index on ties.
  const std::size_t n = points.size() / 3;
  std::vector<double> far(n, 0.0);
#pragma omp parallel for schedule(dynamic, 256) num_threads(threads > 0 ? threads : omp_get_max_threads())
  for (std::size_t i = 0; i < n; ++i) {
    const P3 p = {points[3 * i], points[3 * i + 1], points[3 * i + 2]};
    if (inserter.nearest(p, options.distance).triangle != kNone) continue;
    const Nearest m = inserter.nearest(p, options.reach);
    if (m.triangle != kNone) far[i] = std::sqrt(m.d2);
  }
  std::vector<std::uint32_t> order;
  for (std::uint32_t i = 0; i < n; ++i)
    if (far[i] > 0.0) order.push_back(i);
  stats.candidates = order.size();
  if (order.empty()) return stats;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return far[a] > far[b]; });
  inserter.build_adjacency();
  for (int round = 0; round < options.rounds && !order.empty(); ++round) {
    std::vector<std::uint32_t> left;
    const std::size_t before = stats.inserted;
    for (const std::uint32_t i : order) {
      const P3 p = {points[3 * i], points[3 * i + 1], points[3 * i + 2]};
      const auto outcome = inserter.insert(p, stats);
      if (outcome == Inserter::Outcome::inserted) ++stats.inserted;
      if (outcome == Inserter::Outcome::refused) left.push_back(i);
    }
    if (stats.inserted == before) break;
    order.swap(left);
  }
  stats.flips += inserter.join_ridges();
  return stats;
}

std::size_t insert_particle_vertices(SurfaceMesh& mesh, std::span<const double> points,
                                     const SurfaceOptions& options) {
  if (!(options.particle_vertices > 0.0)) return 0;
  return insert_particle_vertices(mesh, points,
                                  {.distance = options.particle_vertices * options.rho, .reach = options.rho},
                                  options.threads)
      .inserted;
}

}  // namespace brink::surface
