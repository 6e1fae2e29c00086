// CollapseBound: the removed input vertices each face answers for, and the local tests of a collapse.
#include "surface/decimate_bound.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace brink::surface {
namespace {

using P = std::array<double, 3>;

P sub(const P& a, const P& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const P& a, const P& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
P lerp(const P& a, const P& b, double t) {
  return {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])};
}

// Squared distance from p to the triangle abc: the closest point by the Voronoi regions of its
// corners and edges (Ericson, Real-Time Collision Detection, 5.1.5).
double squared_distance(const P& p, const P& a, const P& b, const P& c) {
  const P ab = sub(b, a), ac = sub(c, a), ap = sub(p, a);
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  const auto to = [&](const P& q) {
    const P d = sub(p, q);
    return dot(d, d);
  };
  if (d1 <= 0 && d2 <= 0) return to(a);
  const P bp = sub(p, b);
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return to(b);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return to(lerp(a, b, d1 / (d1 - d3)));
  const P cp = sub(p, c);
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return to(c);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return to(lerp(a, c, d2 / (d2 - d6)));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return to(lerp(b, c, (d4 - d3) / ((d4 - d3) + (d5 - d6))));
  const double denominator = va + vb + vc;
  if (!(denominator > 0)) {  // a zero-area triangle: its longest edge
    return std::min({to(lerp(a, b, std::clamp(d1 / std::max(dot(ab, ab), 1e-300), 0.0, 1.0))),
                     to(lerp(a, c, std::clamp(d2 / std::max(dot(ac, ac), 1e-300), 0.0, 1.0))),
                     to(lerp(b, c, std::clamp(dot(sub(c, b), bp) / std::max(dot(sub(c, b), sub(c, b)), 1e-300),
                                              0.0, 1.0)))});
  }
  const double v = vb / denominator, w = vc / denominator;
  return to({a[0] + ab[0] * v + ac[0] * w, a[1] + ab[1] * v + ac[1] * w, a[2] + ab[2] * v + ac[2] * w});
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
      bound2_(max_error * max_error),
      assigned_(mesh.number_of_faces() + mesh.number_of_removed_faces()) {
  around_start_.assign(input.vertex_count() + 1, 0);
  for (const std::uint32_t v : triangles_) ++around_start_[v + 1];
  for (std::size_t v = 0; v < input.vertex_count(); ++v) around_start_[v + 1] += around_start_[v];
  around_.resize(triangles_.size());
  std::vector<std::uint32_t> next(around_start_.begin(), around_start_.end() - 1);
  for (std::size_t i = 0; i < triangles_.size(); ++i)
    around_[next[triangles_[i]]++] = static_cast<std::uint32_t>(i / 3);
}

bool CollapseBound::near_input(const P& x, const std::vector<std::uint32_t>& seeds) const {
  for (const std::uint32_t s : seeds)
    for (std::uint32_t i = around_start_[s]; i < around_start_[s + 1]; ++i) {
      const std::uint32_t* t = &triangles_[3 * std::size_t(around_[i])];
      if (squared_distance(x, input_point(t[0]), input_point(t[1]), input_point(t[2])) <= bound2_) return true;
    }
  return false;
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
    const auto near = [&](const std::array<P, 3>& t) { return squared_distance(x, t[0], t[1], t[2]) <= bound2_; };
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
  for (const auto& t : created) {
    const P centre = {(t[0][0] + t[1][0] + t[2][0]) / 3, (t[0][1] + t[1][1] + t[2][1]) / 3,
                      (t[0][2] + t[1][2] + t[2][2]) / 3};
    if (!near_input(centre, seeds_)) return false;
    for (int c = 0; c < 3; ++c)
      if (!near_input(lerp(t[c], t[(c + 1) % 3], 0.5), seeds_) || !near_input(lerp(centre, t[c], 0.5), seeds_))
        return false;
  }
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
