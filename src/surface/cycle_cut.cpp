#include "surface/cycle_cut.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>

namespace brink::surface {
namespace {

constexpr double kCover = 0.1;  // of the perimeter, the spacing of the disk searches' sources
// A disk that grew without meeting itself is grown on by this share of its radius, to clear the
// sources that far from its own (see cut_tunnels).
constexpr double kClearedReach = 0.5;

using P3 = EditMesh::P3;

double distance(const P3& a, const P3& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

}  // namespace

void CycleCutter::mark_loop(std::span<const std::uint32_t> loop) {
  marked_ = loop.size() < kLoopPlaces;  // else loop_edge() scans the loop
  if (!marked_) return;
  if (loop_place_.size() < e_.vertex_count())
    resize_with_room<std::uint32_t>(loop_place_, e_.vertex_count(), 0);
  if (++loop_stamp_ == UINT32_MAX / kLoopPlaces)
    std::fill(loop_place_.begin(), loop_place_.end(), 0), loop_stamp_ = 1;
  const std::uint32_t base = loop_stamp_ * kLoopPlaces;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    std::uint32_t& p = loop_place_[loop[i]];
    marked_ = marked_ && p / kLoopPlaces != loop_stamp_;  // a vertex twice: the scan
    p = base + static_cast<std::uint32_t>(i);
  }
}

bool CycleCutter::loop_edge(std::span<const std::uint32_t> loop, std::uint32_t a, std::uint32_t b) const {
  const std::size_t n = loop.size();
  if (marked_) {
    if (a >= loop_place_.size() || b >= loop_place_.size()) return false;
    const std::uint32_t x = loop_place_[a], y = loop_place_[b];
    if (x / kLoopPlaces != loop_stamp_ || y / kLoopPlaces != loop_stamp_) return false;
    const std::uint32_t i = x % kLoopPlaces, j = y % kLoopPlaces;
    return (i + 1) % n == j || (j + 1) % n == i;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t x = loop[i], y = loop[(i + 1) % n];
    if ((x == a && y == b) || (x == b && y == a)) return true;
  }
  return false;
}

// The fan of each loop vertex on the left of the loop (from the triangle with the half-edge to the
// next loop vertex round to the previous one) and the rest of its triangles, on the right; false
// where the loop is not a cycle of the mesh's edges with two sides.
bool CycleCutter::fans_of(std::span<const std::uint32_t> loop) {
  const std::size_t n = loop.size();
  left_.assign(n, {});
  right_.assign(n, {});
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t y = loop[i], next = loop[(i + 1) % n], prev = loop[(i + n - 1) % n];
    e_.triangles_of(y, fan_);
    std::uint32_t t = e_.with_half_edge(y, next, fan_);
    bool closed = false;
    for (std::size_t step = 0; t != UINT32_MAX && step < fan_.size() && !closed; ++step) {
      left_[i].push_back(t);
      const std::uint32_t* c = e_.triangle(t);
      const std::uint32_t z = c[0] == y ? c[2] : c[1] == y ? c[0] : c[1];  // the corner before y
      closed = z == prev;
      t = e_.with_half_edge(y, z, fan_);
    }
    if (!closed || left_[i].size() >= fan_.size()) return false;
    for (const std::uint32_t f : fan_)
      if (std::find(left_[i].begin(), left_[i].end(), f) == left_[i].end()) right_[i].push_back(f);
  }
  for (const auto& l : left_)  // the sides agree (a manifold, oriented mesh)
    for (const std::uint32_t t : l)
      for (const auto& r : right_)
        if (std::find(r.begin(), r.end(), t) != r.end()) return false;
  return true;
}

// Whether the triangles reached from `fans` without crossing an edge of the loop are at most
// kSmallCutSide and none of `other` (the other side's fans); `region` receives them.
bool CycleCutter::small_side(const Fans& fans, const Fans& other, std::span<const std::uint32_t> loop,
                             std::vector<std::uint32_t>& region) {
  region.clear();
  auto seen = [&](std::uint32_t t) { return std::find(region.begin(), region.end(), t) != region.end(); };
  for (const auto& f : fans)
    for (const std::uint32_t t : f)
      if (!seen(t)) region.push_back(t);
  for (std::size_t i = 0; i < region.size(); ++i) {
    if (region.size() > kSmallCutSide) return false;
    const std::uint32_t t = region[i];
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = e_.triangle(t)[k], b = e_.triangle(t)[(k + 1) % 3];
      if (loop_edge(loop, a, b)) continue;
      e_.triangles_of(a, fan_);
      for (const std::uint32_t n : fan_)
        if (n != t && e_.has(n, b) && !seen(n)) {
          for (const auto& o : other)
            if (std::find(o.begin(), o.end(), n) != o.end()) return false;
          region.push_back(n);
        }
    }
  }
  return region.size() <= kSmallCutSide;
}

