// CollapseBound: the removed input vertices each face answers for, and the local tests of a collapse.
#include "surface/decimate_bound.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "spatial/triangle_nearest.hpp"

namespace brink::surface {
namespace {

using P = std::array<double, 3>;

P lerp(const P& a, const P& b, double t) {
  return {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])};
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
      const P e = input_point(triangles_[t + c]) - input_point(triangles_[t + (c + 1) % 3]);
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
  using F = TriangleFeature;
  F closest = F::kInside;
  const auto distance = [&](std::uint32_t t) {
    const std::uint32_t* c = &triangles_[3 * std::size_t(t)];
    const TriangleNearest n = nearest_on_triangle(x, input_point(c[0]), input_point(c[1]), input_point(c[2]));
    closest = n.feature;
    return squared_distance<3>(x, n.point);
  };
  // Test points come in rows: walk from the input triangle that held the last one towards x, across
  // the edge closest to x or around the corner closest to it, while that comes nearer (a tighter
  // bound for segment_near_input's cone), for a few steps.
  std::uint32_t t = last_near_;
  double d = distance(t);
  for (int step = 0; step < kWalkSteps && closest != F::kInside; ++step) {
    const std::uint32_t* c = &triangles_[3 * std::size_t(t)];
    const std::uint32_t u = c[closest == F::kCornerB || closest == F::kEdgeBC ? 1
                              : closest == F::kCornerC                        ? 2
                                                                              : 0];
    const std::uint32_t w = closest == F::kEdgeAB                            ? c[1]
                            : closest == F::kEdgeAC || closest == F::kEdgeBC ? c[2]
                                                                             : u;
    std::uint32_t next = t;
    double nearest = d;
    F next_closest = closest;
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
  const P e = (to - from);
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
    const P e = t[(c + 1) % 3] - t[c];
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
      return squared_distance_to_triangle(x, t[0], t[1], t[2]) <= bound2_;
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
      const double d = squared_distance_to_triangle(x, t[0], t[1], t[2]);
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
      largest = std::max(largest, squared_distance_to_triangle(input_point(q), t[0], t[1], t[2]));
  }
  return std::sqrt(largest);
}

}  // namespace brink::surface
