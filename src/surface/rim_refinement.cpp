#include "surface/rim_refinement.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <unordered_set>
#include <vector>

#include "implicit/fits.hpp"
#include "spatial/grid.hpp"
#include "spatial/point_copy.hpp"
#include "spatial/vec.hpp"
#include "sph/particles.hpp"
#include "surface/fit_steps.hpp"
#include "surface/occupancy.hpp"
#include "surface/particle_pull.hpp"
#include "surface/vertex_rings.hpp"
#include "validation/team.hpp"

namespace brink::surface {
namespace {

using P3 = std::array<double, 3>;
using Key = std::uint64_t;

Key edge_key(std::uint32_t a, std::uint32_t b) {
  if (a > b) std::swap(a, b);
  return (Key(a) << 32) | b;
}

// The fit's signed distance at x.
double fit_at(const SparseGrid<3>& grid, std::span<const double> normals, const Vec<3>& x, double h) {
  const double inv_h2 = 1.0 / (h * h), cutoff2 = 9.0 * h * h;
  implicit::ApssFit<3> fit;
  grid.for_each_within(x, 3.0 * h, [&](std::uint32_t s, double r2) {
    const double* m = &normals[3 * std::size_t(grid.input_index(s))];
    if (r2 <= cutoff2) fit.add(std::exp(-r2 * inv_h2), grid.local_point(s) - x, {m[0], m[1], m[2]}, r2);
  });
  return fit.distance();
}

// The contoured mesh's rings and the shapes of its triangles, read until the new triangles replace it.
class Adjacency {
 public:
  explicit Adjacency(const SurfaceMesh& mesh) : m_(mesh), rings_(mesh) {}

  std::uint32_t across(std::uint32_t t, int e) const { return rings_.across(m_, t, e); }
  std::uint32_t corner(std::uint32_t t, int k) const { return m_.triangles[3 * std::size_t(t) + k]; }

  // The triangles holding edge a b (two on a closed manifold mesh).
  std::vector<std::uint32_t> on_edge(std::uint32_t a, std::uint32_t b) const {
    std::vector<std::uint32_t> out;
    for (std::uint32_t r = rings_.first[a]; r < rings_.first[a + 1]; ++r)
      for (int k = 0; k < 3; ++k)
        if (corner(rings_.ring[r], k) == b) out.push_back(rings_.ring[r]);
    return out;
  }

  P3 unit_normal(std::uint32_t t) const {
    const P3 a = at(corner(t, 0));
    return unit(cross(at(corner(t, 1)) - a, at(corner(t, 2)) - a));
  }

  // The smallest cosine between t's normal and a neighbour's: how sharply it bends or folds.
  double least_agreement(std::uint32_t t) const {
    const P3 n = unit_normal(t);
    double least = 1.0;
    for (int e = 0; e < 3; ++e) least = std::min(least, dot(n, unit_normal(across(t, e))));
    return least;
  }

  double length2(std::uint32_t a, std::uint32_t b) const { return squared_distance<3>(at(a), at(b)); }

  // The longest edge of t (ties by key, so that the choice does not depend on the corners' order).
  int longest(std::uint32_t t) const {
    int best = 0;
    for (int e = 1; e < 3; ++e) {
      const double l = length2(corner(t, e), corner(t, (e + 1) % 3));
      const double b = length2(corner(t, best), corner(t, (best + 1) % 3));
      if (l > b || (l == b && edge_key(corner(t, e), corner(t, (e + 1) % 3)) >
                                  edge_key(corner(t, best), corner(t, (best + 1) % 3))))
        best = e;
    }
    return best;
  }

  P3 at(std::uint32_t v) const {
    return {m_.vertices[3 * std::size_t(v)], m_.vertices[3 * std::size_t(v) + 1],
            m_.vertices[3 * std::size_t(v) + 2]};
  }