// Whether cutting along the loop would part its component: two searches over the triangles, one from
// each side's fans, never crossing a loop edge, a step each in turn; they meet (false) or one runs out
// (true), so a small side costs little.
bool CycleCutter::separating(std::span<const std::uint32_t> loop) {
  resize_with_room<std::uint32_t>(side_, e_.triangle_count(), 0);
  if (++stamp_ == UINT32_MAX / 2) std::fill(side_.begin(), side_.end(), 0), stamp_ = 1;
  const std::uint32_t mine[2] = {2 * stamp_, 2 * stamp_ + 1};
  std::size_t head[2] = {0, 0};
  for (int s = 0; s < 2; ++s) {
    queue_[s].clear();
    for (const auto& f : s == 0 ? left_ : right_)
      for (const std::uint32_t t : f)
        if (side_[t] / 2 != stamp_) side_[t] = mine[s], queue_[s].push_back(t);
  }
  for (;;) {
    for (std::uint32_t s = 0; s < 2; ++s) {
      if (head[s] == queue_[s].size()) return true;
      const std::uint32_t t = queue_[s][head[s]++];
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = e_.triangle(t)[k], b = e_.triangle(t)[(k + 1) % 3];
        if (loop_edge(loop, a, b)) continue;
        bool met = false;
        e_.for_each_triangle(a, [&](std::uint32_t n) {
          if (met || n == t || !e_.has(n, b)) return;
          if (side_[n] / 2 != stamp_)
            side_[n] = mine[s], queue_[s].push_back(n);
          else
            met = side_[n] != mine[s];
        });
        if (met) return false;
      }
    }
  }
}

// The mean of the fans' vertices other than `ends` (NAN where there is none).
P3 CycleCutter::ring_centre(const Fans& fans, std::span<const std::uint32_t> ends) const {
  P3 ring = {0, 0, 0};
  std::size_t count = 0;
  auto is_end = [&](std::uint32_t y) { return std::find(ends.begin(), ends.end(), y) != ends.end(); };
  for (const auto& f : fans)
    for (const std::uint32_t t : f)
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t y = e_.triangle(t)[k];
        if (is_end(y)) continue;
        const P3 p = e_.position(y);
        for (int d = 0; d < 3; ++d) ring[d] += p[d];
        ++count;
      }
  if (count == 0) return {NAN, NAN, NAN};
  for (double& r : ring) r /= static_cast<double>(count);
  return ring;
}

// Moves the loop's vertices `ends` (on the triangles `fans`) a third of the way from the loop's
// centre to the centre of the fans' other vertices.
void CycleCutter::separate(const Fans& fans, std::span<const std::uint32_t> ends) {
  const P3 ring = ring_centre(fans, ends);
  if (std::isnan(ring[0])) return;
  P3 centre = {0, 0, 0};
  const auto n = static_cast<double>(ends.size());
  for (const std::uint32_t y : ends) {
    const P3 p = e_.position(y);
    for (int d = 0; d < 3; ++d) centre[d] += p[d] / n;
  }
  for (const std::uint32_t y : ends) {
    P3 p = e_.position(y);
    for (int d = 0; d < 3; ++d) p[d] += (ring[d] - centre[d]) / 3.0;
    e_.move(y, p);
  }
}

