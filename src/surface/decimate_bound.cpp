// CollapseBound: the removed input vertices each face answers for, and the local tests of a collapse.
#include "surface/decimate_bound.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace brink::surface {
namespace {

using P = std::array<double, 3>;

P sub(const P& a, const P& b) {
  return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
double dot(const P& a, const P& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
P lerp(const P& a, const P& b, double t) {
  return {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])};
}

// The part of a triangle closest to a point: a corner, an edge or the inside.
enum Feature : int { kCornerA, kCornerB, kCornerC, kEdgeAB, kEdgeAC, kEdgeBC, kInside };

// Squared distance from p to the triangle abc, and the part of it closest to p: the Voronoi regions
// of its corners and edges (Ericson, Real-Time Collision Detection, 5.1.5).
double squared_distance(const P& p, const P& a, const P& b, const P& c, Feature& closest) {
  const P ab = sub(b, a), ac = sub(c, a), ap = sub(p, a);
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  const auto to = [&](const P& q, Feature f) {
    closest = f;
    const P d = sub(p, q);
    return dot(d, d);
  };
  if (d1 <= 0 && d2 <= 0) return to(a, kCornerA);
  const P bp = sub(p, b);
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return to(b, kCornerB);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return to(lerp(a, b, d1 / (d1 - d3)), kEdgeAB);
  const P cp = sub(p, c);
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return to(c, kCornerC);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return to(lerp(a, c, d2 / (d2 - d6)), kEdgeAC);
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return to(lerp(b, c, (d4 - d3) / ((d4 - d3) + (d5 - d6))), kEdgeBC);
  const double denominator = va + vb + vc;
  if (!(denominator > 0)) {  // a zero-area triangle: the nearest of its edges
    const P bc = sub(c, b);
    const auto along = [](const P& e, const P& from) {
      return std::clamp(dot(e, from) / std::max(dot(e, e), 1e-300), 0.0, 1.0);
    };
    return std::min({to(lerp(a, b, along(ab, ap)), kInside), to(lerp(a, c, along(ac, ap)), kInside),
                     to(lerp(b, c, along(bc, bp)), kInside)});
  }
  const double v = vb / denominator, w = vc / denominator;
  return to({a[0] + ab[0] * v + ac[0] * w, a[1] + ab[1] * v + ac[1] * w, a[2] + ab[2] * v + ac[2] * w},
            kInside);
}

double squared_distance(const P& p, const P& a, const P& b, const P& c) {
  Feature unused;
  return squared_distance(p, a, b, c, unused);
}

P point_of(const DecimateMesh& m, CollapseBound::Vertex v) {
  const DecimatePoint& q = m.point(v);
  return {q.x(), q.y(), q.z()};
}

// The corners of face f.
std::array<P, 3> corners(const DecimateMesh& m, CollapseBound::Face f) {
  const auto h = m.halfedge(f);
  return {point_of(m, m.source(h)), point_of(m, m.target(h)), point_of(m, m.target(m.next(h)))};
}

}  // namespace

CollapseBound::CollapseBound(const SurfaceMesh& input, const DecimateMesh& mesh,
                             DecimateMesh::Property_map<Vertex, std::uint32_t> input_index, double max_error)
    : xyz_(input.vertices),
      triangles_(input.triangles),
      input_index_(input_index),
      max_error_(max_error),
      bound2_(max_error * max_error),
      test_point2_(kTestPointShare * kTestPointShare * max_error * max_error),
      assigned_(mesh.number_of_faces() + mesh.number_of_removed_faces()) {
  around_start_.assign(input.vertex_count() + 1, 0);
  for (const std::uint32_t v : triangles_) ++around_start_[v + 1];
  for (std::size_t v = 0; v < input.vertex_count(); ++v) around_start_[v + 1] += around_start_[v];
  // The median input edge (each edge of a closed mesh twice, once from each side).
  std::vector<double> lengths;
  lengths.reserve(triangles_.size());
  for (std::size_t t = 0; t < triangles_.size(); t += 3)
    for (int c = 0; c < 3; ++c) {
      const P e = sub(input_point(triangles_[t + c]), input_point(triangles_[t + (c + 1) % 3]));
      lengths.push_back(dot(e, e));
    }
  if (!lengths.empty()) {
    std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
    spacing_ = std::sqrt(lengths[lengths.size() / 2]);
  }
  if (!(spacing_ > 0.0)) spacing_ = max_error;
  around_.resize(triangles_.size());
  std::vector<std::uint32_t> next(around_start_.begin(), around_start_.end() - 1);
  for (std::size_t i = 0; i < triangles_.size(); ++i)
    around_[next[triangles_[i]]++] = static_cast<std::uint32_t>(i / 3);
}

