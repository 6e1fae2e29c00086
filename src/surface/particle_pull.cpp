#include "surface/particle_pull.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "spatial/grid.hpp"
#include "spatial/triangle_nearest.hpp"
#include "spatial/vec.hpp"
#include "surface/crossing_triangles.hpp"
#include "surface/mesh_measures.hpp"
#include "surface/occupancy.hpp"
#include "surface/sheets.hpp"
#include "surface/vertex_rings.hpp"

namespace brink::surface {
namespace {

using P3 = std::array<double, 3>;
constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
// Feet that pull by less than this many widths move no vertex of their own (see round()).
constexpr double kStill = 0.05;
// A foot pulls a vertex only where their normals lie within 60 degrees: a thin part's other side does
// not. (On the test box, its edges come within 0.08 rho of the mesh; with 37 degrees, 0.22 rho: the
// edges' particles then pull the chamfer's vertices only.)
constexpr double kFacing = 0.5;

class Puller {
 public:
  Puller(SurfaceMesh& mesh, const ParticlePullOptions& o, int threads)
      : m_(mesh), o_(o), threads_(threads), rings_(mesh) {
    const std::size_t nv = mesh.vertex_count();
    // A foot is the nearest point on the triangles of the particle's nearest vertex (rings_).
    origin_ = position(0);
    for (std::size_t v = 0; v < nv; ++v)
      for (int k = 0; k < 3; ++k) origin_[k] = std::min(origin_[k], mesh.vertices[3 * v + k]);
  }

