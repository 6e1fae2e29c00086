#include "surface/sliver_removal.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <iterator>
#include <numeric>
#include <optional>
#include <span>
#include <unordered_map>
#include <utility>
#include <vector>

#include "surface/crease_point.hpp"
#include "surface/crossing_guard.hpp"
#include "surface/crossing_triangles.hpp"
#include "surface/cycle_cut.hpp"
#include "surface/edit_mesh.hpp"
#include "surface/handle_sources.hpp"
#include "surface/mesh_measures.hpp"
#include "surface/mesh_repair.hpp"
#include "surface/triangle_crossing.hpp"
#include "surface/union_find.hpp"

namespace brink::surface {
namespace {

using P3 = std::array<double, 3>;

P3 minus(const P3& a, const P3& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
double dot(const P3& a, const P3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
double squared(const P3& a, const P3& b) {
  const P3 d = minus(a, b);
  return dot(d, d);
}
double length(const P3& a) {
  return std::sqrt(dot(a, a));
}
// Twice the area, along the right-hand normal.
P3 normal(const P3& a, const P3& b, const P3& c) {
  return cross(minus(b, a), minus(c, a));
}
// The sine of the smallest angle of triangle abc (0 for a degenerate one): twice the area over the
// two edges beside it, the longer two.
double smallest_sine(const P3& a, const P3& b, const P3& c) {
  std::array<double, 3> l2 = {squared(a, b), squared(b, c), squared(c, a)};
  std::sort(l2.begin(), l2.end());
  return l2[1] * l2[2] > 0.0 ? length(normal(a, b, c)) / std::sqrt(l2[1] * l2[2]) : 0.0;
}

// Normals of the new triangles must stay within this of the region's mean normal, and a flip's two
// new triangles within kFlipPlanar of each other (both as cosines): the surface keeps its shape.
constexpr double kCollapseFacing = 0.34;  // 70 degrees
constexpr double kCollapseTurn = 0.5;     // or turned by less than 60 degrees
constexpr double kFlipPlanar = 0.766;     // 40 degrees
// Flips are tried on triangles whose smallest angle is below kFlipBelow or whose largest is above
// kFlipAbove (radians): slivers, and the caps that would turn over when a neighbouring edge collapses.
constexpr double kFlipBelow = 10.0 * M_PI / 180.0, kFlipAbove = 120.0 * M_PI / 180.0;
// A needle: a triangle whose smallest angle is below this (radians); its shortest edge is collapsed
// up to remove_slivers' needle_edge.
constexpr double kNeedle = 6.0 * M_PI / 180.0;
constexpr int kRounds = 8;
// The fewest candidate edits that run() spreads over the threads.
constexpr std::size_t kParallelEdits = 2048;
// The cycles round a tunnel or a handle that the search beyond three edges cuts are up to this many
// times tunnel_perimeter (7.2 cells, 1.15 rho across at the default cell): the dam break's two
// handles (at t = 0.4) closed at 1.5, not at 1.2.
constexpr double kHandleOverTunnel = 1.6;
// Only components with at most this many handles are searched: a ball-like body with a few tunnels
// the grid made, not a perforated sheet (Enright's at t = 1.5 has 155; its search took 2.3 s of a 20K
// frame).
constexpr long long kMostHandles = 16;
// The handle search starts only near where some vertex's triangles turn by more than this (radians;
// handle_sources.hpp). On the 1.9M Enright frame at t = 1.5, 45 degrees leaves 88K sources of 1.24M
// vertices (30: 323K; the disks' heap pops 24.2M -> 6.7M) and a mesh as good by every figure (the same
// counts, Euler and minimum angle); the PySPH dam breaks' handles (tubes up to 1.7 cells across) were
// found alike at 30 to 90 degrees, and every other frame checked kept its mesh to the byte but one
// (dam break t = 1.0: 4 triangles more, the same Euler 2 and minimum angle).
constexpr double kHandleBend = 45.0 * M_PI / 180.0;
// The edits run block by block (cubes of SliverOptions::block), in parallel: an edit goes ahead in
// its block's pass only when every vertex it reads or writes belongs to that block (by the vertex's
// first position), else it waits for the sequential pass after all blocks. A block's edits see only
// its own vertices, which no other block changes, so the mesh does not depend on the thread count.
enum class Edit { done, refused, deferred };

// What one thread works with: the block whose edits it makes (kSequential: the pass after the
// blocks, which may touch any vertex), its buffers, and the triangles its edits changed.
constexpr std::uint32_t kSequential = UINT32_MAX;
struct Work {
  std::uint32_t block = kSequential;
  std::vector<std::uint32_t> tu, tv, ta, nu, nv, na, merged, around, ring, list;
  std::vector<std::array<P3, 3>> star;        // a crease's collapse: the star's triangles before it
  std::vector<std::pair<P3, double>> before;  // a collapse: each merged triangle's normal and its length
  std::vector<std::uint32_t> changed;  // in a block's pass: the vertices round whose edits to mark after
  std::vector<std::uint32_t> to_collapse, to_flip;  // and then their triangles it marked first
  std::uint32_t arena() const { return block == kSequential ? 0 : block + 1; }
};

class Remover {
 public:
  // `checked`: empty, or per vertex whether the edits round it are checked (remove_slivers' start
  // again, where a sliver there also keeps its direction).
  Remover(SurfaceMesh& mesh, const SliverOptions& options, std::span<const std::uint8_t> checked)
      : owner_(owners(mesh, options.block, blocks_)),
        e_(mesh, blocks_),
        guard_(e_, options.tunnel_perimeter / kContourTunnelPerimeter),
        cutter_(e_, owner_, guard_),
        options_(options),
        checked_(checked),
        edited_(sized_with_room<std::uint8_t>(mesh.triangle_count(), 0)),
        // every triangle, by its mark alone (unlisted)
        in_collapse_(sized_with_room<std::uint8_t>(mesh.triangle_count(), 1)),
        in_flip_(sized_with_room<std::uint8_t>(mesh.triangle_count(), 1)),
        work_(static_cast<std::size_t>(std::max(1, options.threads))),
        dirty_(sized_with_room<std::uint8_t>(mesh.vertex_count(), 0)) {}

  // Collapses edge uv at one end (else its midpoint) when that keeps the surface a closed manifold
  // facing the same way.
  Edit collapse(Work& w, std::uint32_t u, std::uint32_t v, double needle) {
    if (!mine(w, u) || !mine(w, v) || (guarded_ && w.block != kSequential)) return Edit::deferred;
    e_.triangles_of(u, w.tu);
    e_.triangles_of(v, w.tv);
    if (!mine(w, w.tu) || !mine(w, w.tv)) return Edit::deferred;
    const P3 pu = e_.position(u), pv = e_.position(v);
    if (!(squared(pu, pv) < needle)) return Edit::refused;
    std::uint32_t shared[2], count = 0;
    for (const std::uint32_t t : w.tu)
      if (e_.has(t, v)) {
        if (count == 2) return Edit::refused;
        shared[count++] = t;
      }
    if (count != 2) return Edit::refused;
    const std::uint32_t a = third(shared[0], u, v), b = third(shared[1], u, v);
    if (a == b) return Edit::refused;
    // The link condition: u and v have no common neighbour but a and b (else a handle or a fin closes).
    const Link link = link_of(w, u, v);
    if (link.common > 2 && options_.tunnel_perimeter > 0.0) {
      // A third common neighbour x: the cycle u v x runs round a tunnel or a neck too thin for the
      // grid; cut it there (the edge is tried again once the triangles around are looked at anew).
      if (w.block != kSequential) return Edit::deferred;
      e_.neighbours(u, w.tu, w.nu);  // sorted: the cycles are tried in vertex order
      e_.neighbours(v, w.tv, w.nv);
      std::vector<std::uint32_t> others;
      std::set_intersection(w.nu.begin(), w.nu.end(), w.nv.begin(), w.nv.end(), std::back_inserter(others));
      for (const std::uint32_t x : others)
        if (x != a && x != b && cut_cycle(w, u, v, x)) break;
      return Edit::refused;
    }
    if (link.common != 2 || link.degrees < 7) return Edit::refused;  // the merged vertex keeps 3
    for (const std::uint32_t apex : {a, b}) {                        // each apex loses one
      e_.triangles_of(apex, w.ta);
      if (w.ta.size() == 3 && options_.tunnel_perimeter > 0.0) {
        // An apex on three triangles: its ring is a cycle that is no triangle (else the mesh is a
        // tetrahedron); cut_cycle replaces the apex's three triangles by one.
        if (w.block != kSequential) return Edit::deferred;
        e_.neighbours(apex, w.ta, w.na);
        if (w.na.size() == 3) cut_cycle(w, w.na[0], w.na[1], w.na[2]);
        return Edit::refused;
      }
      if (w.ta.size() < 4) return Edit::refused;
    }
    // The star's mean normal (area weighted), then every remaining triangle's new one against it.
    P3 mean = {0, 0, 0};
    w.merged.clear();
    w.before.clear();  // each merged triangle's normal, which every placement below compares with
    for (const std::vector<std::uint32_t>* list : {&w.tu, &w.tv})
      for (const std::uint32_t t : *list) {
        if (list == &w.tv && e_.has(t, u)) continue;  // counted with u's
        const P3 n = normal(e_.position(e_.triangle(t)[0]), e_.position(e_.triangle(t)[1]),
                            e_.position(e_.triangle(t)[2]));
        for (int k = 0; k < 3; ++k) mean[k] += n[k];
        if (t != shared[0] && t != shared[1]) w.merged.push_back(t), w.before.push_back({n, length(n)});
      }
    const double mean_length = length(mean);
    // Starting again in a checked region, a sliver keeps its direction too: one turned over there
    // stays folded where its own collapse is refused.
    const bool checked_star = is_checked(w.tu) || is_checked(w.tv);
    const bool is_needle = squared(pu, pv) >= limit_;
    bool plane_offsets = true;  // false: the turn checks only (a crease's collapse measures otherwise)
    auto acceptable = [&](const P3& p) {
      for (std::size_t i = 0; i < w.merged.size(); ++i) {
        const auto c = e_.corners_with(w.merged[i], u, v, p);
        const P3 n = normal(c[0], c[1], c[2]);
        const double l = length(n);
        // A triangle that is itself a sliver (an edge to collapse next) has no direction to keep.
        const bool sliver =
            std::min({squared(c[0], c[1]), squared(c[1], c[2]), squared(c[2], c[0])}) < limit_;
        if (sliver && !checked_star) continue;
        if (!(l > 0.0)) return false;
        // Facing the star's way, or at least not less than before (a crease's steep triangle) and
        // not turned over, or turned little.
        const auto& [before, before_length] = w.before[i];
        const double facing = dot(n, mean) / (l * mean_length);
        const double was = dot(before, mean) / (before_length * mean_length);
        const bool kept = dot(n, before) > kCollapseTurn * l * before_length;
        if (!(facing > kCollapseFacing || (facing >= was && dot(n, before) > 0.0) || kept)) return false;
        // A needle's edge: the surface stays within max_offset of where both ends were. (A short
        // edge moves it by less than its length.)
        if (is_needle && plane_offsets)
          for (const P3& q : {pu, pv})
            if (std::abs(dot(minus(q, p), n)) > options_.max_offset * l) return false;
      }
      return true;
    };
    // One end, else the other, else the midpoint: the ends lie on the contoured surface.
    const P3 mid = {(pu[0] + pv[0]) / 2, (pu[1] + pv[1]) / 2, (pu[2] + pv[2]) / 2};
    P3 p = pu;
    auto place = [&](std::initializer_list<P3> where, auto&& ok) {  // p: the first of `where` ok takes
      for (const P3& q : where)
        if (ok(q)) return p = q, true;
      return false;
    };
    bool placed = place({pu, pv, mid}, acceptable);
    // A needle across a crease: no end keeps every new triangle's plane within max_offset of both
    // ends, yet the surface may stay there, the crease kept. There the merged vertex may go to the
    // point nearest the star's planes (on the crease) too, and the test is the distance itself: each
    // end within max_offset of the new triangles, the new vertex within max_offset of the old ones (so
    // the surface moves less than under a short edge's collapse: no crossing test either).
    bool creased = false;
    if (!placed && is_needle && any_needle(shared)) {
      w.star.clear();
      for (const std::vector<std::uint32_t>* list : {&w.tu, &w.tv})
        for (const std::uint32_t t : *list)
          if (list == &w.tu || !e_.has(t, u)) {
            const std::uint32_t* x = e_.triangle(t);
            w.star.push_back({e_.position(x[0]), e_.position(x[1]), e_.position(x[2])});
          }
      const double bound = options_.max_offset * options_.max_offset;
      plane_offsets = false;
      auto stays = [&](const P3& q) {
        if (!acceptable(q)) return false;
        for (const P3& end : {pu, pv}) {
          double nearest = INFINITY;
          for (const std::uint32_t t : w.merged) {
            const auto c = e_.corners_with(t, u, v, q);
            nearest = std::min(nearest, crease::squared_distance(end, c[0], c[1], c[2]));
          }
          if (!(nearest <= bound)) return false;
        }
        double nearest = INFINITY;
        for (const auto& c : w.star)
          nearest = std::min(nearest, crease::squared_distance(q, c[0], c[1], c[2]));
        return nearest <= bound;
      };
      placed = creased = place({crease::quadric_point(w.star, mid), pu, pv, mid}, stays);
    }
    if (!placed) return Edit::refused;
    const bool checked = guarded_ || checked_star;
    if (checked && w.block != kSequential) return Edit::deferred;
    std::array<std::uint32_t, 6> was;  // the shared triangles' corners, to undo
    for (int k = 0; k < 3; ++k) was[k] = e_.triangle(shared[0])[k], was[3 + k] = e_.triangle(shared[1])[k];
    e_.move(u, p);
    for (const std::uint32_t t : w.tv)
      for (int k = 0; k < 3; ++k)
        if (e_.triangle(t)[k] == v) e_.triangle(t)[k] = u;
    e_.kill(shared[0]);
    e_.kill(shared[1]);
    e_.set_triangles(u, w.merged, w.arena());
    e_.clear_triangles(v);
    if (checked) {
      if (guard_.crosses(w.merged)) {  // undone: v's triangles get v back
        e_.move(u, pu);
        for (const std::uint32_t t : w.tv)
          for (int k = 0; k < 3; ++k)
            if (e_.triangle(t)[k] == u) e_.triangle(t)[k] = v;
        for (int k = 0; k < 3; ++k)
          e_.triangle(shared[0])[k] = was[k], e_.triangle(shared[1])[k] = was[3 + k];
        e_.revive(shared[0]);
        e_.revive(shared[1]);
        e_.set_triangles(u, w.tu, w.arena());
        e_.set_triangles(v, w.tv, w.arena());
        return Edit::refused;
      }
      guard_.insert(w.merged);
    }
    for (const std::uint32_t t : w.merged) edited_[t] = 1;
    changed_around(w, w.merged);
    creased_ += creased;
    return Edit::done;
  }

  // The common neighbours of u and v (on the triangles w.tu and w.tv), and u's neighbours and v's
  // (u and v among them) counted each, by marks per vertex, cleared after: the vertices are all the
  // block's (its edits are checked to be first), so no other thread marks them.
  struct Link {
    std::size_t common = 0, degrees = 0;  // degrees: u's neighbours and v's, both counted
  };
  Link link_of(Work& w, std::uint32_t u, std::uint32_t v) {
    if (mark_.size() < e_.vertex_count())
      resize_with_room<std::uint8_t>(mark_, e_.vertex_count(), 0);  // a cut's new vertices
    Link link;
    w.nu.clear();
    for (const std::uint32_t t : w.tu)
      for (int k = 0; k < 3; ++k)
        if (const std::uint32_t x = e_.triangle(t)[k]; x != u && mark_[x] == 0)
          mark_[x] = 1, w.nu.push_back(x);
    link.degrees = w.nu.size();
    for (const std::uint32_t t : w.tv)
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t x = e_.triangle(t)[k];
        if (x == v || mark_[x] >= 2) continue;  // v itself, or met already from v
        link.common += mark_[x] == 1;
        ++link.degrees;
        mark_[x] = mark_[x] == 1 ? 3 : 2;
        if (mark_[x] == 2) w.nu.push_back(x);
      }
    for (const std::uint32_t x : w.nu) mark_[x] = 0;
    return link;
  }

  // Whether either triangle is a needle (under kNeedle).
  bool any_needle(const std::uint32_t (&shared)[2]) const {
    for (const std::uint32_t t : shared) {
      const std::uint32_t* x = e_.triangle(t);
      if (smallest_sine(e_.position(x[0]), e_.position(x[1]), e_.position(x[2])) < needle_sine_) return true;
    }
    return false;
  }

  // Flips the edge from corner k of triangle t1 to the next corner when that raises the pair's
  // smallest angle and keeps them facing the same way, nearly in one plane.
  Edit flip(Work& w, std::uint32_t t1, int k) {
    const std::uint32_t u = e_.triangle(t1)[k], v = e_.triangle(t1)[(k + 1) % 3],
                        a = e_.triangle(t1)[(k + 2) % 3];
    if (!mine(w, u) || !mine(w, v) || !mine(w, a) || (guarded_ && w.block != kSequential))
      return Edit::deferred;
    e_.triangles_of(u, w.tu);
    std::uint32_t t2 = UINT32_MAX;
    for (const std::uint32_t t : w.tu)
      if (t != t1 && e_.has(t, v)) {
        if (t2 != UINT32_MAX) return Edit::refused;
        t2 = t;
      }
    if (t2 == UINT32_MAX) return Edit::refused;
    const std::uint32_t b = third(t2, u, v);
    if (!mine(w, b)) return Edit::deferred;
    if (a == b || w.tu.size() < 4) return Edit::refused;
    e_.triangles_of(v, w.tv);
    if (w.tv.size() < 4) return Edit::refused;
    e_.triangles_of(a, w.ta);
    for (const std::uint32_t t : w.ta)
      if (e_.has(t, b)) return Edit::refused;  // the new edge exists
    const P3 pu = e_.position(u), pv = e_.position(v), pa = e_.position(a), pb = e_.position(b);
    // Sines of the smallest angles (at most 60 degrees, so in their order).
    const double before = std::min(smallest_sine(pu, pv, pa), smallest_sine(pv, pu, pb));
    const double after = std::min(smallest_sine(pa, pu, pb), smallest_sine(pb, pv, pa));
    if (!(after > before)) return Edit::refused;
    const P3 n1 = normal(pa, pu, pb), n2 = normal(pb, pv, pa);
    const P3 o1 = normal(pu, pv, pa), o2 = normal(pv, pu, pb);
    const P3 mean = {o1[0] + o2[0], o1[1] + o2[1], o1[2] + o2[2]};
    const double l1 = length(n1), l2 = length(n2);
    if (dot(n1, mean) <= 0.0 || dot(n2, mean) <= 0.0 || dot(n1, n2) < kFlipPlanar * l1 * l2)
      return Edit::refused;
    const bool checked = guarded_ || is_checked(u) || is_checked(v) || is_checked(a) || is_checked(b);
    if (checked && w.block != kSequential) return Edit::deferred;
    std::uint32_t* x = e_.triangle(t1);
    std::uint32_t* y = e_.triangle(t2);
    const std::array<std::uint32_t, 6> was = {x[0], x[1], x[2], y[0], y[1], y[2]};
    x[0] = a, x[1] = u, x[2] = b;
    y[0] = b, y[1] = v, y[2] = a;
    const std::uint32_t pair[2] = {t1, t2};
    if (checked && guard_.crosses(pair)) {
      for (int k = 0; k < 3; ++k) x[k] = was[k], y[k] = was[3 + k];
      return Edit::refused;
    }
    if (checked) guard_.insert(pair);
    e_.drop_triangle(u, t2, w.arena(), w.list);
    e_.drop_triangle(v, t1, w.arena(), w.list);
    e_.add_triangle(a, t2, w.arena(), w.list);
    e_.add_triangle(b, t1, w.arena(), w.list);
    edited_[t1] = edited_[t2] = 1;
    changed_around(w, pair);
    return Edit::done;
  }

  // Collapses the edges shorter than short_edge, and the shortest edge of each needle (smallest angle
  // under kNeedle) when shorter than needle_edge, shortest first in each block; the triangles a
  // collapse changes are looked at again in the next round.
  std::size_t collapse_short(double short_edge, double needle_edge) {
    const double limit = short_edge * short_edge, needle = needle_edge * needle_edge;
    const double needle_sine = std::sin(kNeedle);
    limit_ = limit;
    struct Candidate {
      std::uint32_t block;
      double length2;
      std::uint32_t u, v;
      bool operator<(const Candidate& o) const {
        if (block != o.block) return block < o.block;
        return length2 != o.length2 ? length2 < o.length2 : std::pair(u, v) < std::pair(o.u, o.v);
      }
      bool operator==(const Candidate& o) const { return u == o.u && v == o.v; }
    };
    std::vector<Candidate> candidates;
    std::vector<std::uint32_t> look;
    std::size_t total = 0;
    for (int round = 0; round < kRounds && (!to_collapse_.empty() || unlisted_collapse_); ++round) {
      take(to_collapse_, in_collapse_, unlisted_collapse_, look);
      gather(look, candidates, [&](std::uint32_t t, std::vector<Candidate>& out) {
        if (!e_.alive(t)) return;
        const std::uint32_t* x = e_.triangle(t);
        // The edges first: the angle only where the shortest edge could be a needle's (most are not).
        const Edges ed = edges(t);
        for (int k = 0; k < 3; ++k)
          if (x[k] < x[(k + 1) % 3] && ed.length2[k] < limit)
            out.push_back({owner(x[k]), ed.length2[k], x[k], x[(k + 1) % 3]});
        const int k = ed.shortest;
        if (ed.length2[k] >= limit && ed.length2[k] < needle && shape(t).sine_smallest < needle_sine) {
          const std::uint32_t lo = std::min(x[k], x[(k + 1) % 3]), hi = std::max(x[k], x[(k + 1) % 3]);
          out.push_back({owner(lo), ed.length2[k], lo, hi});
        }
      });
      candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
      total += run(candidates, [&](Work& w, const Candidate& c) { return collapse(w, c.u, c.v, needle); });
    }
    return total;
  }

  // Flips an edge of each triangle with a small smallest angle or a large largest angle, the worst
  // first in each block; the triangles a flip changes are looked at again in the next round.
  std::size_t flip_caps() {
    const double below_sine = std::sin(kFlipBelow);
    struct Candidate {
      std::uint32_t block;
      double sine;
      std::uint32_t t;
      bool operator<(const Candidate& o) const {
        if (block != o.block) return block < o.block;
        return sine != o.sine ? sine < o.sine : t < o.t;
      }
    };
    std::vector<Candidate> candidates;
    std::vector<std::uint32_t> look;
    std::size_t total = 0;
    for (int round = 0; round < kRounds && (!to_flip_.empty() || unlisted_flip_); ++round) {
      take(to_flip_, in_flip_, unlisted_flip_, look);
      gather(look, candidates, [&](std::uint32_t t, std::vector<Candidate>& out) {
        if (!e_.alive(t) || !maybe_flip(t, below_sine)) return;
        const Shape sh = shape(t);
        if (sh.sine_smallest < below_sine || sh.cap)
          out.push_back({owner(e_.triangle(t)[0]), sh.sine_smallest, t});
      });
      total += run(candidates, [&](Work& w, const Candidate& c) {
        if (!e_.alive(c.t)) return Edit::refused;
        for (int k = 0; k < 3; ++k)
          if (!mine(w, e_.triangle(c.t)[k])) return Edit::deferred;
        // The longest edge (opposite the largest angle), then the others.
        const Shape sh = shape(c.t);
        std::array<int, 3> order = {0, 1, 2};
        std::sort(order.begin(), order.end(), [&](int a, int b) { return sh.length2[a] > sh.length2[b]; });
        for (const int k : order) {
          const Edit e = flip(w, c.t, k);
          if (e != Edit::refused) return e;
        }
        return Edit::refused;
      });
    }
    return total;
  }

  // Each vertex's component (its root in `sets`), and per root its Euler characteristic (2 where none).
  struct Components {
    UnionFind sets;
    std::vector<long long> euler;
    std::vector<std::uint8_t> used;  // vertices on a live triangle
  };
  Components components() {
    Components c{UnionFind(e_.vertex_count()), std::vector<long long>(e_.vertex_count(), 2),
                 std::vector<std::uint8_t>(e_.vertex_count(), 0)};
    for (std::uint32_t t = 0; t < e_.triangle_count(); ++t)
      if (e_.alive(t)) {
        const std::uint32_t* x = e_.triangle(t);
        c.sets.join(x[0], x[1]);
        c.sets.join(x[0], x[2]);
      }
    // Per root: V - E + F, with E = 3F / 2 on a closed mesh.
    std::vector<long long> vertices(e_.vertex_count(), 0), faces(e_.vertex_count(), 0);
    for (std::uint32_t t = 0; t < e_.triangle_count(); ++t)
      if (e_.alive(t)) {
        const std::uint32_t* x = e_.triangle(t);
        ++faces[c.sets.find(x[0])];
        for (int k = 0; k < 3; ++k)
          if (!c.used[x[k]]) c.used[x[k]] = 1, ++vertices[c.sets.find(x[k])];
      }
    for (std::uint32_t r = 0; r < e_.vertex_count(); ++r)
      if (faces[r] > 0) c.euler[r] = vertices[r] - faces[r] / 2;
    return c;
  }

  // Cuts the short cycles of more than three edges round the tunnels and handles of the components
  // whose Euler characteristic is below 2 (cycle_cut.hpp), in vertex order; returns the cuts.
  std::size_t cut_tunnels() {
    // The passes' lists give their memory back for the searches' arrays, which would otherwise take
    // fresh memory (36 MB at 1.9M particles; each list is empty, or about as long as what it holds).
    for (Work& w : work_)
      for (std::vector<std::uint32_t>* list : {&w.changed, &w.to_collapse, &w.to_flip}) list->shrink_to_fit();
    to_collapse_.shrink_to_fit();
    to_flip_.shrink_to_fit();
    Components c = components();
    std::vector<long long>& euler = c.euler;
    std::vector<std::uint32_t> sources, component;
    for (std::uint32_t v = 0; v < e_.vertex_count(); ++v) {
      const long long chi = euler[c.sets.find(v)];
      if (c.used[v] && chi < 2 && chi >= 2 - 2 * kMostHandles)
        sources.push_back(v), component.push_back(c.sets.find(v));
    }
    if (sources.empty()) return 0;
    const double perimeter = kHandleOverTunnel * options_.tunnel_perimeter;
    const std::vector<std::uint8_t> near = near_bends(e_, perimeter, kHandleBend);
    std::size_t kept = 0;
    for (std::size_t i = 0; i < sources.size(); ++i)
      if (near[sources[i]]) sources[kept] = sources[i], component[kept] = component[i], ++kept;
    sources.resize(kept), component.resize(kept);
    std::vector<std::uint32_t> caps;
    const std::size_t cuts = cutter_.cut_tunnels(sources, component, euler, perimeter, caps);
    grow();
    changed_around(work_[0], caps);
    cuts_ += cuts;
    guarded_ = guarded_ || cuts > 0;
    return cuts;
  }

  bool idle() const {
    return to_collapse_.empty() && to_flip_.empty() && !unlisted_collapse_ && !unlisted_flip_;
  }
  std::size_t cuts() const { return cuts_; }
  std::size_t widened() const { return widened_; }
  std::size_t creased() const { return creased_; }
  std::size_t deferred() const { return deferred_; }

  // The corners round the vertices where an edited triangle faces away from the mean of the
  // triangles round a corner of it (as at a film's rim too) and crosses another triangle round that
  // corner that shares only it (CGAL's exact test): a fold. Marching tetrahedra makes none.
  std::vector<std::uint32_t> folded(int threads) const {
    const std::size_t nt = e_.triangle_count();
    std::vector<P3> mean(e_.vertex_count(), P3{0, 0, 0});
    std::vector<std::uint32_t> suspects;
    for (std::uint32_t t = 0; t < nt; ++t) {
      if (!e_.alive(t)) continue;
      const std::uint32_t* x = e_.triangle(t);
      const P3 n = normal(e_.position(x[0]), e_.position(x[1]), e_.position(x[2]));
      for (int k = 0; k < 3; ++k)
        for (int d = 0; d < 3; ++d) mean[x[k]][d] += n[d];
    }
    for (std::uint32_t t = 0; t < nt; ++t) {
      if (!e_.alive(t) || !edited_[t]) continue;
      const std::uint32_t* x = e_.triangle(t);
      const P3 n = normal(e_.position(x[0]), e_.position(x[1]), e_.position(x[2]));
      for (int k = 0; k < 3; ++k)
        if (dot(n, mean[x[k]]) < 0.0) suspects.push_back(x[k]);
    }
    std::sort(suspects.begin(), suspects.end());
    suspects.erase(std::unique(suspects.begin(), suspects.end()), suspects.end());
    const auto count = static_cast<std::int64_t>(suspects.size());
    std::vector<std::vector<std::uint32_t>> found(static_cast<std::size_t>(std::max(1, threads)));
#pragma omp parallel num_threads(std::max(1, threads)) if (count > 256)
    {
      std::vector<std::uint32_t> star;
      std::vector<std::uint32_t>& out = found[static_cast<std::size_t>(omp_get_thread_num())];
#pragma omp for schedule(static)
      for (std::int64_t i = 0; i < count; ++i) {
        e_.triangles_of(suspects[static_cast<std::size_t>(i)], star);
        bool crossed = false;
        for (std::size_t a = 0; a < star.size() && !crossed; ++a)
          for (std::size_t b = a + 1; b < star.size() && !crossed; ++b) {
            const std::uint32_t *x = e_.triangle(star[a]), *y = e_.triangle(star[b]);
            int shared = 0;
            for (int k = 0; k < 3; ++k) shared += e_.has(star[b], x[k]);
            crossed = shared == 1 && triangles_cross(x, y, [&](std::uint32_t u) { return e_.position(u); });
          }
        if (crossed)  // the star's corners (a cut's new vertex has no place to mark)
          for (const std::uint32_t t : star) out.insert(out.end(), e_.triangle(t), e_.triangle(t) + 3);
      }
    }
    std::vector<std::uint32_t> all;
    for (const auto& f : found) all.insert(all.end(), f.begin(), f.end());
    return all;
  }

  // The corners of folds (folded()) and of the triangles with a corner near another sheet that cross
  // another such triangle: where an edit pushed one sheet through the other, both sides are marked
  // (close_sheets marks the crossings of both). Only those triangles are tested, among themselves,
  // so a mesh with few pays little.
  std::vector<std::uint32_t> places(std::span<const std::uint8_t> close, int threads) const {
    std::vector<std::uint32_t> where = folded(threads);
    SurfaceMesh part;
    std::vector<std::uint32_t> index(e_.vertex_count(), UINT32_MAX), vertex;  // vertex: part's to ours
    std::vector<std::uint32_t> tested;                                        // the part's edited triangles
    for (std::uint32_t t = 0; t < e_.triangle_count(); ++t) {
      const std::uint32_t* x = e_.triangle(t);
      if (!e_.alive(t) ||
          std::none_of(x, x + 3, [&](std::uint32_t v) { return v < close.size() && close[v]; }))
        continue;
      if (edited_[t]) tested.push_back(static_cast<std::uint32_t>(part.triangle_count()));
      for (int k = 0; k < 3; ++k) {
        if (index[x[k]] == UINT32_MAX) {
          index[x[k]] = static_cast<std::uint32_t>(vertex.size());
          vertex.push_back(x[k]);
          const P3 p = e_.position(x[k]);
          part.vertices.insert(part.vertices.end(), p.begin(), p.end());
        }
        part.triangles.push_back(index[x[k]]);
      }
    }
    std::vector<std::uint8_t> crossing(tested.size(), 0);
    mark_crossing_triangles(part, tested, crossing, threads);
    for (std::size_t i = 0; i < tested.size(); ++i)
      if (crossing[i])
        for (int k = 0; k < 3; ++k) where.push_back(vertex[part.triangles[3 * std::size_t(tested[i]) + k]]);
    return where;
  }

  // Per triangle slot: whether it is live.
  std::vector<std::uint8_t> live() const {
    std::vector<std::uint8_t> out(e_.triangle_count());
    for (std::uint32_t t = 0; t < out.size(); ++t) out[t] = e_.alive(t);
    return out;
  }

  void finish() {
    e_.compact();
  }

 private:
  // The candidates that `find` gives for the triangles of `look`, sorted (their order is total, so it
  // does not depend on the threads that found them).
  template <class Candidate, class Find>
  void gather(const std::vector<std::uint32_t>& look, std::vector<Candidate>& candidates, Find&& find) {
    const int threads = look.size() > 4096 ? static_cast<int>(work_.size()) : 1;
    std::vector<std::vector<Candidate>> found(static_cast<std::size_t>(threads));
    const auto n = static_cast<std::int64_t>(look.size());
#pragma omp parallel num_threads(threads)
    {
      std::vector<Candidate>& out = found[static_cast<std::size_t>(omp_get_thread_num())];
#pragma omp for schedule(static)
      for (std::int64_t i = 0; i < n; ++i) find(look[static_cast<std::size_t>(i)], out);
    }
    candidates.clear();
    for (const auto& f : found) candidates.insert(candidates.end(), f.begin(), f.end());
    std::sort(candidates.begin(), candidates.end());
  }

  // Runs `edit` on the candidates (sorted by block): each block's in parallel, then those deferred
  // in their order with access to every vertex. Returns the edits done.
  template <class Candidate, class Try>
  std::size_t run(const std::vector<Candidate>& candidates, Try&& edit) {
    std::vector<std::size_t> first;  // where each block's candidates begin
    for (std::size_t i = 0; i < candidates.size(); ++i)
      if (i == 0 || candidates[i].block != candidates[i - 1].block) first.push_back(i);
    first.push_back(candidates.size());
    const auto blocks = static_cast<std::int64_t>(first.size() - 1);
    std::vector<std::vector<std::uint32_t>> deferred(first.size() - 1);  // candidate indices
    std::vector<std::size_t> done(first.size() - 1, 0);
    // A short list in one thread: a team's start, its idle threads' spinning and the wait for the
    // slowest block cost more CPU than its share of a few hundred edits (the blocks, not the threads,
    // decide the result).
    const int threads =
        blocks_ > 1 && candidates.size() >= kParallelEdits ? static_cast<int>(work_.size()) : 1;
    dirty_.resize(e_.vertex_count(), 0);  // the cuts of the sequential passes add vertices
    resize_with_room<std::uint8_t>(mark_, e_.vertex_count(), 0);
#pragma omp parallel num_threads(threads)
    {
      Work& w = work_[static_cast<std::size_t>(omp_get_thread_num())];
      // One run of neighbouring blocks per thread: the threads' edits then touch cache lines apart
      // (block by block, dynamically, the 113K bunny's first passes took 12 % more CPU at 2 threads).
#pragma omp for schedule(static)
      for (std::int64_t b = 0; b < blocks; ++b) {
        for (std::size_t i = first[b]; i < first[b + 1]; ++i) {
          w.block = blocks_ > 1 ? candidates[i].block : kSequential;
          const Edit e = edit(w, candidates[i]);
          if (e == Edit::done) ++done[b];
          if (e == Edit::deferred) deferred[b].push_back(static_cast<std::uint32_t>(i));
        }
      }
      // Once every block is done (the barrier above), each thread marks the triangles round the
      // vertices its blocks' edits noted (only those blocks change them) and lists those it marked
      // first; the lists are joined after (the order does not matter: sets). Marked here, in
      // parallel, rather than one by one after: a list of every vertex's triangles took 30 MB on the
      // 1.9M Enright frame.
      auto mark = [](std::uint8_t& in, std::uint32_t t, std::vector<std::uint32_t>& list) {
        std::atomic_ref<std::uint8_t> flag(in);
        if (flag.load(std::memory_order_relaxed) == 0 && flag.exchange(1, std::memory_order_relaxed) == 0)
          list.push_back(t);
      };
      for (const std::uint32_t v : w.changed) {
        dirty_[v] = 0;
        e_.triangles_of(v, w.ring);
        for (const std::uint32_t t : w.ring)
          mark(in_collapse_[t], t, w.to_collapse), mark(in_flip_[t], t, w.to_flip);
      }
      w.changed.clear();
    }
    std::size_t total = 0;
    for (const std::size_t d : done) total += d;
    for (Work& w : work_) {
      to_collapse_.insert(to_collapse_.end(), w.to_collapse.begin(), w.to_collapse.end());
      to_flip_.insert(to_flip_.end(), w.to_flip.begin(), w.to_flip.end());
      w.to_collapse.clear();
      w.to_flip.clear();
    }
    Work& w = work_[0];
    w.block = kSequential;
    for (const auto& list : deferred) {
      deferred_ += list.size();
      for (const std::uint32_t i : list) total += edit(w, candidates[i]) == Edit::done;
    }
    return total;
  }

  // The block of each vertex: the cube of side `side` its position lies in, numbered over the box of
  // the mesh's cubes (0 for all when side is 0); `count` receives the number of numbers.
  static std::vector<std::uint32_t> owners(const SurfaceMesh& mesh, double side, std::size_t& count) {
    const std::size_t nv = mesh.vertex_count();
    std::vector<std::uint32_t> owner = sized_with_room<std::uint32_t>(nv, 0);
    count = 1;
    if (!(side > 0.0) || nv == 0) return owner;
    std::array<double, 3> lo, hi;
    for (int k = 0; k < 3; ++k) lo[k] = hi[k] = mesh.vertices[k];
    for (std::size_t v = 0; v < nv; ++v)
      for (int k = 0; k < 3; ++k)
        lo[k] = std::min(lo[k], mesh.vertices[3 * v + k]), hi[k] = std::max(hi[k], mesh.vertices[3 * v + k]);
    std::array<std::size_t, 3> n;
    for (int k = 0; k < 3; ++k) n[k] = static_cast<std::size_t>((hi[k] - lo[k]) / side) + 1;
    if (n[0] * n[1] * n[2] > (std::size_t{1} << 16)) return owner;  // cubes too small to be worth it
    for (std::size_t v = 0; v < nv; ++v) {
      std::size_t id = 0;
      for (int k = 2; k >= 0; --k)
        id = id * n[k] +
             std::min(n[k] - 1, static_cast<std::size_t>((mesh.vertices[3 * v + k] - lo[k]) / side));
      owner[v] = static_cast<std::uint32_t>(id);
    }
    count = n[0] * n[1] * n[2];
    return owner;
  }
  std::uint32_t owner(std::uint32_t v) const {
    return owner_[v];
  }
  bool mine(const Work& w, std::uint32_t v) const {
    return w.block == kSequential || owner_[v] == w.block;
  }
  bool mine(const Work& w, const std::vector<std::uint32_t>& triangles) const {
    if (w.block == kSequential) return true;
    for (const std::uint32_t t : triangles)
      for (int k = 0; k < 3; ++k)
        if (owner_[e_.triangle(t)[k]] != w.block) return false;
    return true;
  }

  // Cuts the surface along the cycle u v x of edges that bounds no triangle, where it is shorter than
  // tunnel_perimeter: a tunnel or a handle a few grid edges round, narrower than the particles resolve
  // (the link condition keeps an edge of it from collapsing, and its slivers stay). A side that is a
  // small disk (a bump, or a vertex on three triangles) is replaced by the triangle u v x; otherwise
  // the cut is made only where it parts nothing (cycle_cut.hpp). Only in the sequential pass.
  // Returns whether it cut.
  bool cut_cycle(Work& w, std::uint32_t u, std::uint32_t v, std::uint32_t x) {
    const std::uint32_t loop[3] = {u, v, x};
    w.list.clear();
    std::vector<std::uint32_t> caps;
    const Cut done = cutter_.cut(loop, CutSides::flatten_or_tunnel, options_.tunnel_perimeter, caps);
    if (done == Cut::none) return false;
    grow();
    changed_around(w, caps);
    ++(done == Cut::cut ? cuts_ : widened_);
    return true;
  }
  // The marks' room for triangles added since.
  void grow() {
    edited_.resize(e_.triangle_count(), 1);  // a cut's caps
    in_collapse_.resize(e_.triangle_count(), 0);
    in_flip_.resize(e_.triangle_count(), 0);
  }

  // Whether the edits round v, or round a corner of `triangles`, are checked (the vertices that cuts
  // add are not).
  bool is_checked(std::uint32_t v) const {
    return v < checked_.size() && checked_[v];
  }
  bool is_checked(const std::vector<std::uint32_t>& triangles) const {
    for (const std::uint32_t t : triangles)
      for (int k = 0; k < 3; ++k)
        if (is_checked(e_.triangle(t)[k])) return true;
    return false;
  }

  std::uint32_t third(std::uint32_t t, std::uint32_t u, std::uint32_t v) const {
    const std::uint32_t* x = e_.triangle(t);
    return x[0] != u && x[0] != v ? x[0] : x[1] != u && x[1] != v ? x[1] : x[2];
  }

  // A triangle's squared edges (edge k from corner k to the next), which is the shortest, the sine of
  // its smallest angle (opposite the shortest edge) and whether its largest is above kFlipAbove.
  struct Shape {
    std::array<double, 3> length2;
    int shortest;
    double sine_smallest;
    bool cap;
  };
  // The squared edges alone, and which is the shortest (the same as shape's).
  struct Edges {
    std::array<double, 3> length2;
    int shortest;
  };
  static Edges edges_of(const P3 (&p)[3]) {
    Edges ed;
    for (int k = 0; k < 3; ++k) ed.length2[k] = squared(p[k], p[(k + 1) % 3]);
    ed.shortest =
        static_cast<int>(std::min_element(ed.length2.begin(), ed.length2.end()) - ed.length2.begin());
    return ed;
  }
  Edges edges(std::uint32_t t) const {
    const std::uint32_t* x = e_.triangle(t);
    const P3 p[3] = {e_.position(x[0]), e_.position(x[1]), e_.position(x[2])};
    return edges_of(p);
  }
  // False only where shape(t) is surely no flip's candidate (smallest sine at least `below`, no
  // cap), without a square root: most triangles, in the flips' first round. Squared,
  // with a margin far above the rounding of either form; NaN, a zero edge or extreme lengths: true.
  bool maybe_flip(std::uint32_t t, double below) const {
    const std::uint32_t* x = e_.triangle(t);
    const P3 p[3] = {e_.position(x[0]), e_.position(x[1]), e_.position(x[2])};
    std::array<double, 3> l2;
    for (int k = 0; k < 3; ++k) l2[k] = squared(p[k], p[(k + 1) % 3]);
    const int shortest = static_cast<int>(std::min_element(l2.begin(), l2.end()) - l2.begin());
    const int longest = static_cast<int>(std::max_element(l2.begin(), l2.end()) - l2.begin());
    const double b2 = l2[(shortest + 1) % 3], c2 = l2[(shortest + 2) % 3];
    const double bc = b2 * c2;
    if (!(bc > 1e-280 && bc < 1e280)) return true;  // far from underflow and overflow
    // A cap: x2 + y2 - l2 < 2 cos(kFlipAbove) sqrt(x2 y2) (shape's `cap`), a negative bound; squared
    // where the left side is negative too, surely not a cap when short of it by the margin.
    const double x2 = l2[(longest + 1) % 3], y2 = l2[(longest + 2) % 3];
    const double gap = x2 + y2 - l2[longest], k = 2.0 * cos_flip_above_;
    if (!(gap >= 0.0 || gap * gap < 0.9999 * (k * k) * (x2 * y2))) return true;
    const P3 n = normal(p[0], p[1], p[2]);
    return !(dot(n, n) >= 1.0001 * below * below * bc);
  }
  Shape shape(std::uint32_t t) const {
    const std::uint32_t* x = e_.triangle(t);
    const P3 p[3] = {e_.position(x[0]), e_.position(x[1]), e_.position(x[2])};
    Shape sh;
    const Edges ed = edges_of(p);
    sh.length2 = ed.length2;
    sh.shortest = ed.shortest;
    const int longest =
        static_cast<int>(std::max_element(sh.length2.begin(), sh.length2.end()) - sh.length2.begin());
    const double area2 = length(normal(p[0], p[1], p[2]));
    const double b2 = sh.length2[(sh.shortest + 1) % 3], c2 = sh.length2[(sh.shortest + 2) % 3];
    sh.sine_smallest = b2 * c2 > 0.0 ? area2 / std::sqrt(b2 * c2) : 0.0;
    const double x2 = sh.length2[(longest + 1) % 3], y2 = sh.length2[(longest + 2) % 3];
    sh.cap = x2 + y2 - sh.length2[longest] < 2.0 * cos_flip_above_ * std::sqrt(x2 * y2);
    return sh;
  }
  // Marks a changed triangle for both kinds of edit.
  void changed(std::uint32_t t) {
    if (!in_collapse_[t]) in_collapse_[t] = 1, to_collapse_.push_back(t);
    if (!in_flip_[t]) in_flip_[t] = 1, to_flip_.push_back(t);
  }
  // Marks the triangles around every vertex of `triangles` (in a block's pass, once the blocks are
  // done): whether an edge there can be collapsed or flipped depends on the triangles around its ends.
  void changed_around(Work& w, std::span<const std::uint32_t> triangles) {
    if (w.block != kSequential) {
      // Only the vertices now, each once, their triangles marked once the blocks are done: the same
      // triangles, as an edit moves triangles only among its own vertices, which it marks. (All are
      // the block's, so no other thread writes their flags.)
      for (const std::uint32_t t : triangles)
        for (int k = 0; k < 3; ++k)
          if (const std::uint32_t v = e_.triangle(t)[k]; !dirty_[v]) dirty_[v] = 1, w.changed.push_back(v);
      return;
    }
    w.around.clear();
    for (const std::uint32_t t : triangles)
      for (int k = 0; k < 3; ++k) w.around.push_back(e_.triangle(t)[k]);
    std::sort(w.around.begin(), w.around.end());
    w.around.erase(std::unique(w.around.begin(), w.around.end()), w.around.end());
    for (const std::uint32_t v : w.around) {
      e_.triangles_of(v, w.ring);
      for (const std::uint32_t t : w.ring) changed(t);
    }
  }
  // The marked triangles, unmarked. A long list (or marks not listed) comes in triangle order (a scan
  // of the marks), so that the gather reads the mesh in its order; the order does not matter otherwise
  // (the candidates are sorted by a total order).
  static void take(std::vector<std::uint32_t>& list, std::vector<std::uint8_t>& in, bool& unlisted,
                   std::vector<std::uint32_t>& out) {
    if (unlisted || list.size() > in.size() / 32) {
      out.clear();
      for (std::uint32_t t = 0; t < in.size(); ++t)
        if (in[t]) out.push_back(t), in[t] = 0;
      list.clear();
      unlisted = false;
      return;
    }
    out.swap(list);
    list.clear();
    for (const std::uint32_t t : out) in[t] = 0;
  }

  std::size_t blocks_ = 1;
  std::vector<std::uint32_t> owner_;  // the block of each vertex
  EditMesh e_;
  CrossingGuard guard_;
  CycleCutter cutter_;
  // After the cuts of longer cycles: every edit checked against crossing the triangles nearby (the
  // caps lie in thin parts), so all in the sequential pass.
  bool guarded_ = false;
  SliverOptions options_;
  std::span<const std::uint8_t> checked_;             // the constructor's
  std::vector<std::uint8_t> edited_;                  // per triangle: moved or made by an edit
  std::vector<std::uint32_t> to_collapse_, to_flip_;  // triangles to look at
  std::vector<std::uint8_t> in_collapse_, in_flip_;
  // Marks that their list does not hold: at first every triangle's (listing them took 24 MB on the
  // 1.9M Enright frame, and the first look scans the marks anyway).
  bool unlisted_collapse_ = true, unlisted_flip_ = true;
  double limit_ = 0.0;  // squared length of the edges to collapse
  const double cos_flip_above_ = std::cos(kFlipAbove);
  const double needle_sine_ = std::sin(kNeedle);
  std::vector<Work> work_;           // one per thread
  std::vector<std::uint8_t> dirty_;  // per vertex: in a Work's `changed`
  std::vector<std::uint8_t> mark_;   // per vertex: link_of's, 0 between calls
  std::size_t cuts_ = 0, widened_ = 0, creased_ = 0, deferred_ = 0;
};

}  // namespace

namespace {

// Marks the vertices within kCheckedReach cells of one of `where` in `checked` (at the positions of the
// contoured mesh: the edits move its vertices by tenths of a cell); returns whether that marked a
// vertex not marked before. The places (a few) are hashed by cube, so that each vertex costs one probe:
// a SparseGrid over them would probe the 27 cells round every vertex, one over the vertices would sort
// them all for a few queries.
bool mark_checked(const SurfaceMesh& contoured, const std::vector<std::uint32_t>& where, double cell,
                  std::vector<std::uint8_t>& checked) {
  const double reach = kCheckedReach * cell;
  auto position = [&](std::size_t v) {
    return P3{contoured.vertices[3 * v], contoured.vertices[3 * v + 1], contoured.vertices[3 * v + 2]};
  };
  auto cube = [&](const P3& p, int dx, int dy, int dz) {
    const auto c = [&](int k, int d) { return static_cast<std::int64_t>(std::floor(p[k] / reach)) + d; };
    return (static_cast<std::uint64_t>(c(0, dx)) * 73856093u) ^
           (static_cast<std::uint64_t>(c(1, dy)) * 19349663u) ^
           (static_cast<std::uint64_t>(c(2, dz)) * 83492791u);
  };
  std::unordered_map<std::uint64_t, std::vector<P3>> near;  // each centre in the cubes round its own
  for (const std::uint32_t v : where)
    if (v < contoured.vertex_count())  // not a cut's new vertex
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) near[cube(position(v), dx, dy, dz)].push_back(position(v));
  bool grew = false;
  for (std::size_t v = 0; v < contoured.vertex_count(); ++v) {
    if (checked[v]) continue;
    const P3 p = position(v);
    const auto it = near.find(cube(p, 0, 0, 0));
    if (it == near.end()) continue;
    for (const P3& c : it->second)
      if (squared(p, c) < reach * reach) {
        checked[v] = 1, grew = true;
        break;
      }
  }
  return grew;
}

// Puts the components of the contoured mesh that hold a vertex of `places` back into the removal's
// mesh so far (`done`, its live slots `live`) as they were contoured: the edits never join components,
// so the others stay as done and need no edit again. In place, slot by slot (each gives at most one
// triangle, so none is overwritten before it is read). False, changing nothing, where a cut's
// triangle has no vertex of the contoured mesh to place it by.
bool restore_components(const SurfaceMesh& contoured, SurfaceMesh& done,
                        const std::vector<std::uint8_t>& live, const std::vector<std::uint32_t>& places) {
  const std::size_t nt = contoured.triangle_count(), nv = contoured.vertex_count();
  UnionFind sets(nv);
  for (std::size_t t = 0; t < nt; ++t) {
    const std::uint32_t* x = &contoured.triangles[3 * t];
    sets.join(x[0], x[1]);
    sets.join(x[0], x[2]);
  }
  std::vector<std::uint8_t> again(nv, 0);  // per root: its component is contoured again
  for (const std::uint32_t v : places)
    if (v < nv) again[sets.find(v)] = 1;
  auto old_corner = [&](std::size_t t) {  // a corner of done's slot t from the contoured mesh
    const std::uint32_t* x = &done.triangles[3 * t];
    return std::find_if(x, x + 3, [&](std::uint32_t v) { return v < nv; });
  };
  for (std::size_t t = nt; t < live.size(); ++t)
    if (live[t] && old_corner(t) == &done.triangles[3 * t] + 3) return false;
  for (std::uint32_t v = 0; v < nv; ++v)
    if (again[sets.find(v)])
      std::copy(&contoured.vertices[3 * v], &contoured.vertices[3 * v] + 3, &done.vertices[3 * v]);
  std::size_t kept = 0;
  for (std::size_t t = 0; t < live.size(); ++t) {
    const bool restored =
        t < nt ? again[sets.find(contoured.triangles[3 * t])] != 0 : again[sets.find(*old_corner(t))] != 0;
    const std::uint32_t* x = t < nt && restored     ? &contoured.triangles[3 * t]
                             : live[t] && !restored ? &done.triangles[3 * t]
                                                    : nullptr;
    if (x == nullptr) continue;
    const std::array<std::uint32_t, 3> c = {x[0], x[1], x[2]};
    std::copy(c.begin(), c.end(), &done.triangles[3 * kept++]);
  }
  done.triangles.resize(3 * kept);
  return true;
}

}  // namespace

SliverStats remove_slivers(SurfaceMesh& mesh, const SliverOptions& options) {
  SliverStats stats;
  if (mesh.triangles.empty()) return stats;
  const bool checks = options.tunnel_perimeter > 0.0 &&  // a cell to measure by
                      mesh.triangle_count() <= options.recheck_triangles;
  SurfaceMesh contoured;
  if (checks) contoured = mesh;
  std::optional<Remover> remover(std::in_place, mesh, options, std::span<const std::uint8_t>());
  // Flips can free a collapse that would have turned a triangle over, and the reverse; the cuts of
  // longer cycles leave caps to clean the same way.
  auto passes = [&] {
    for (int pass = 0; pass < 3 && !remover->idle(); ++pass) {
      stats.collapsed +=
          remover->collapse_short(options.short_edge, std::max(options.short_edge, options.needle_edge));
      stats.flipped += remover->flip_caps();
    }
  };
  passes();
  // These edits are not checked against crossing (each check costs tens of microseconds; after the
  // cuts below every edit is): where they made close sheets cross or folded the surface, the
  // components there start again as contoured with the edits within kCheckedReach cells of there
  // checked.
  if (checks) {
    std::vector<std::uint8_t> checked(mesh.vertex_count(), 0);
    const double cell = options.tunnel_perimeter / kContourTunnelPerimeter;
    const std::vector<std::uint32_t> where = remover->places(options.close_sheets, options.threads);
    if (!where.empty() && mark_checked(contoured, where, cell, checked)) {
      const std::vector<std::uint8_t> live = remover->live();
      remover.reset();  // its lists freed before the mesh is rebuilt
      if (!restore_components(contoured, mesh, live, where)) mesh = std::move(contoured);  // all of it
      contoured = SurfaceMesh();
      checked.resize(mesh.vertex_count(), 0);
      remover.emplace(mesh, options, checked);
      stats.checked = true;
      passes();
    }
  }
  if (options.tunnel_perimeter > 0.0 && remover->cut_tunnels() > 0) passes();
  stats.cut = remover->cuts();
  stats.widened = remover->widened();
  stats.creased = remover->creased();
  stats.deferred = remover->deferred();
  remover->finish();
  remove_unused_vertices(mesh);
  return stats;
}

SliverStats remove_octree_slivers(SurfaceMesh& mesh, std::span<const double> points, int depth,
                                  double scale) {
  if (points.size() < 3 || !closed_manifold(mesh)) return {};
  double lo[3], hi[3];
  for (int k = 0; k < 3; ++k) lo[k] = hi[k] = points[k];
  for (std::size_t i = 0; i < points.size(); i += 3)
    for (int k = 0; k < 3; ++k)
      lo[k] = std::min(lo[k], points[i + k]), hi[k] = std::max(hi[k], points[i + k]);
  const double cell =
      scale * std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]}) / std::ldexp(1.0, depth);
  return remove_slivers(mesh, {.short_edge = kContourShortEdge * cell,
                               .needle_edge = kContourNeedleEdge * cell,
                               .max_offset = kContourMaxOffset * cell});
}

}  // namespace brink::surface
