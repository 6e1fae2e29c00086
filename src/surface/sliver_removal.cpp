#include "surface/sliver_removal.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <numeric>
#include <span>
#include <vector>

#include "surface/mesh_measures.hpp"
#include "surface/mesh_repair.hpp"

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
// A side of a short cycle with at most this many triangles is a bump to flatten, not a tunnel's or a
// neck's side to close.
constexpr std::size_t kSmallSide = 20;

// A triangle mesh being edited: triangles die or change their vertices, and each vertex's list of
// triangles is a superset (filtered when read): at first the lists of the mesh, one after another in
// one array; a list that outgrows its room moves to the array's end with room to spare.
class EditMesh {
 public:
  explicit EditMesh(SurfaceMesh& mesh) : m_(mesh), alive_(mesh.triangle_count(), 1) {
    const std::size_t nv = mesh.vertex_count();
    start_.assign(nv + 1, 0);
    for (const std::uint32_t v : mesh.triangles) ++start_[v + 1];
    std::partial_sum(start_.begin(), start_.end(), start_.begin());
    size_.resize(nv);
    room_.resize(nv);
    for (std::size_t v = 0; v < nv; ++v) size_[v] = room_[v] = start_[v + 1] - start_[v];
    start_.pop_back();
    slots_.resize(mesh.triangles.size());
    std::vector<std::uint32_t> next(start_);
    for (std::uint32_t c = 0; c < mesh.triangles.size(); ++c) slots_[next[mesh.triangles[c]]++] = c / 3;
  }

  std::uint32_t* triangle(std::uint32_t t) { return &m_.triangles[3 * std::size_t(t)]; }
  bool alive(std::uint32_t t) const { return alive_[t] != 0; }
  void kill(std::uint32_t t) { alive_[t] = 0; }
  P3 position(std::uint32_t v) const {
    const double* p = &m_.vertices[3 * std::size_t(v)];
    return {p[0], p[1], p[2]};
  }
  void move(std::uint32_t v, const P3& p) {
    for (int k = 0; k < 3; ++k) m_.vertices[3 * std::size_t(v) + k] = p[k];
  }
  bool has(std::uint32_t t, std::uint32_t v) const {
    const std::uint32_t* x = &m_.triangles[3 * std::size_t(t)];
    return x[0] == v || x[1] == v || x[2] == v;
  }
  // The live triangles on v.
  void triangles_of(std::uint32_t v, std::vector<std::uint32_t>& out) const {
    out.clear();
    for (std::uint32_t i = start_[v]; i < start_[v] + size_[v]; ++i) {
      const std::uint32_t t = slots_[i];
      if (alive_[t] && has(t, v)) out.push_back(t);
    }
  }
  void set_triangles(std::uint32_t v, const std::vector<std::uint32_t>& list) {
    const auto n = static_cast<std::uint32_t>(list.size());
    if (n > room_[v]) {
      start_[v] = static_cast<std::uint32_t>(slots_.size());
      room_[v] = n + 4;
      slots_.resize(slots_.size() + room_[v]);
    }
    std::copy(list.begin(), list.end(), slots_.begin() + start_[v]);
    size_[v] = n;
  }
  void add_triangle(std::uint32_t v, std::uint32_t t) {
    triangles_of(v, scratch_);
    scratch_.push_back(t);
    set_triangles(v, scratch_);
  }
  // The vertices joined to v by an edge, sorted.
  void neighbours(std::uint32_t v, const std::vector<std::uint32_t>& around,
                  std::vector<std::uint32_t>& out) {
    out.clear();
    for (const std::uint32_t t : around)
      for (int k = 0; k < 3; ++k)
        if (triangle(t)[k] != v) out.push_back(triangle(t)[k]);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }
  // The positions of t's corners with vertices a and b at p.
  std::array<P3, 3> corners_with(std::uint32_t t, std::uint32_t a, std::uint32_t b, const P3& p) {
    std::array<P3, 3> c;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = triangle(t)[k];
      c[k] = v == a || v == b ? p : position(v);
    }
    return c;
  }
  std::size_t triangle_count() const { return alive_.size(); }
  std::size_t vertex_count() const { return size_.size(); }

  // A new vertex at p, on no triangle yet.
  std::uint32_t add_vertex(const P3& p) {
    m_.vertices.insert(m_.vertices.end(), p.begin(), p.end());
    start_.push_back(static_cast<std::uint32_t>(slots_.size()));
    size_.push_back(0);
    room_.push_back(0);
    return static_cast<std::uint32_t>(size_.size() - 1);
  }
  // A new triangle abc, added to its vertices' lists.
  std::uint32_t new_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    const auto t = static_cast<std::uint32_t>(alive_.size());
    m_.triangles.insert(m_.triangles.end(), {a, b, c});
    alive_.push_back(1);
    for (const std::uint32_t v : {a, b, c}) add_triangle(v, t);
    return t;
  }
  // The triangle of `around` (the live triangles on x) with the half-edge x -> y, or UINT32_MAX.
  std::uint32_t with_half_edge(std::uint32_t x, std::uint32_t y, const std::vector<std::uint32_t>& around) {
    for (const std::uint32_t t : around)
      for (int k = 0; k < 3; ++k)
        if (triangle(t)[k] == x && triangle(t)[(k + 1) % 3] == y) return t;
    return UINT32_MAX;
  }

  // Drops the dead triangles.
  void compact() {
    std::vector<std::uint32_t> out;
    out.reserve(m_.triangles.size());
    for (std::uint32_t t = 0; t < alive_.size(); ++t)
      if (alive_[t]) out.insert(out.end(), triangle(t), triangle(t) + 3);
    m_.triangles.swap(out);
  }

 private:
  SurfaceMesh& m_;
  std::vector<std::uint8_t> alive_;
  std::vector<std::uint32_t> start_, size_, room_;  // per vertex, in slots_
  std::vector<std::uint32_t> slots_;
  std::vector<std::uint32_t> scratch_;
};