  // One round; false when nothing moved.
  bool round(std::span<const double> points, std::size_t first_near, const SparseGrid<3>& all,
             ParticlePullStats& stats, std::vector<P3>& start_normals, std::vector<double>& start_sines) {
    const std::size_t nv = m_.vertex_count(), nt = m_.triangle_count();
    if (start_normals.empty()) {
      start_normals.resize(nt), start_sines.resize(nt);
      for (std::size_t t = 0; t < nt; ++t)
        start_normals[t] = unit(face_normal(t)), start_sines[t] = sine_of(t);
    }
    SparseGrid<3> vertices;
    vertices.build(std::span<const double>(m_.vertices), origin_, o_.reach, threads_);
    // Feet, in the points' order: where on the mesh each point's offset applies.
    const std::size_t n = points.size() / 3;
    std::vector<P3> foot(n), offset(n), normal(n);
    std::vector<std::uint8_t> used(n, 0);
#pragma omp parallel for schedule(dynamic, 256) num_threads(threads_)
    for (std::size_t i = 0; i < n; ++i) {
      const P3 p = {points[3 * i], points[3 * i + 1], points[3 * i + 2]};
      const double reach = i < first_near ? o_.reach : o_.near_reach;
      double best = reach * reach;
      std::uint32_t nearest = std::numeric_limits<std::uint32_t>::max();
      vertices.for_each_within(p - origin_, reach, [&](std::uint32_t s, double d2) {
        const std::uint32_t v = vertices.input_index(s);
        if (d2 < best || (d2 == best && v < nearest)) best = d2, nearest = v;
      });
      if (nearest == std::numeric_limits<std::uint32_t>::max()) continue;
      double d2 = std::numeric_limits<double>::infinity();
      for (std::uint32_t r = rings_.first[nearest]; r < rings_.first[nearest + 1]; ++r) {
        const std::uint32_t t = rings_.ring[r];
        const std::uint32_t* c = &m_.triangles[3 * std::size_t(t)];
        const P3 q = nearest_on_triangle(p, position(c[0]), position(c[1]), position(c[2])).point;
        const double e2 = dot(p - q, p - q);
        if (e2 < d2) d2 = e2, foot[i] = q, normal[i] = unit(face_normal(t));
      }
      if (!(d2 <= reach * reach)) continue;
      offset[i] = p - foot[i];
      used[i] = 1;
    }
    std::vector<P3> feet;
    std::vector<std::uint32_t> of;
    for (std::uint32_t i = 0; i < n; ++i)
      if (used[i]) feet.push_back(foot[i] - origin_), of.push_back(i);
    if (feet.empty()) return false;
    SparseGrid<3> grid;
    grid.build(std::span<const Vec<3>>(feet), Vec<3>{}, 3.0 * o_.width, threads_);
    // An inward offset (height below the foot's plane) is cut to the median height of the feet near
    // it: a lone particle below the surface leaves it, an envelope beyond a whole part moves in.
    const std::size_t nf = feet.size();
    std::vector<P3> pull(nf);
    for (std::size_t f = 0; f < nf; ++f) pull[f] = offset[of[f]];
    std::vector<double> height(nf);
    for (std::size_t f = 0; f < nf; ++f) height[f] = dot(offset[of[f]], normal[of[f]]);
    SparseGrid<3> near;
    near.build(std::span<const Vec<3>>(feet), Vec<3>{}, o_.median_radius, threads_);
#pragma omp parallel for schedule(dynamic, 256) num_threads(threads_)
    for (std::size_t f = 0; f < nf; ++f) {
      if (!(height[f] < 0.0)) continue;
      const std::uint32_t i = of[f];
      const P3 p = {points[3 * i] - origin_[0], points[3 * i + 1] - origin_[1],
                    points[3 * i + 2] - origin_[2]};
      if (i < first_near && o_.exposure_reach > 0.0 && exposed(all, p, normal[i], o_.exposure_reach))
        continue;  // on the surface
      std::vector<double> h;
      near.for_each_within(feet[f], o_.median_radius,
                           [&](std::uint32_t s, double) { h.push_back(height[near.input_index(s)]); });
      std::nth_element(h.begin(), h.begin() + static_cast<std::ptrdiff_t>(h.size() / 2), h.end());
      const double kept = std::max(height[f], std::min(0.0, h[h.size() / 2]));
      const double scale = kept / height[f];
      for (int k = 0; k < 3; ++k) pull[f][k] *= scale;
    }
    // Each vertex's move: the Gaussian-weighted mean of the offsets of the feet near it that face its
    // way (a thin part's other side does not pull it).
    // Only vertices near a foot that pulls by more than kStill widths move: elsewhere the mean is
    // smaller than that (on the 113K bunny, most feet are within a hundredth of rho of the particle).
    std::vector<std::uint8_t> near_active(nv, 0);
    for (std::size_t f = 0; f < nf; ++f)  // few pull: their vertices are found from them
      if (dot(pull[f], pull[f]) > kStill * kStill * o_.width * o_.width)
        vertices.for_each_within(feet[f], 3.0 * o_.width,
                                 [&](std::uint32_t s, double) { near_active[vertices.input_index(s)] = 1; });
    std::vector<std::uint32_t> candidates;
    for (std::uint32_t v = 0; v < nv; ++v)
      if (near_active[v]) candidates.push_back(v);
    if (candidates.empty()) return false;
    const std::vector<P3> vnormal = vertex_normals();
    std::vector<P3> move(nv, P3{0.0, 0.0, 0.0});
    const double inv_w2 = 1.0 / (o_.width * o_.width);
#pragma omp parallel for schedule(dynamic, 256) num_threads(threads_)
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      const std::uint32_t v = candidates[c];
      double sw = 0.0;
      P3 sum = {0.0, 0.0, 0.0};
      grid.for_each_within(position(v) - origin_, 3.0 * o_.width, [&](std::uint32_t s, double d2) {
        const std::uint32_t f = grid.input_index(s);
        if (dot(normal[of[f]], vnormal[v]) < kFacing) return;
        const double w = std::exp(-d2 * inv_w2);
        sw += w;
        for (int k = 0; k < 3; ++k) sum[k] += w * pull[f][k];
      });
      if (sw > 0.0) move[v] = {sum[0] / sw, sum[1] / sw, sum[2] / sw};
    }
    return apply(candidates, move, stats, start_normals, start_sines);
  }

  // Notes the particles of `inside` that lie inside the mesh within `reach` of a vertex, each with its
  // nearest vertex: apply() refuses a move that leaves one outside.
  void watch(std::span<const double> inside, double reach) {
    SparseGrid<3> vertices;
    vertices.build(std::span<const double>(m_.vertices), origin_, reach, threads_);
    const std::size_t n = inside.size() / 3;
    std::vector<std::uint32_t> nearest(n, kNone);
#pragma omp parallel for schedule(dynamic, 1024) num_threads(threads_)
    for (std::size_t i = 0; i < n; ++i) {
      const P3 p = {inside[3 * i], inside[3 * i + 1], inside[3 * i + 2]};
      double best = reach * reach;
      std::uint32_t v = kNone;
      vertices.for_each_within(p - origin_, reach, [&](std::uint32_t s, double d2) {
        const std::uint32_t u = vertices.input_index(s);
        if (d2 < best || (d2 == best && u < v)) best = d2, v = u;
      });
      if (v != kNone && side(p, v) < 0.0) nearest[i] = v;
    }
    for (std::size_t i = 0; i < n; ++i)
      if (nearest[i] != kNone)
        watched_.push_back({inside[3 * i], inside[3 * i + 1], inside[3 * i + 2]}),
            watched_vertex_.push_back(nearest[i]);
  }