double CollapseBound::near_input(const P& x, double within2) {
  constexpr double kFar = std::numeric_limits<double>::infinity();
  if (triangles_.empty()) return kFar;
  Feature closest = kInside;
  const auto distance = [&](std::uint32_t t) {
    const std::uint32_t* c = &triangles_[3 * std::size_t(t)];
    return squared_distance(x, input_point(c[0]), input_point(c[1]), input_point(c[2]), closest);
  };
  // Test points come in rows: walk from the input triangle that held the last one towards x, across
  // the edge closest to x or around the corner closest to it, while that comes nearer (a tighter
  // bound for segment_near_input's cone), for a few steps.
  std::uint32_t t = last_near_;
  double d = distance(t);
  for (int step = 0; step < kWalkSteps && closest != kInside; ++step) {
    const std::uint32_t* c = &triangles_[3 * std::size_t(t)];
    const std::uint32_t u = c[closest == kCornerB || closest == kEdgeBC ? 1 : closest == kCornerC ? 2 : 0];
    const std::uint32_t w = closest == kEdgeAB ? c[1] : closest == kEdgeAC || closest == kEdgeBC ? c[2] : u;
    std::uint32_t next = t;
    double nearest = d;
    Feature next_closest = closest;
    for (std::uint32_t i = around_start_[u]; i < around_start_[u + 1]; ++i) {
      const std::uint32_t o = around_[i];
      if (o == t) continue;
      const std::uint32_t* oc = &triangles_[3 * std::size_t(o)];
      if (w != u && oc[0] != w && oc[1] != w && oc[2] != w) continue;  // across the edge uw only
      if (const double e = distance(o); e < nearest) nearest = e, next = o, next_closest = closest;
    }
    if (next == t) break;
    t = next, d = nearest, closest = next_closest;
  }
  if (d <= within2) return last_near_ = t, d;
  for (const std::uint32_t s : seeds_)
    for (std::uint32_t i = around_start_[s]; i < around_start_[s + 1]; ++i)
      if (const double d = distance(around_[i]); d <= within2) return last_near_ = around_[i], d;
  return kFar;
}

bool CollapseBound::segment_near_input(const P& from, double d_from, const P& to, double d_to, int depth) {
  // The distance to the input is 1-Lipschitz, so between two points it stays below the cone over
  // them: at most (d_from + d_to + length) / 2.
  const P e = sub(to, from);
  const double length = std::sqrt(dot(e, e));
  if (d_from + d_to + length <= 2 * max_error_) return true;
  if (depth == kMaxEdgeDepth) return false;
  const P middle = lerp(from, to, 0.5);
  const double d2 = near_input(middle, bound2_);
  if (!(d2 <= bound2_)) return false;
  const double d = std::sqrt(d2);
  return segment_near_input(from, d_from, middle, d, depth + 1) &&
         segment_near_input(middle, d, to, d_to, depth + 1);
}