class Remover {
 public:
  Remover(SurfaceMesh& mesh, const SliverOptions& options)
      : e_(mesh),
        options_(options),
        in_collapse_(mesh.triangle_count(), 0),
        in_flip_(mesh.triangle_count(), 0) {
    for (std::uint32_t t = 0; t < mesh.triangle_count(); ++t) changed(t);
  }

  // Collapses edge uv at its midpoint when that keeps the surface a closed manifold facing the same way.
  bool collapse(std::uint32_t u, std::uint32_t v) {
    e_.triangles_of(u, tu_);
    e_.triangles_of(v, tv_);
    std::uint32_t shared[2], count = 0;
    for (const std::uint32_t t : tu_)
      if (e_.has(t, v)) {
        if (count == 2) return false;
        shared[count++] = t;
      }
    if (count != 2) return false;
    const std::uint32_t a = third(shared[0], u, v), b = third(shared[1], u, v);
    if (a == b) return false;
    // The link condition: u and v have no common neighbour but a and b (else a handle or a fin closes).
    e_.neighbours(u, tu_, nu_);
    e_.neighbours(v, tv_, nv_);
    std::size_t common = 0;
    for (std::size_t i = 0, j = 0; i < nu_.size() && j < nv_.size();) {
      if (nu_[i] == nv_[j])
        ++common, ++i, ++j;
      else if (nu_[i] < nv_[j])
        ++i;
      else
        ++j;
    }
    if (common > 2 && options_.tunnel_perimeter > 0.0) {
      // A third common neighbour w: the cycle u v w runs round a tunnel or a neck too thin for the
      // grid; cut it there (the edge is tried again once the triangles around are looked at anew).
      std::vector<std::uint32_t> others;
      std::set_intersection(nu_.begin(), nu_.end(), nv_.begin(), nv_.end(), std::back_inserter(others));
      for (const std::uint32_t w : others)
        if (w != a && w != b && cut_cycle(u, v, w)) break;
      return false;
    }
    if (common != 2 || nu_.size() + nv_.size() < 7) return false;  // the merged vertex keeps 3 neighbours
    for (const std::uint32_t apex : {a, b}) {                      // each apex loses one
      e_.triangles_of(apex, ta_);
      if (ta_.size() == 3 && options_.tunnel_perimeter > 0.0) {
        // An apex on three triangles: its ring u v x is a cycle that is no triangle (else the mesh
        // is a tetrahedron); cut_cycle replaces the apex's three triangles by one.
        e_.neighbours(apex, ta_, na_);
        if (na_.size() == 3) cut_cycle(na_[0], na_[1], na_[2]);
        return false;
      }
      if (ta_.size() < 4) return false;
    }
    // The star's mean normal (area weighted), then every remaining triangle's new one against it.
    P3 mean = {0, 0, 0};
    merged_.clear();
    for (const std::vector<std::uint32_t>* list : {&tu_, &tv_})
      for (const std::uint32_t t : *list) {
        if (list == &tv_ && e_.has(t, u)) continue;  // counted with u's
        const P3 n = normal(e_.position(e_.triangle(t)[0]), e_.position(e_.triangle(t)[1]),
                            e_.position(e_.triangle(t)[2]));
        for (int k = 0; k < 3; ++k) mean[k] += n[k];
        if (t != shared[0] && t != shared[1]) merged_.push_back(t);
      }
    const double mean_length = length(mean);
    const P3 pu = e_.position(u), pv = e_.position(v);
    const bool needle = squared(pu, pv) >= limit_;
    auto acceptable = [&](const P3& p) {
      for (const std::uint32_t t : merged_) {
        const auto c = e_.corners_with(t, u, v, p);
        const P3 n = normal(c[0], c[1], c[2]);
        const double l = length(n);
        // A triangle that is itself a sliver (an edge to collapse next) has no direction to keep.
        const bool sliver =
            std::min({squared(c[0], c[1]), squared(c[1], c[2]), squared(c[2], c[0])}) < limit_;
        if (sliver) continue;
        if (!(l > 0.0)) return false;
        // Facing the star's way, or at least not less than before (a crease's steep triangle) and
        // not turned over, or turned little.
        const std::uint32_t* x = e_.triangle(t);
        const P3 before = normal(e_.position(x[0]), e_.position(x[1]), e_.position(x[2]));
        const double facing = dot(n, mean) / (l * mean_length);
        const double was = dot(before, mean) / (length(before) * mean_length);
        const bool kept = dot(n, before) > kCollapseTurn * l * length(before);
        if (!(facing > kCollapseFacing || (facing >= was && dot(n, before) > 0.0) || kept)) return false;
        // A needle's edge: the surface stays within max_offset of where both ends were. (A short
        // edge moves it by less than its length.)
        if (needle)
          for (const P3& q : {pu, pv})
            if (std::abs(dot(minus(q, p), n)) > options_.max_offset * l) return false;
      }
      return true;
    };
    // One end, else the other, else the midpoint: the ends lie on the contoured surface.
    P3 p = pu;
    if (!acceptable(p)) {
      if (acceptable(pv))
        p = pv;
      else if (acceptable(P3{(pu[0] + pv[0]) / 2, (pu[1] + pv[1]) / 2, (pu[2] + pv[2]) / 2}))
        p = {(pu[0] + pv[0]) / 2, (pu[1] + pv[1]) / 2, (pu[2] + pv[2]) / 2};
      else
        return false;
    }
    e_.move(u, p);
    for (const std::uint32_t t : tv_)
      for (int k = 0; k < 3; ++k)
        if (e_.triangle(t)[k] == v) e_.triangle(t)[k] = u;
    e_.kill(shared[0]);
    e_.kill(shared[1]);
    e_.set_triangles(u, merged_);
    changed_around(merged_);
    return true;
  }