  const P3& origin() const {
    return origin_;
  }

  // The moves given (by vertex), under the guards of apply(), in one go.
  bool move(const std::vector<std::uint32_t>& moving, const std::vector<P3>& move, ParticlePullStats& stats) {
    std::vector<P3> start_normals(m_.triangle_count());
    std::vector<double> start_sines(m_.triangle_count());
    for (std::size_t t = 0; t < m_.triangle_count(); ++t)
      start_normals[t] = unit(face_normal(t)), start_sines[t] = sine_of(t);
    return apply(moving, move, stats, start_normals, start_sines);
  }

 private:
  P3 position(std::uint32_t v) const {
    const double* p = &m_.vertices[3 * std::size_t(v)];
    return {p[0], p[1], p[2]};
  }
  P3 face_normal(std::size_t t) const {
    const std::uint32_t* c = &m_.triangles[3 * t];
    const P3 a = position(c[0]);
    return cross(position(c[1]) - a, position(c[2]) - a);
  }
  double sine_of(std::size_t t) const {
    const std::uint32_t* c = &m_.triangles[3 * t];
    return smallest_sine(position(c[0]), position(c[1]), position(c[2]));
  }
  // The height of p over the mesh at its nearest point on the triangles round vertex v (along that
  // triangle's normal): negative inside.
  double side(const P3& p, std::uint32_t v) const {
    double d2 = std::numeric_limits<double>::infinity(), height = 0.0;
    for (std::uint32_t r = rings_.first[v]; r < rings_.first[v + 1]; ++r) {
      const std::uint32_t* c = &m_.triangles[3 * std::size_t(rings_.ring[r])];
      const P3 q = nearest_on_triangle(p, position(c[0]), position(c[1]), position(c[2])).point;
      const double e2 = dot(p - q, p - q);
      if (e2 < d2) d2 = e2, height = dot(p - q, unit(face_normal(rings_.ring[r])));
    }
    return height;
  }
  std::vector<P3> vertex_normals() const {
    std::vector<P3> out(m_.vertex_count(), P3{0.0, 0.0, 0.0});
    for (std::size_t t = 0; t < m_.triangle_count(); ++t) {
      const P3 n = face_normal(t);
      for (int k = 0; k < 3; ++k)
        for (int i = 0; i < 3; ++i) out[m_.triangles[3 * t + k]][i] += n[i];
    }
    for (P3& n : out) n = unit(n);
    return out;
  }