 private:
  const SurfaceMesh& m_;
  VertexRings rings_;
};

}  // namespace

RimRefinementStats refine_rims(SurfaceMesh& mesh, std::span<const double> points,
                               std::span<const double> normals, std::span<const double> clear,
                               std::span<const double> inside, const RimRefinementOptions& o) {
  RimRefinementStats stats;
  const std::size_t nt = mesh.triangle_count();
  if (nt == 0 || points.empty()) return stats;
  const int team = team_size(o.threads);
  const Adjacency adj(mesh);
  const Vec<3> lo = lower_corner<3>(points, team);
  SparseGrid<3> grid;
  grid.build(points, lo, 3.0 * o.h, team);
  // Bent triangles: a neighbour's normal turns by more than bend_degrees.
  const double cos_bend = std::cos(o.bend_degrees * M_PI / 180.0);
  // Only near the points whose normals turn fast: the fit grid's cells (of 3h) where a normal lies
  // more than half bend_degrees off the cell's mean (or the normals cancel: a thin part's two sides).
  // Elsewhere no triangle bends as much, and testing every triangle would cost more than the rest.
  std::vector<std::uint32_t> curved;
  {
    const double cos_half = std::cos(0.75 * o.bend_degrees * M_PI / 180.0);
    std::vector<std::uint8_t> turns(grid.cell_count(), 0);
    sph::parallel_for(static_cast<std::uint32_t>(grid.cell_count()), team, [&](std::uint32_t c) {
      double mean[3] = {0.0, 0.0, 0.0};
      for (std::uint32_t q = grid.cell_begin(c); q < grid.cell_end(c); ++q)
        for (int k = 0; k < 3; ++k) mean[k] += normals[3 * std::size_t(grid.input_index(q)) + k];
      const double length = std::sqrt(mean[0] * mean[0] + mean[1] * mean[1] + mean[2] * mean[2]);
      const double count = grid.cell_end(c) - grid.cell_begin(c);
      if (!(length > 0.5 * count)) {
        turns[c] = 1;
        return;
      }
      for (std::uint32_t q = grid.cell_begin(c); q < grid.cell_end(c) && !turns[c]; ++q) {
        const double* n = &normals[3 * std::size_t(grid.input_index(q))];
        turns[c] = n[0] * mean[0] + n[1] * mean[1] + n[2] * mean[2] < cos_half * length;
      }
    });
    for (std::uint32_t c = 0; c < grid.cell_count(); ++c)
      if (turns[c])
        for (std::uint32_t q = grid.cell_begin(c); q < grid.cell_end(c); ++q)
          curved.push_back(grid.input_index(q));
  }
  if (curved.empty()) return stats;
  const Occupancy near_curved(points, curved, o.curved_reach);
  const std::size_t nv = mesh.vertex_count();
  std::vector<std::uint8_t> near(nv, 0);
  sph::parallel_for(static_cast<std::uint32_t>(nv), team,
                    [&](std::uint32_t v) { near[v] = near_curved.near(&mesh.vertices[3 * std::size_t(v)]); });
  // Nor near the sheets, droplets and lone particles, whose envelopes and hulls the fit does not
  // describe: no vertex there moves onto it.
  if (!clear.empty() && o.clearance > 0.0) {
    std::vector<std::uint32_t> all_clear(clear.size() / 3);
    for (std::uint32_t i = 0; i < all_clear.size(); ++i) all_clear[i] = i;
    const Occupancy near_clear(clear, all_clear, o.clearance);
    sph::parallel_for(static_cast<std::uint32_t>(nv), team, [&](std::uint32_t v) {
      if (near[v] && near_clear.near(&mesh.vertices[3 * std::size_t(v)])) near[v] = 0;
    });
  }
  std::vector<std::uint8_t> bent(nt, 0);
  sph::parallel_for(static_cast<std::uint32_t>(nt), team, [&](std::uint32_t t) {
    if (!near[adj.corner(t, 0)] && !near[adj.corner(t, 1)] && !near[adj.corner(t, 2)]) return;
    bent[t] = adj.least_agreement(t) < cos_bend;
  });
  // Only where the fit departs from the triangle by more than `deviation` (at a corner or an edge's
  // midpoint): elsewhere a split gains less than that. Beyond the fit's reach (NaN) it cannot move.
  if (o.deviation > 0.0) {
    auto departs = [&](const double* p) {
      const double f = fit_at(grid, normals, {p[0] - lo[0], p[1] - lo[1], p[2] - lo[2]}, o.h) - o.offset;
      return std::abs(f) > o.deviation;  // false for NaN
    };
    // The corners once each (a vertex is on about six triangles), then the edges' midpoints.
    std::vector<std::uint32_t> corners;
    for (std::uint32_t t = 0; t < nt; ++t)
      if (bent[t])
        for (int k = 0; k < 3; ++k) near[adj.corner(t, k)] = 2;
    for (std::uint32_t v = 0; v < nv; ++v)
      if (near[v] == 2) corners.push_back(v);
    std::vector<std::uint8_t> far(nv, 0);
    sph::parallel_for(static_cast<std::uint32_t>(corners.size()), team, [&](std::uint32_t c) {
      far[corners[c]] = departs(&mesh.vertices[3 * std::size_t(corners[c])]);
    });
    sph::parallel_for(static_cast<std::uint32_t>(nt), team, [&](std::uint32_t t) {
      if (!bent[t]) return;
      bool departing = far[adj.corner(t, 0)] || far[adj.corner(t, 1)] || far[adj.corner(t, 2)];
      for (int e = 0; e < 3 && !departing; ++e) {
        const double* a = &mesh.vertices[3 * std::size_t(adj.corner(t, e))];
        const double* b = &mesh.vertices[3 * std::size_t(adj.corner(t, (e + 1) % 3))];
        const double m[3] = {0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2])};
        departing = departs(m);
      }
      bent[t] = departing;
    });
  }
  // Their edges are split; then the closure of longest-edge bisection (Rivara): a triangle with a split
  // edge gets its longest split too, until none changes (a fixed point: the same set in any order; the
  // chain runs along ever longer edges, so it stops within a few triangles).
  std::unordered_set<Key> cut;
  std::vector<std::uint32_t> work;
  // A cut edge's ends are marked: only a triangle with two marked corners asks the set.
  std::vector<std::uint8_t> cut_end(mesh.vertex_count(), 0);
  auto insert = [&](std::uint32_t t, int e) {
    const std::uint32_t a = adj.corner(t, e), b = adj.corner(t, (e + 1) % 3);
    cut_end[a] = cut_end[b] = 1;
    return cut.insert(edge_key(a, b)).second;
  };
  auto is_cut = [&](std::uint32_t t, int e) {
    const std::uint32_t a = adj.corner(t, e), b = adj.corner(t, (e + 1) % 3);
    return cut_end[a] && cut_end[b] && cut.count(edge_key(a, b)) > 0;
  };
  auto close = [&] {
    cut.clear();
    std::fill(cut_end.begin(), cut_end.end(), 0);
    stats.bent_triangles = 0;
    for (std::uint32_t t = 0; t < nt; ++t) {
      if (!bent[t]) continue;
      ++stats.bent_triangles;
      for (int e = 0; e < 3; ++e) insert(t, e);
      for (int e = 0; e < 3; ++e) work.push_back(adj.across(t, e));
    }
    while (!work.empty()) {
      const std::uint32_t t = work.back();
      work.pop_back();
      const int l = adj.longest(t);
      if (is_cut(t, l) || !(is_cut(t, 0) || is_cut(t, 1) || is_cut(t, 2))) continue;
      insert(t, l);
      work.push_back(adj.across(t, l));
    }
  };
  // A triangle folded nearly onto a neighbour (their normals over 150 degrees apart) is not split:
  // the rounded midpoints of two sheets that close can put their halves through each other. Where
  // the closure reached one, the bent triangles near it are left out and the closure runs again.
  const double cos_fold = std::cos(150.0 * M_PI / 180.0);
  for (int attempt = 0;; ++attempt) {
    close();
    std::vector<std::uint32_t> bad;  // corners of the folded triangles with a cut edge
    double reach = 0.0;
    for (const Key k : cut) {
      const auto a = static_cast<std::uint32_t>(k >> 32), b = static_cast<std::uint32_t>(k & 0xffffffffu);
      for (const std::uint32_t t : adj.on_edge(a, b))
        if (adj.least_agreement(t) < cos_fold) {
          for (int c = 0; c < 3; ++c) bad.push_back(adj.corner(t, c));
          for (int c = 0; c < 3; ++c)
            reach = std::max(reach, std::sqrt(adj.length2(adj.corner(t, c), adj.corner(t, (c + 1) % 3))));
        }
    }
    if (bad.empty()) break;
    if (attempt == 3) return stats;  // no split at all rather than one that crosses
    const Occupancy near_fold(mesh.vertices, bad, 4.0 * reach);
    for (std::uint32_t t = 0; t < nt; ++t)
      if (bent[t])
        for (int c = 0; c < 3 && bent[t]; ++c)
          if (near_fold.near(&mesh.vertices[3 * std::size_t(adj.corner(t, c))])) bent[t] = 0;
  }
  if (cut.empty()) return stats;
  std::vector<Key> edges(cut.begin(), cut.end());
  std::sort(edges.begin(), edges.end());
  stats.split_edges = edges.size();
  const auto first_new = static_cast<std::uint32_t>(mesh.vertex_count());
  for (const Key k : edges) {
    const auto a = static_cast<std::uint32_t>(k >> 32), b = static_cast<std::uint32_t>(k & 0xffffffffu);
    for (int c = 0; c < 3; ++c)
      mesh.vertices.push_back(0.5 * (mesh.vertices[3 * a + c] + mesh.vertices[3 * b + c]));
  }
  std::vector<std::uint8_t> to_move(mesh.vertex_count(), 0);
  std::fill(to_move.begin() + first_new, to_move.end(), 1);
  auto middle = [&](std::uint32_t a, std::uint32_t b) {
    return first_new + static_cast<std::uint32_t>(
                           std::lower_bound(edges.begin(), edges.end(), edge_key(a, b)) - edges.begin());
  };
  std::vector<std::uint32_t> triangles;
  triangles.reserve(mesh.triangles.size() + 9 * edges.size());
  for (std::uint32_t t = 0; t < nt; ++t) {
    const std::uint32_t v[3] = {adj.corner(t, 0), adj.corner(t, 1), adj.corner(t, 2)};
    const bool c[3] = {is_cut(t, 0), is_cut(t, 1), is_cut(t, 2)};
    if (!c[0] && !c[1] && !c[2]) {
      triangles.insert(triangles.end(), v, v + 3);
      continue;
    }
    for (const std::uint32_t u : v) to_move[u] = 1;
    if (c[0] && c[1] && c[2]) {
      const std::uint32_t ab = middle(v[0], v[1]), bc = middle(v[1], v[2]), ca = middle(v[2], v[0]);
      triangles.insert(triangles.end(), {v[0], ab, ca, v[1], bc, ab, v[2], ca, bc, ab, bc, ca});
      continue;
    }
    // Bisected through the longest edge (a b, d opposite), then each half through its other split edge.
    const int e = adj.longest(t);
    const std::uint32_t a = v[e], b = v[(e + 1) % 3], d = v[(e + 2) % 3], ab = middle(a, b);
    if (c[(e + 1) % 3])
      triangles.insert(triangles.end(), {ab, b, middle(b, d), ab, middle(b, d), d});
    else
      triangles.insert(triangles.end(), {ab, b, d});
    if (c[(e + 2) % 3])
      triangles.insert(triangles.end(), {a, ab, middle(d, a), ab, d, middle(d, a)});
    else
      triangles.insert(triangles.end(), {a, ab, d});
  }
  mesh.triangles = std::move(triangles);

  // Each vertex to move, onto the fit's zero set: Newton steps along the gradient.
  SparseGrid<3> keep_off;
  if (!clear.empty() && o.clearance > 0.0) keep_off.build(clear, lo, o.clearance, team);
  const double step = 1e-3 * o.h;
  const std::size_t all = mesh.vertex_count();
  std::vector<P3> move(all, P3{0.0, 0.0, 0.0});
  std::vector<std::uint8_t> wants(all, 0);
  sph::parallel_for(static_cast<std::uint32_t>(all), team, [&](std::uint32_t v) {
    if (!to_move[v]) return;
    const Vec<3> start = {mesh.vertices[3 * v] - lo[0], mesh.vertices[3 * v + 1] - lo[1],
                          mesh.vertices[3 * v + 2] - lo[2]};
    if (!clear.empty() && o.clearance > 0.0) {
      bool near = false;
      keep_off.for_each_within(start, o.clearance, [&](std::uint32_t, double) { near = true; });
      if (near) return;
    }
    Vec<3> x = start;
    // The fit is a distance: where it is under the smallest move here, so is the move (most of the
    // split triangles' old corners), and the gradient's three fits are not needed.
    if (std::abs(fit_at(grid, normals, x, o.h) - o.offset) < 0.5 * o.smallest_move) return;
    for (int it = 0; it < 4; ++it) {
      const std::array<double, 4> f =
          field_and_steps<implicit::ApssFit<3>>(grid, normals, x, o.h, 3.0 * o.h, step);
      const Vec<3> g = {(f[1] - f[0]) / step, (f[2] - f[0]) / step, (f[3] - f[0]) / step};
      const double g2 = g[0] * g[0] + g[1] * g[1] + g[2] * g[2];
      if (!std::isfinite(f[0]) || !std::isfinite(g2) || !(g2 > 0.25)) return;  // a distance: |g| ~ 1
      const double d = f[0] - o.offset;
      for (int k = 0; k < 3; ++k) x[k] -= d * g[k] / g2;
      if (std::abs(d) < 1e-4 * o.h) break;
    }
    double m2 = 0.0;
    for (int k = 0; k < 3; ++k) m2 += (x[k] - start[k]) * (x[k] - start[k]);
    if (!(m2 <= o.largest_move * o.largest_move) || m2 < o.smallest_move * o.smallest_move) return;
    for (int k = 0; k < 3; ++k) move[v][k] = x[k] - start[k];
    wants[v] = 1;
  });
  std::vector<std::uint32_t> moving;
  for (std::uint32_t v = 0; v < all; ++v)
    if (wants[v]) moving.push_back(v);
  ParticlePullOptions guards;
  guards.inside_reach = o.inside_reach;
  guards.max_turn_degrees = o.max_turn_degrees;
  guards.max_fold_degrees = o.max_fold_degrees;
  const ParticlePullStats moved = move_vertices(mesh, moving, move, inside, guards, o.threads);
  stats.moved_vertices = moved.moved;
  stats.held_vertices = moved.held;
  return stats;
}