  // Flips the edge from corner k of triangle t1 to the next corner when that raises the pair's
  // smallest angle and keeps them facing the same way, nearly in one plane.
  bool flip(std::uint32_t t1, int k) {
    const std::uint32_t u = e_.triangle(t1)[k], v = e_.triangle(t1)[(k + 1) % 3],
                        a = e_.triangle(t1)[(k + 2) % 3];
    e_.triangles_of(u, tu_);
    std::uint32_t t2 = UINT32_MAX;
    for (const std::uint32_t t : tu_)
      if (t != t1 && e_.has(t, v)) {
        if (t2 != UINT32_MAX) return false;
        t2 = t;
      }
    if (t2 == UINT32_MAX) return false;
    const std::uint32_t b = third(t2, u, v);
    if (a == b || tu_.size() < 4) return false;
    e_.triangles_of(v, tv_);
    if (tv_.size() < 4) return false;
    e_.triangles_of(a, ta_);
    e_.neighbours(a, ta_, nu_);
    if (std::binary_search(nu_.begin(), nu_.end(), b)) return false;  // the new edge exists already
    const P3 pu = e_.position(u), pv = e_.position(v), pa = e_.position(a), pb = e_.position(b);
    // Sines of the smallest angles (at most 60 degrees, so in their order).
    const double before = std::min(smallest_sine(pu, pv, pa), smallest_sine(pv, pu, pb));
    const double after = std::min(smallest_sine(pa, pu, pb), smallest_sine(pb, pv, pa));
    if (!(after > before)) return false;
    const P3 n1 = normal(pa, pu, pb), n2 = normal(pb, pv, pa);
    const P3 o1 = normal(pu, pv, pa), o2 = normal(pv, pu, pb);
    const P3 mean = {o1[0] + o2[0], o1[1] + o2[1], o1[2] + o2[2]};
    const double l1 = length(n1), l2 = length(n2);
    if (dot(n1, mean) <= 0.0 || dot(n2, mean) <= 0.0 || dot(n1, n2) < kFlipPlanar * l1 * l2) return false;
    std::uint32_t* x = e_.triangle(t1);
    x[0] = a, x[1] = u, x[2] = b;
    std::uint32_t* y = e_.triangle(t2);
    y[0] = b, y[1] = v, y[2] = a;
    e_.add_triangle(a, t2);
    e_.add_triangle(b, t1);
    const std::uint32_t pair[2] = {t1, t2};
    changed_around(pair);
    return true;
  }