  // Moves every vertex by its share of `move`, halving the share of the vertices of a triangle that a
  // guard refuses (8 times, then none).
  bool apply(const std::vector<std::uint32_t>& moving, const std::vector<P3>& move, ParticlePullStats& stats,
             const std::vector<P3>& start_normals, const std::vector<double>& start_sines) {
    std::vector<double> share(moving.size(), 1.0);
    std::vector<P3> from(moving.size());
    for (std::size_t i = 0; i < moving.size(); ++i) from[i] = position(moving[i]);
    std::vector<std::uint32_t> index(m_.vertex_count(), kNone);  // vertex -> its place in `moving`
    for (std::size_t i = 0; i < moving.size(); ++i) index[moving[i]] = static_cast<std::uint32_t>(i);
    std::vector<std::uint32_t> live;  // the triangles on a moving vertex, in order (marked, not sorted)
    {
      std::vector<std::uint8_t> on(m_.triangle_count(), 0);
      for (const std::uint32_t v : moving)
        for (std::uint32_t r = rings_.first[v]; r < rings_.first[v + 1]; ++r) on[rings_.ring[r]] = 1;
      for (std::uint32_t t = 0; t < m_.triangle_count(); ++t)
        if (on[t]) live.push_back(t);
    }
    std::vector<std::uint8_t> held(moving.size(), 0);
    std::vector<double> tested(moving.size(), 0.0);  // each vertex's share at the last crossing test
    const double turn = std::cos(o_.max_turn_degrees * M_PI / 180.0);
    const double sine = std::sin(o_.min_angle_degrees * M_PI / 180.0);
    const double fold = o_.max_fold_degrees > 0.0 ? std::cos(o_.max_fold_degrees * M_PI / 180.0) : -2.0;
    // Halved 8 times, then dropped; dropping one vertex's move can bend a triangle next to it, so the
    // drops go on until none is refused (each pass drops at least one more: at the end, none moves).
    for (int attempt = 0;; ++attempt) {
      for (std::size_t i = 0; i < moving.size(); ++i)
        for (int k = 0; k < 3; ++k)
          m_.vertices[3 * std::size_t(moving[i]) + k] = from[i][k] + share[i] * move[moving[i]][k];
      std::vector<std::uint8_t> bad(live.size(), 0);
#pragma omp parallel for schedule(static) num_threads(threads_)
      for (std::size_t i = 0; i < live.size(); ++i) {
        const std::uint32_t t = live[i];
        const double s = sine_of(t);
        const P3 n = unit(face_normal(t));
        bad[i] = dot(n, start_normals[t]) < turn || (s < sine && s < start_sines[t]);
        // A fold with a neighbour sharper than max_fold_degrees (and than it was): two triangles
        // that nearly fold onto each other overlap for Open3D's test. Off for the pull.
        for (int e = 0; e < 3 && fold > -1.0 && !bad[i]; ++e) {
          const std::uint32_t u = rings_.across(m_, t, e);
          if (u == t) continue;
          const double now = dot(n, unit(face_normal(u)));
          bad[i] = now < fold && now < dot(start_normals[t], start_normals[u]);
        }
      }
      // Crossings once the shapes pass: a crossing drops its triangles' moves at once.
      // After the first, only the triangles whose corners moved since the last test are tested.
      const bool shapes = std::find(bad.begin(), bad.end(), 1) != bad.end();
      if (!shapes) {
        std::vector<std::uint8_t> check(live.size(), 0);
        for (std::size_t i = 0; i < live.size(); ++i)
          for (int k = 0; k < 3; ++k) {
            const std::uint32_t j = index[m_.triangles[3 * std::size_t(live[i]) + k]];
            check[i] = check[i] || (j != kNone && tested[j] != share[j]);
          }
        for (std::size_t j = 0; j < moving.size(); ++j) tested[j] = share[j];
        std::vector<std::uint32_t> tested_triangles, at;
        for (std::size_t i = 0; i < live.size(); ++i)
          if (check[i]) tested_triangles.push_back(live[i]), at.push_back(static_cast<std::uint32_t>(i));
        std::vector<std::uint8_t> crossing(tested_triangles.size(), 0);
        std::vector<std::uint32_t> partner(tested_triangles.size(), kNone);
        mark_crossing_triangles(m_, tested_triangles, crossing, threads_, partner);
        // Both of a crossing pair: the one tested may be back where it started already, its partner
        // (not tested: its corners had not moved since) the one whose move made the crossing.
        for (std::size_t k = 0; k < at.size(); ++k) {
          bad[at[k]] = bad[at[k]] || crossing[k];
          if (partner[k] == kNone) continue;
          const auto it = std::lower_bound(live.begin(), live.end(), partner[k]);
          if (it != live.end() && *it == partner[k]) bad[static_cast<std::size_t>(it - live.begin())] = 1;
        }
        // The watched particles left outside: the moves round their nearest vertex are dropped.
        std::vector<std::uint8_t> out(watched_.size(), 0);
#pragma omp parallel for schedule(dynamic, 1024) num_threads(threads_)
        for (std::size_t w = 0; w < watched_.size(); ++w) {
          const std::uint32_t v = watched_vertex_[w];
          bool touched = false;
          for (std::uint32_t r = rings_.first[v]; r < rings_.first[v + 1] && !touched; ++r)
            for (int k = 0; k < 3; ++k)
              touched = touched || index[m_.triangles[3 * std::size_t(rings_.ring[r]) + k]] != kNone;
          out[w] = touched && side(watched_[w], v) > 0.0;
        }
        for (std::size_t w = 0; w < watched_.size(); ++w) {
          if (!out[w]) continue;
          const std::uint32_t v = watched_vertex_[w];
          for (std::uint32_t r = rings_.first[v]; r < rings_.first[v + 1]; ++r) {
            const auto it = std::lower_bound(live.begin(), live.end(), rings_.ring[r]);
            if (it != live.end() && *it == rings_.ring[r])
              bad[static_cast<std::size_t>(it - live.begin())] = 1;
          }
          ++stats.kept_inside;
        }
      }
      bool any = false;
      for (std::size_t i = 0; i < live.size(); ++i) {
        if (!bad[i]) continue;
        for (int k = 0; k < 3; ++k) {
          const std::uint32_t j = index[m_.triangles[3 * std::size_t(live[i]) + k]];
          if (j == kNone || share[j] == 0.0) continue;
          share[j] = attempt >= 8 || !shapes ? 0.0 : 0.5 * share[j];
          held[j] = 1;
          any = true;
        }
      }
      if (!any) break;
    }
    bool moved = false;
    for (std::size_t i = 0; i < moving.size(); ++i) {
      moved = moved || (share[i] > 0.0 && dot(move[moving[i]], move[moving[i]]) > 0.0);
      stats.held += held[i];
    }
    return moved;
  }