RimRefinementStats refine_rims(SurfaceMesh& mesh, const OrientedPoints& oriented,
                               std::span<const double> coordinates, std::span<const std::uint8_t> is_boundary,
                               const SurfaceOptions& options, double h) {
  const double cell = options.cell_size * options.rho;
  RimRefinementOptions r;
  r.curved_reach = options.rho;
  r.deviation = 0.06 * options.rho;
  r.largest_move = cell;  // the thin parts' envelope lies half a cell beyond their particles
  r.smallest_move = 0.1 * cell;
  r.h = h;
  r.offset = options.offset;
  r.clearance = 1.5 * options.rho;
  r.inside_reach = 0.6 * options.rho;
  r.threads = options.threads;
  std::vector<double> clear = oriented.sheets;
  clear.insert(clear.end(), oriented.lone.begin(), oriented.lone.end());
  for (const std::vector<double>& d : oriented.droplets) clear.insert(clear.end(), d.begin(), d.end());
  std::vector<double> inside;
  for (std::size_t i = 0; i < is_boundary.size(); ++i)
    if (!is_boundary[i]) inside.insert(inside.end(), &coordinates[3 * i], &coordinates[3 * i + 3]);
  return refine_rims(mesh, oriented.points, oriented.normals, clear, inside, r);
}

}  // namespace brink::surface