// Scales the loop across the neck's axis (from the left side's next ring to the right side's) about
// its centre until its shortest edge is `length`; refused where it is that long already, where the
// axis is not defined, or where a triangle would cross another.
bool CycleCutter::widen(std::span<const std::uint32_t> loop, double length,
                        std::vector<std::uint32_t>& moved) {
  const P3 a = ring_centre(left_, loop), b = ring_centre(right_, loop);
  if (std::isnan(a[0]) || std::isnan(b[0])) return false;
  P3 axis = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double norm = distance(a, b);
  if (!(norm > 0.0)) return false;
  for (double& x : axis) x /= norm;
  const std::size_t n = loop.size();
  P3 centre = {0, 0, 0};
  for (const std::uint32_t y : loop)
    for (int d = 0; d < 3; ++d) centre[d] += e_.position(y)[d] / static_cast<double>(n);
  std::vector<P3> across(n);  // each vertex off the centre, across the axis
  for (std::size_t i = 0; i < n; ++i) {
    const P3 p = e_.position(loop[i]);
    P3 r = {p[0] - centre[0], p[1] - centre[1], p[2] - centre[2]};
    const double along = r[0] * axis[0] + r[1] * axis[1] + r[2] * axis[2];
    for (int d = 0; d < 3; ++d) r[d] -= along * axis[d];
    across[i] = r;
  }
  double shortest = INFINITY;
  for (std::size_t i = 0; i < n; ++i) shortest = std::min(shortest, distance(across[i], across[(i + 1) % n]));
  if (!(shortest > 0.0) || shortest >= length) return false;
  const double scale = length / shortest;
  saved_positions_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    saved_positions_[i] = e_.position(loop[i]);
    P3 p = saved_positions_[i];
    for (int d = 0; d < 3; ++d) p[d] += (scale - 1.0) * across[i][d];
    e_.move(loop[i], p);
  }
  const std::size_t before = moved.size();
  for (const auto& fans : {&left_, &right_})
    for (const auto& f : *fans) moved.insert(moved.end(), f.begin(), f.end());
  if (guard_.crosses(std::span<const std::uint32_t>(moved).subspan(before))) {
    for (std::size_t i = 0; i < n; ++i) e_.move(loop[i], saved_positions_[i]);
    moved.resize(before);
    return false;
  }
  guard_.insert(std::span<const std::uint32_t>(moved).subspan(before));
  return true;
}

std::uint32_t CycleCutter::new_vertex(const P3& p, std::uint32_t like) {
  const std::uint32_t v = e_.add_vertex(p);
  owner_.push_back(owner_[like]);
  return v;
}

// A cap over `ends` facing along the loop's order (reversed: against it): one triangle over three,
// else a fan round their mean.
void CycleCutter::cap(std::span<const std::uint32_t> ends, bool reversed, std::vector<std::uint32_t>& caps) {
  const std::size_t n = ends.size();
  if (n == 3) {
    caps.push_back(reversed ? e_.new_triangle(ends[0], ends[2], ends[1], scratch_)
                            : e_.new_triangle(ends[0], ends[1], ends[2], scratch_));
    return;
  }
  P3 mean = {0, 0, 0};
  for (const std::uint32_t y : ends) {
    const P3 p = e_.position(y);
    for (int d = 0; d < 3; ++d) mean[d] += p[d] / static_cast<double>(n);
  }
  const std::uint32_t c = new_vertex(mean, ends[0]);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t a = ends[i], b = ends[(i + 1) % n];
    caps.push_back(reversed ? e_.new_triangle(c, b, a, scratch_) : e_.new_triangle(c, a, b, scratch_));
  }
}

// Undoes a cut from the loop's saved triangles and positions: the caps die, the triangles of the
// left fans get the loop's vertices back (copies and centres are left on no triangle).
void CycleCutter::restore(std::span<const std::uint32_t> loop, std::size_t caps_before,
                          std::vector<std::uint32_t>& caps) {
  for (std::size_t c = caps_before; c < caps.size(); ++c) {
    for (int k = 0; k < 3; ++k) e_.clear_triangles(e_.triangle(caps[c])[k]);
    e_.kill(caps[c]);
  }
  caps.resize(caps_before);
  for (const std::uint32_t t : killed_) e_.revive(t);
  for (std::size_t i = 0; i < loop.size(); ++i) {
    e_.move(loop[i], saved_positions_[i]);
    e_.set_triangles(loop[i], saved_fans_[i], 0);
    for (const std::uint32_t t : saved_fans_[i])
      for (int k = 0; k < 3; ++k)
        for (std::size_t j = 0; j < copy_.size(); ++j)
          if (e_.triangle(t)[k] == copy_[j]) e_.triangle(t)[k] = loop[j];
  }
}