  SurfaceMesh& m_;
  const ParticlePullOptions& o_;
  int threads_;
  VertexRings rings_;        // each vertex's triangles
  std::vector<P3> watched_;  // inside particles that must stay inside (watch()), and their nearest vertices
  std::vector<std::uint32_t> watched_vertex_;
  P3 origin_{};
};

}  // namespace

ParticlePullStats pull_to_particles(SurfaceMesh& mesh, const PullPoints& pulling,
                                    const ParticlePullOptions& options, int threads) {
  ParticlePullStats stats;
  if (mesh.triangle_count() == 0 || pulling.surface.empty() || !(options.width > 0.0) ||
      !(options.reach > options.width / 3.0) || !(options.median_radius > 0.0))
    return stats;
  std::vector<double> points = pulling.surface;
  points.insert(points.end(), pulling.near.begin(), pulling.near.end());
  const std::size_t first_near = pulling.surface.size() / 3;
  const int team = threads > 0 ? threads : omp_get_max_threads();
  const std::vector<double> start = mesh.vertices;
  Puller puller(mesh, options, team);
  SparseGrid<3> all;  // every particle, for the exposure test
  if (options.exposure_reach > 0.0) all.build(pulling.all, puller.origin(), options.exposure_reach, team);
  if (options.inside_reach > 0.0)  // every unflagged particle: inside before the pull, inside after
    for (const std::vector<double>* unflagged : {&pulling.near, &pulling.inside})
      puller.watch(*unflagged, options.inside_reach);
  std::vector<P3> start_normals;
  std::vector<double> start_sines;
  for (int r = 0; r < options.rounds; ++r)
    if (!puller.round(points, first_near, all, stats, start_normals, start_sines)) break;
  stats.largest_move = 0.0;
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    double d2 = 0.0;
    for (int k = 0; k < 3; ++k)
      d2 += (mesh.vertices[3 * v + k] - start[3 * v + k]) * (mesh.vertices[3 * v + k] - start[3 * v + k]);
    if (d2 > 0.0) ++stats.moved, stats.largest_move = std::max(stats.largest_move, std::sqrt(d2));
  }
  return stats;
}