  // Collapses the edges shorter than short_edge, and the shortest edge of each needle (smallest angle
  // under kNeedle) when shorter than needle_edge, shortest first; the triangles a collapse changes
  // are looked at again in the next round.
  std::size_t collapse_short(double short_edge, double needle_edge) {
    std::size_t total = 0;
    const double limit = short_edge * short_edge, needle = needle_edge * needle_edge;
    const double needle_sine = std::sin(kNeedle);
    limit_ = limit;
    struct Candidate {
      double length2;
      std::uint32_t u, v;
      bool operator<(const Candidate& o) const {
        return length2 != o.length2 ? length2 < o.length2 : std::pair(u, v) < std::pair(o.u, o.v);
      }
      bool operator==(const Candidate& o) const { return u == o.u && v == o.v; }
    };
    std::vector<Candidate> candidates;
    std::vector<std::uint32_t> look;
    for (int round = 0; round < kRounds && !to_collapse_.empty(); ++round) {
      take(to_collapse_, in_collapse_, look);
      candidates.clear();
      for (const std::uint32_t t : look) {
        if (!e_.alive(t)) continue;
        const std::uint32_t* x = e_.triangle(t);
        const Shape sh = shape(t);
        for (int k = 0; k < 3; ++k)
          if (x[k] < x[(k + 1) % 3] && sh.length2[k] < limit)
            candidates.push_back({sh.length2[k], x[k], x[(k + 1) % 3]});
        const int k = sh.shortest;
        if (sh.length2[k] >= limit && sh.length2[k] < needle && sh.sine_smallest < needle_sine)
          candidates.push_back(
              {sh.length2[k], std::min(x[k], x[(k + 1) % 3]), std::max(x[k], x[(k + 1) % 3])});
      }
      std::sort(candidates.begin(), candidates.end());
      candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
      std::size_t done = 0;
      for (const Candidate& c : candidates)
        if (squared(e_.position(c.u), e_.position(c.v)) < needle && collapse(c.u, c.v)) ++done;
      total += done;
    }
    return total;
  }