Cut CycleCutter::cut(std::span<const std::uint32_t> loop, CutSides sides, double max_perimeter,
                     std::vector<std::uint32_t>& caps) {
  const std::size_t n = loop.size();
  if (n < 3) return Cut::none;
  double perimeter = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    perimeter += distance(e_.position(loop[i]), e_.position(loop[(i + 1) % n]));
  tested_ = false;
  if (!(perimeter < max_perimeter) || !fans_of(loop)) return Cut::none;
  mark_loop(loop);  // for the side searches' loop_edge()
  const bool left_small = small_side(left_, right_, loop, region_);
  std::vector<std::uint32_t> right_region;
  const bool right_small = small_side(right_, left_, loop, right_region);
  if ((left_small || right_small) && (sides == CutSides::tunnel_only || (left_small && right_small)))
    return Cut::none;
  tested_ = !left_small && !right_small;
  if (!left_small && !right_small && separating(loop)) {  // a neck: parting it would split the component
    if (sides == CutSides::tunnel_only || n != 3) return Cut::none;
    return widen(loop, max_perimeter / 15.0, caps) ? Cut::widened : Cut::none;
  }
  saved_fans_.assign(n, {});
  saved_positions_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    saved_positions_[i] = e_.position(loop[i]);
    e_.triangles_of(loop[i], saved_fans_[i]);
  }
  const std::size_t caps_before = caps.size();
  edited_.clear();
  killed_.clear();
  copy_.clear();
  if (left_small || right_small) {
    killed_ = left_small ? region_ : right_region;
    for (const std::uint32_t t : killed_) e_.kill(t);
    const Fans& kept = left_small ? right_ : left_;
    for (std::size_t i = 0; i < n; ++i) e_.set_triangles(loop[i], kept[i], 0);
    cap(loop, !left_small, caps);
  } else {
    copy_.resize(n);
    std::vector<std::uint32_t>& copy = copy_;
    for (std::size_t i = 0; i < n; ++i) {
      copy[i] = new_vertex(e_.position(loop[i]), loop[i]);
      for (const std::uint32_t t : left_[i])
        for (int k = 0; k < 3; ++k)
          if (e_.triangle(t)[k] == loop[i]) e_.triangle(t)[k] = copy[i];
      e_.set_triangles(copy[i], left_[i], 0);
      e_.set_triangles(loop[i], right_[i], 0);
    }
    separate(left_, copy);
    separate(right_, loop);
    cap(copy, true, caps);
    cap(loop, false, caps);
    for (const auto& fans : {&left_, &right_})
      for (const auto& f : *fans) edited_.insert(edited_.end(), f.begin(), f.end());
  }
  edited_.insert(edited_.end(), caps.begin() + static_cast<std::ptrdiff_t>(caps_before), caps.end());
  if (guard_.crosses(edited_)) {
    restore(loop, caps_before, caps);
    return Cut::none;
  }
  guard_.insert(edited_);
  for (const std::uint32_t t : edited_)  // the rings the disk searches keep change round the cut
    for (int k = 0; k < 3; ++k)
      if (const std::uint32_t y = e_.triangle(t)[k]; y < ring_known_.size()) ring_known_[y] = 0;
  return Cut::cut;
}

// The vertices joined to v in their order round it (empty where its triangles are not one fan).
void CycleCutter::ordered_ring(std::uint32_t v, std::vector<std::uint32_t>& ring) {
  ring.clear();
  e_.triangles_of(v, fan_);
  if (fan_.empty()) return;
  auto after = [&](std::uint32_t t, int offset) {
    const std::uint32_t* x = e_.triangle(t);
    const int k = x[0] == v ? 0 : x[1] == v ? 1 : 2;
    return x[(k + offset) % 3];
  };
  const std::uint32_t first = after(fan_[0], 1);
  std::uint32_t y = first;
  for (std::size_t step = 0; step < fan_.size(); ++step) {
    ring.push_back(y);
    const std::uint32_t t = e_.with_half_edge(v, y, fan_);
    if (t == UINT32_MAX) return ring.clear();
    y = after(t, 2);
  }
  if (y != first) ring.clear();
}