ParticlePullStats move_vertices(SurfaceMesh& mesh, const std::vector<std::uint32_t>& moving,
                                const std::vector<std::array<double, 3>>& move,
                                std::span<const double> inside, const ParticlePullOptions& options,
                                int threads) {
  ParticlePullStats stats;
  if (moving.empty()) return stats;
  const int team = threads > 0 ? threads : omp_get_max_threads();
  // The guards run on the triangles that a moved one can reach (a corner within the largest move, two
  // of the longest edge and the inside points' reach of a moving vertex), not the whole mesh: the
  // crossing test's grid and the triangles' start shapes then cost what the moves touch.
  double longest2 = 0.0, farthest2 = 0.0;
#pragma omp parallel for schedule(static) reduction(max : longest2) num_threads(team)
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k) {
      const double* a = &mesh.vertices[3 * std::size_t(mesh.triangles[3 * t + k])];
      const double* b = &mesh.vertices[3 * std::size_t(mesh.triangles[3 * t + (k + 1) % 3])];
      longest2 = std::max(longest2, (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                                        (a[2] - b[2]) * (a[2] - b[2]));
    }
  for (const std::uint32_t v : moving) farthest2 = std::max(farthest2, dot(move[v], move[v]));
  // A triangle that a moved one crosses has its corners within the move and two edges of a moving
  // vertex; an inside point's nearest vertex, within inside_reach of it, within twice that and an edge.
  const double longest = std::sqrt(longest2);
  const double reach = std::max(std::sqrt(farthest2) + 2.0 * longest, 2.0 * options.inside_reach + longest);
  const Occupancy movers(mesh.vertices, moving, reach);
  const std::size_t nv = mesh.vertex_count();
  std::vector<std::uint8_t> near(nv, 0);
#pragma omp parallel for schedule(static) num_threads(team)
  for (std::size_t v = 0; v < nv; ++v) near[v] = movers.near(&mesh.vertices[3 * v]);
  // The part: those triangles, in order, and their vertices, renumbered in order.
  std::vector<std::uint32_t> triangles, global;
  for (std::uint32_t t = 0; t < mesh.triangle_count(); ++t) {
    const std::uint32_t* c = &mesh.triangles[3 * std::size_t(t)];
    if (!near[c[0]] && !near[c[1]] && !near[c[2]]) continue;
    triangles.push_back(t);
    for (int k = 0; k < 3; ++k) global.push_back(c[k]);
  }
  std::sort(global.begin(), global.end());
  global.erase(std::unique(global.begin(), global.end()), global.end());
  std::vector<std::uint32_t> local(nv, kNone);
  SurfaceMesh part;
  for (std::size_t i = 0; i < global.size(); ++i) {
    local[global[i]] = static_cast<std::uint32_t>(i);
    part.vertices.insert(part.vertices.end(), &mesh.vertices[3 * std::size_t(global[i])],
                         &mesh.vertices[3 * std::size_t(global[i]) + 3]);
  }
  for (const std::uint32_t t : triangles)
    for (int k = 0; k < 3; ++k) part.triangles.push_back(local[mesh.triangles[3 * std::size_t(t) + k]]);
  std::vector<std::uint32_t> part_moving;
  std::vector<P3> part_move(global.size(), P3{0.0, 0.0, 0.0});
  for (const std::uint32_t v : moving) part_moving.push_back(local[v]), part_move[local[v]] = move[v];
  // The inside points that can matter: within the reach of a moving vertex.
  std::vector<double> watched;
  if (options.inside_reach > 0.0)
    for (std::size_t i = 0; i < inside.size() / 3; ++i) {
      if (movers.near(&inside[3 * i])) watched.insert(watched.end(), &inside[3 * i], &inside[3 * i + 3]);
    }
  Puller puller(part, options, team);
  if (options.inside_reach > 0.0) puller.watch(watched, options.inside_reach);
  puller.move(part_moving, part_move, stats);
  for (const std::uint32_t v : moving) {
    const double* p = &part.vertices[3 * std::size_t(local[v])];
    double d2 = 0.0;
    for (int k = 0; k < 3; ++k) d2 += (p[k] - mesh.vertices[3 * v + k]) * (p[k] - mesh.vertices[3 * v + k]);
    if (d2 > 0.0) ++stats.moved, stats.largest_move = std::max(stats.largest_move, std::sqrt(d2));
    for (int k = 0; k < 3; ++k) mesh.vertices[3 * v + k] = p[k];
  }
  return stats;
}

ParticlePullStats pull_to_particles(SurfaceMesh& mesh, std::span<const double> coordinates,
                                    std::span<const std::uint8_t> is_boundary,
                                    std::span<const std::uint8_t> sheet,
                                    const std::vector<std::vector<std::uint32_t>>& droplets,
                                    const SurfaceOptions& options) {
  if (!options.particle_pull || is_boundary.empty()) return {};
  const PullPoints pulling =
      pull_points(coordinates, is_boundary, sheet, droplets, 0.5 * options.rho, options.threads);
  const ParticlePullOptions o{.width = 0.35 * options.rho,
                              .reach = 0.6 * options.rho,
                              .near_reach = 0.5 * options.rho,
                              .median_radius = 0.8 * options.rho,
                              .exposure_reach = 1.0 * options.rho,
                              .inside_reach = 0.6 * options.rho};
  return pull_to_particles(mesh, pulling, o, options.threads);
}

}  // namespace brink::surface