  // Flips an edge of each triangle with a small smallest angle or a large largest angle, the worst
  // first; the triangles a flip changes are looked at again in the next round.
  std::size_t flip_caps() {
    std::size_t total = 0;
    const double below_sine = std::sin(kFlipBelow);
    struct Candidate {
      double sine;
      std::uint32_t t;
    };
    std::vector<Candidate> candidates;
    std::vector<std::uint32_t> look;
    for (int round = 0; round < kRounds && !to_flip_.empty(); ++round) {
      take(to_flip_, in_flip_, look);
      candidates.clear();
      for (const std::uint32_t t : look) {
        if (!e_.alive(t)) continue;
        const Shape sh = shape(t);
        if (sh.sine_smallest < below_sine || sh.cap) candidates.push_back({sh.sine_smallest, t});
      }
      std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
        return a.sine != b.sine ? a.sine < b.sine : a.t < b.t;
      });
      std::size_t done = 0;
      for (const Candidate& c : candidates) {
        if (!e_.alive(c.t)) continue;
        // The longest edge (opposite the largest angle), then the others.
        const Shape sh = shape(c.t);
        std::array<int, 3> order = {0, 1, 2};
        std::sort(order.begin(), order.end(), [&](int a, int b) { return sh.length2[a] > sh.length2[b]; });
        for (const int k : order)
          if (flip(c.t, k)) {
            ++done;
            break;
          }
      }
      total += done;
    }
    return total;
  }

  bool idle() const { return to_collapse_.empty() && to_flip_.empty(); }

  // Cuts the surface along the cycle u v w of edges that bounds no triangle, where it is shorter than
  // tunnel_perimeter: a tunnel or a neck a few grid edges round, narrower than the particles resolve
  // (the link condition keeps an edge of it from collapsing, and its slivers stay). When one side of
  // the cycle is a small disk (at most kSmallSide triangles: a bump, or a vertex on three triangles),
  // that disk is replaced by the triangle u v w; otherwise each side gets its own copy of u, v and w
  // and is closed by a triangle over them, and the two are moved apart (each a third of the way to
  // its side's next ring of vertices) so that they do not touch. A tunnel then closes and a neck
  // parts; the mesh stays closed, manifold and oriented. Returns whether it cut.
  bool cut_cycle(std::uint32_t u, std::uint32_t v, std::uint32_t w) {
    const std::array<std::uint32_t, 3> loop = {u, v, w};
    const P3 pu = e_.position(u), pv = e_.position(v), pw = e_.position(w);
    if (std::sqrt(squared(pu, pv)) + std::sqrt(squared(pv, pw)) + std::sqrt(squared(pw, pu)) >=
        options_.tunnel_perimeter)
      return false;
    // The fan of each loop vertex on the left of u -> v -> w -> u (the triangles with the half-edges
    // u -> v, v -> w and w -> u), from the half-edge to the next loop vertex round to the previous
    // one, and the rest of its triangles, on the right.
    std::array<std::vector<std::uint32_t>, 3> left, right;
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t x = loop[i], next = loop[(i + 1) % 3], prev = loop[(i + 2) % 3];
      e_.triangles_of(x, fan_);
      std::uint32_t t = e_.with_half_edge(x, next, fan_);
      bool closed = false;
      for (std::size_t step = 0; t != UINT32_MAX && step < fan_.size() && !closed; ++step) {
        left[i].push_back(t);
        const std::uint32_t* y = e_.triangle(t);
        const std::uint32_t z = y[0] == x ? y[2] : y[1] == x ? y[0] : y[1];  // the corner before x
        closed = z == prev;
        t = e_.with_half_edge(x, z, fan_);
      }
      if (!closed || left[i].size() >= fan_.size()) return false;
      for (const std::uint32_t f : fan_)
        if (std::find(left[i].begin(), left[i].end(), f) == left[i].end()) right[i].push_back(f);
    }
    for (const auto& l : left)  // the sides agree (a manifold, oriented mesh)
      for (const std::uint32_t t : l)
        for (const auto& r : right)
          if (std::find(r.begin(), r.end(), t) != r.end()) return false;
    const bool left_small = small_side(left, right, loop, left_region_);
    const bool right_small = small_side(right, left, loop, right_region_);
    if (left_small && right_small) return false;  // a small component of its own: left as it is
    if (left_small || right_small) {
      for (const std::uint32_t t : left_small ? left_region_ : right_region_) e_.kill(t);
      const auto& kept = left_small ? right : left;
      for (int i = 0; i < 3; ++i) e_.set_triangles(loop[i], kept[i]);
      const std::uint32_t cap = left_small ? e_.new_triangle(u, v, w) : e_.new_triangle(u, w, v);
      grow();
      const std::uint32_t one[1] = {cap};
      changed_around(one);
      return true;
    }
    std::array<std::uint32_t, 3> copy;
    for (int i = 0; i < 3; ++i) {
      copy[i] = e_.add_vertex(e_.position(loop[i]));
      for (const std::uint32_t t : left[i])
        for (int k = 0; k < 3; ++k)
          if (e_.triangle(t)[k] == loop[i]) e_.triangle(t)[k] = copy[i];
      e_.set_triangles(copy[i], left[i]);
      e_.set_triangles(loop[i], right[i]);
    }
    const std::uint32_t caps[2] = {e_.new_triangle(copy[0], copy[2], copy[1]), e_.new_triangle(u, v, w)};
    grow();
    separate(left, copy);
    separate(right, loop);
    changed_around(caps);
    return true;
  }

  void finish() { e_.compact(); }

 private:
  std::uint32_t third(std::uint32_t t, std::uint32_t u, std::uint32_t v) {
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
  Shape shape(std::uint32_t t) {
    const std::uint32_t* x = e_.triangle(t);
    const P3 p[3] = {e_.position(x[0]), e_.position(x[1]), e_.position(x[2])};
    Shape sh;
    for (int k = 0; k < 3; ++k) sh.length2[k] = squared(p[k], p[(k + 1) % 3]);
    sh.shortest =
        static_cast<int>(std::min_element(sh.length2.begin(), sh.length2.end()) - sh.length2.begin());
    const int longest =
        static_cast<int>(std::max_element(sh.length2.begin(), sh.length2.end()) - sh.length2.begin());
    const double area2 = length(normal(p[0], p[1], p[2]));
    const double b2 = sh.length2[(sh.shortest + 1) % 3], c2 = sh.length2[(sh.shortest + 2) % 3];
    sh.sine_smallest = b2 * c2 > 0.0 ? area2 / std::sqrt(b2 * c2) : 0.0;
    const double x2 = sh.length2[(longest + 1) % 3], y2 = sh.length2[(longest + 2) % 3];
    sh.cap = x2 + y2 - sh.length2[longest] < 2.0 * std::cos(kFlipAbove) * std::sqrt(x2 * y2);
    return sh;
  }
  // Whether the triangles reached from `fans` without crossing an edge of the loop are at most
  // kSmallSide and none of `other` (the other side's fans); `region` receives them.
  bool small_side(const std::array<std::vector<std::uint32_t>, 3>& fans,
                  const std::array<std::vector<std::uint32_t>, 3>& other, const std::array<std::uint32_t, 3>& loop,
                  std::vector<std::uint32_t>& region) {
    region.clear();
    auto seen = [&](std::uint32_t t) { return std::find(region.begin(), region.end(), t) != region.end(); };
    for (const auto& f : fans)
      for (const std::uint32_t t : f)
        if (!seen(t)) region.push_back(t);
    auto on_loop = [&](std::uint32_t x) { return x == loop[0] || x == loop[1] || x == loop[2]; };
    for (std::size_t i = 0; i < region.size(); ++i) {
      if (region.size() > kSmallSide) return false;
      const std::uint32_t t = region[i];
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = e_.triangle(t)[k], b = e_.triangle(t)[(k + 1) % 3];
        if (on_loop(a) && on_loop(b)) continue;
        e_.triangles_of(a, fan_);
        for (const std::uint32_t n : fan_)
          if (n != t && e_.has(n, b) && !seen(n)) {
            for (const auto& o : other)
              if (std::find(o.begin(), o.end(), n) != o.end()) return false;
            region.push_back(n);
          }
      }
    }
    return region.size() <= kSmallSide;
  }
  // Moves the loop's vertices `ends` (on the triangles `fans`) a third of the way from the loop's
  // centre to the centre of the fans' other vertices.
  void separate(const std::array<std::vector<std::uint32_t>, 3>& fans, const std::array<std::uint32_t, 3>& ends) {
    P3 ring = {0, 0, 0}, centre = {0, 0, 0};
    std::size_t count = 0;
    for (const auto& f : fans)
      for (const std::uint32_t t : f)
        for (int k = 0; k < 3; ++k) {
          const std::uint32_t x = e_.triangle(t)[k];
          if (x == ends[0] || x == ends[1] || x == ends[2]) continue;
          const P3 p = e_.position(x);
          for (int d = 0; d < 3; ++d) ring[d] += p[d];
          ++count;
        }
    if (count == 0) return;
    for (const std::uint32_t x : ends) {
      const P3 p = e_.position(x);
      for (int d = 0; d < 3; ++d) centre[d] += p[d] / 3.0;
    }
    for (const std::uint32_t x : ends) {
      P3 p = e_.position(x);
      for (int d = 0; d < 3; ++d) p[d] += (ring[d] / static_cast<double>(count) - centre[d]) / 3.0;
      e_.move(x, p);
    }
  }
  // The marks' room for triangles added since.
  void grow() {
    in_collapse_.resize(e_.triangle_count(), 0);
    in_flip_.resize(e_.triangle_count(), 0);
  }
  // Marks a changed triangle for both kinds of edit.
  void changed(std::uint32_t t) {
    if (!in_collapse_[t]) in_collapse_[t] = 1, to_collapse_.push_back(t);
    if (!in_flip_[t]) in_flip_[t] = 1, to_flip_.push_back(t);
  }
  // Marks the triangles around every vertex of `triangles`: whether an edge there can be collapsed or
  // flipped depends on the triangles around its ends.
  void changed_around(std::span<const std::uint32_t> triangles) {
    around_.clear();
    for (const std::uint32_t t : triangles)
      for (int k = 0; k < 3; ++k) around_.push_back(e_.triangle(t)[k]);
    std::sort(around_.begin(), around_.end());
    around_.erase(std::unique(around_.begin(), around_.end()), around_.end());
    for (const std::uint32_t v : around_) {
      e_.triangles_of(v, ring_);
      for (const std::uint32_t t : ring_) changed(t);
    }
  }
  static void take(std::vector<std::uint32_t>& list, std::vector<std::uint8_t>& in,
                   std::vector<std::uint32_t>& out) {
    out.swap(list);
    list.clear();
    for (const std::uint32_t t : out) in[t] = 0;
  }

  EditMesh e_;
  SliverOptions options_;
  std::vector<std::uint32_t> to_collapse_, to_flip_;  // triangles to look at, first all
  std::vector<std::uint8_t> in_collapse_, in_flip_;
  double limit_ = 0.0;  // squared length of the edges to collapse
  std::vector<std::uint32_t> tu_, tv_, ta_, nu_, nv_, na_, merged_, around_, ring_, fan_;
  std::vector<std::uint32_t> left_region_, right_region_;
};

}  // namespace

SliverStats remove_slivers(SurfaceMesh& mesh, const SliverOptions& options) {
  SliverStats stats;
  if (mesh.triangles.empty()) return stats;
  Remover remover(mesh, options);
  // Flips can free a collapse that would have turned a triangle over, and the reverse.
  for (int pass = 0; pass < 3 && !remover.idle(); ++pass) {
    stats.collapsed +=
        remover.collapse_short(options.short_edge, std::max(options.short_edge, options.needle_edge));
    stats.flipped += remover.flip_caps();
  }
  remover.finish();
  remove_unused_vertices(mesh);
  return stats;
}

SliverStats remove_octree_slivers(SurfaceMesh& mesh, std::span<const double> points, int depth,
                                  double scale) {
  if (points.size() < 3 || !inspect_mesh(mesh, {.self_intersections = false}).manifold()) return {};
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