std::size_t CycleCutter::cut_tunnels(std::span<const std::uint32_t> sources,
                                     std::span<const std::uint32_t> component, std::vector<long long>& euler,
                                     double max_perimeter, std::vector<std::uint32_t>& caps) {
  // Sources are kept kCover apart: a disk grown kCover further than half the perimeter from one meets
  // itself round every loop that passes within kCover of it and is shorter than the perimeter less
  // 2 kCover (its paths to the source lengthen it by up to that).
  const double cover = kCover * max_perimeter, radius = max_perimeter / 2.0 + cover;
  // Most disks never meet themselves (29K of 30K on the 1.9M Enright frame): each vertex they add joins
  // the disk along one arc of its ring, so the disk stays a topological disk, and every cycle in it
  // separates (cut() refuses those). Grown on to radius + reach, such a disk holds the whole disk of
  // every source within `reach` of its own, whose search could only find such cycles: those sources
  // are cleared (until a cut changes the mesh) and search only as far as they cover, for the marks
  // their whole search would have left.
  const double reach = kClearedReach * radius, grown = radius + reach;
  resize_with_room<std::uint8_t>(covered_, e_.vertex_count(), 0);
  cleared_.assign(e_.vertex_count(), 0);
  std::uint8_t clearing = 1;  // the cleared_ mark of the mesh since the last cut
  ring_vertex_.clear();
  ring_length_.clear();
  // Room for every vertex's ring at once (a closed mesh's rings hold 3 entries a triangle), touched
  // only as it is used: grown by doubling, the arrays were copied into fresh memory up to twice.
  ring_vertex_.reserve(3 * e_.triangle_count());
  ring_length_.reserve(3 * e_.triangle_count());
  ring_known_.clear();
  resize_with_room<std::uint8_t>(ring_known_, e_.vertex_count(), 0);
  std::size_t cuts = 0;
  // The disk's front: a binary min-heap of vertices by (distance, index), each once, its place kept in
  // its record, so that a shorter path moves it up instead of adding an entry. (dist, index) is a total
  // order, so the vertices leave it in the order the heap of (distance, vertex) pairs gave them.
  std::vector<FrontEntry>& heap = front_;
  auto before = [](const FrontEntry& a, const FrontEntry& b) {
    return a.dist < b.dist || (a.dist == b.dist && a.vertex < b.vertex);
  };
  auto place = [&](std::size_t i, const FrontEntry& x) {
    heap[i] = x, node_[x.vertex].slot = static_cast<std::uint32_t>(i);
  };
  auto up = [&](std::size_t i) {
    const FrontEntry x = heap[i];
    for (; i > 0 && before(x, heap[(i - 1) / 2]); i = (i - 1) / 2) place(i, heap[(i - 1) / 2]);
    place(i, x);
  };
  auto pop = [&] {
    const std::uint32_t top = heap[0].vertex;
    const FrontEntry last = heap.back();
    heap.pop_back();
    if (heap.empty()) return top;
    std::size_t i = 0;
    for (;;) {
      std::size_t c = 2 * i + 1;
      if (c >= heap.size()) break;
      if (c + 1 < heap.size() && before(heap[c + 1], heap[c])) ++c;
      if (!before(heap[c], last)) break;
      place(i, heap[c]);
      i = c;
    }
    place(i, last);
    return top;
  };
  std::vector<std::uint32_t> loop, other, nearest, fresh;
  for (std::size_t i = 0; i < sources.size(); ++i) {
    const std::uint32_t s = sources[i];
    if (euler[component[i]] >= 2 || covered_[s] || (s < tried_.size() && tried_[s])) continue;
    // A cleared source's disk only marks what it covers, as its whole search would have.
    const bool cleared = cleared_[s] == clearing;
    const double looked = cleared ? cover : radius, farthest = cleared ? cover : grown;
    const std::size_t nv = e_.vertex_count();
    resize_with_room<Node>(node_, nv);
    resize_with_room<std::uint32_t>(ancestor_, nv, 0);
    if (ring_known_.size() < nv) ring_known_.resize(nv, 0);  // the new vertices of a cut
    ++search_;
    heap.clear();
    node_[s].dist = 0.0, node_[s].parent = s, node_[s].reached = search_;
    heap.push_back({0.0, s}), node_[s].slot = 0;
    bool done = false, met = false;  // met: the front met itself (within radius, or beyond)
    near_.clear();
    while (!heap.empty() && !done) {
      if (met && heap[0].dist > looked) break;  // as far as the search looks for cycles
      const std::uint32_t d = pop();
      Node& dn = node_[d];
      const double d_dist = dn.dist;
      dn.added = search_;
      if (d_dist < cover && d < covered_.size()) covered_[d] = 1;
      if (d_dist <= reach) near_.push_back(d);
      if (!ring_known_[d]) {  // appended: a ring made again after a cut leaves its old one unused
        ordered_ring(d, fresh);
        dn.ring_first = static_cast<std::uint32_t>(ring_vertex_.size());
        dn.ring_count = static_cast<std::uint32_t>(fresh.size());
        for (const std::uint32_t y : fresh)
          ring_vertex_.push_back(y), ring_length_.push_back(distance(e_.position(d), e_.position(y)));
        ring_known_[d] = 1;
      }
      // Nothing below adds to the arrays (a cut only clears ring_known_).
      const std::uint32_t* ring = ring_vertex_.data() + dn.ring_first;
      const double* length = ring_length_.data() + dn.ring_first;
      const std::size_t m = dn.ring_count;
      if (m == 0) {
        met = true;  // no fan: nothing is known beyond it
        continue;
      }
      // The runs of ring vertices already in the disk: two or more, and the front has met itself.
      std::uint32_t arcs = 0;
      bool before = node_[ring[m - 1]].added == search_;
      for (std::size_t j = 0; j < m; ++j) {  // no modulo
        const bool in = node_[ring[j]].added == search_;
        arcs += in && !before;
        before = in;
      }
      const bool meets = d != s && arcs >= 2;
      met = met || meets;
      if (d_dist > looked) {  // beyond the cycles' reach: only whether the disk stays one
        if (met) break;
      } else if (!cleared && meets) {
        auto in_disk = [&](std::size_t j) { return node_[ring[j % m]].added == search_; };
        // The vertex of each run nearest the source.
        nearest.clear();
        std::size_t start = 0;
        while (!(in_disk(start) && !in_disk(start + m - 1))) ++start;
        for (std::size_t j = 0; j < m; ++j) {
          const std::uint32_t y = ring[(start + j) % m];
          if (node_[y].added != search_) continue;
          if (!in_disk(start + j + m - 1))  // it opens a run
            nearest.push_back(y);
          else if (node_[y].dist < node_[nearest.back()].dist)
            nearest.back() = y;
        }
        for (std::size_t p = 0; p < nearest.size() && !done; ++p)
          for (std::size_t q = p + 1; q < nearest.size() && !done; ++q) {
            const std::uint32_t a = nearest[p], b = nearest[q];
            for (std::uint32_t x = a;; x = node_[x].parent) {
              ancestor_[x] = search_;
              if (x == s) break;
            }
            other.clear();
            std::uint32_t lca = b;
            while (ancestor_[lca] != search_) other.push_back(lca), lca = node_[lca].parent;
            loop.assign(1, d);
            for (std::uint32_t x = a;; x = node_[x].parent) {
              loop.push_back(x);
              if (x == lca) break;
            }
            loop.insert(loop.end(), other.rbegin(), other.rend());
            for (std::uint32_t x = a;; x = node_[x].parent) {  // unmark for the next pair
              ancestor_[x] = 0;
              if (x == s) break;
            }
            // A loop mostly on the vertices of one tried before is that one again (from another source).
            std::size_t known = 0;
            for (const std::uint32_t x : loop) known += x < tried_.size() && tried_[x];
            if (loop.size() < 3 || 2 * known > loop.size()) continue;
            if (cut(loop, CutSides::tunnel_only, max_perimeter, caps) == Cut::cut) {
              ++cuts;
              euler[component[i]] += 2;
              done = true;
              if (++clearing == 0) std::fill(cleared_.begin(), cleared_.end(), 0), clearing = 1;
            } else if (tested_) {
              resize_with_room<std::uint8_t>(tried_, e_.vertex_count(), 0);
              for (const std::uint32_t x : loop) tried_[x] = 1;
            }
          }
        if (done) break;
      }
      for (std::size_t j = 0; j < m; ++j) {
        const std::uint32_t y = ring[j];
        Node& ny = node_[y];
        if (ny.added == search_) continue;
        const double nd = d_dist + length[j];  // distance(d, y), kept with the ring
        if (nd > farthest) continue;
        if (ny.reached != search_) {
          ny.reached = search_, ny.dist = nd, ny.parent = d;
          heap.push_back({nd, y});
          up(heap.size() - 1);
        } else if (nd < ny.dist) {
          ny.dist = nd, ny.parent = d;
          heap[ny.slot].dist = nd;
          up(ny.slot);
        }
      }
    }
    if (!met && !done && !cleared)
      for (const std::uint32_t v : near_)
        if (v < cleared_.size()) cleared_[v] = clearing;  // (a cut's new vertices are no sources)
  }
  return cuts;
}

}  // namespace brink::surface