bool CollapseBound::interior_near_input(const std::array<P, 3>& t) {
  double longest = 0.0;
  for (int c = 0; c < 3; ++c) {
    const P e = sub(t[(c + 1) % 3], t[c]);
    longest = std::max(longest, dot(e, e));
  }
  const int n = std::clamp(static_cast<int>(std::ceil(std::sqrt(longest) / spacing_)), 3, kMaxSteps);
  for (int i = 1; i < n; ++i)
    for (int j = 1; i + j < n; ++j) {
      const double a = double(i) / n, b = double(j) / n, c = 1.0 - a - b;
      const P x = {a * t[0][0] + b * t[1][0] + c * t[2][0], a * t[0][1] + b * t[1][1] + c * t[2][1],
                   a * t[0][2] + b * t[1][2] + c * t[2][2]};
      if (!(near_input(x, test_point2_) <= test_point2_)) return false;
    }
  return true;
}

bool CollapseBound::allows(const DecimateMesh& m, Vertex removed, Vertex kept) {
  fan_.clear();
  pending_.assign(1, input_index_[removed]);
  seeds_.assign({input_index_[kept], input_index_[removed]});
  const P k = point_of(m, kept);
  // The new triangles: each face around the removed vertex with it replaced by the kept one, but for
  // the two on the collapsed edge, which go.
  std::vector<std::array<P, 3>> created;
  for (const auto h : CGAL::halfedges_around_target(m.halfedge(removed), m)) {
    const Face f = m.face(h);
    fan_.push_back(f);
    pending_.insert(pending_.end(), assigned_[f.idx()].begin(), assigned_[f.idx()].end());
    const Vertex a = m.source(h), b = m.target(m.next(h));
    seeds_.push_back(input_index_[a]);
    if (a == kept || b == kept) continue;
    created.push_back({point_of(m, a), k, point_of(m, b)});
  }
  // Input vertices to the result: every pending point within the bound of a face around the kept
  // vertex after the collapse (a new triangle, or one of the kept vertex's that stays).
  std::vector<std::array<P, 3>> staying;
  bool staying_listed = false;
  for (const std::uint32_t q : pending_) {
    const P x = input_point(q);
    const auto near = [&](const std::array<P, 3>& t) {
      return squared_distance(x, t[0], t[1], t[2]) <= bound2_;
    };
    if (std::any_of(created.begin(), created.end(), near)) continue;
    if (!staying_listed) {
      for (const auto h : CGAL::halfedges_around_target(m.halfedge(kept), m)) {
        const Vertex a = m.source(h), b = m.target(m.next(h));
        if (a != removed && b != removed) staying.push_back(corners(m, m.face(h)));
      }
      staying_listed = true;
    }
    if (!std::any_of(staying.begin(), staying.end(), near)) return false;
  }
  // The result to the input: test points of each new triangle near the input triangles around the
  // triangle's corners, the removed vertex and the points its faces answered for.
  seeds_.insert(seeds_.end(), pending_.begin() + 1, pending_.end());
  for (const auto& t : created)
    if (!segment_near_input(t[1], 0.0, t[0], 0.0, 0) || !interior_near_input(t)) return false;
  return true;
}

void CollapseBound::commit(const DecimateMesh& m, Vertex kept) {
  ++collapses_;
  for (const Face f : fan_) assigned_[f.idx()].clear();
  std::vector<std::pair<Face, std::array<P, 3>>> around;
  for (const auto h : CGAL::halfedges_around_target(m.halfedge(kept), m))
    around.emplace_back(m.face(h), corners(m, m.face(h)));
  for (const std::uint32_t q : pending_) {
    const P x = input_point(q);
    double best = std::numeric_limits<double>::infinity();
    Face nearest;
    for (const auto& [f, t] : around) {
      const double d = squared_distance(x, t[0], t[1], t[2]);
      if (d < best) best = d, nearest = f;
    }
    assigned_[nearest.idx()].push_back(q);
  }
}

double CollapseBound::largest_vertex_error(const DecimateMesh& m) const {
  double largest = 0.0;
  for (const Face f : m.faces()) {
    const auto t = corners(m, f);
    for (const std::uint32_t q : assigned_[f.idx()])
      largest = std::max(largest, squared_distance(input_point(q), t[0], t[1], t[2]));
  }
  return std::sqrt(largest);
}

}  // namespace brink::surface
