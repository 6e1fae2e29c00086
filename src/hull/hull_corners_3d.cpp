// Corners of a 3D point set by an incremental (Quickhull-style) hull on exact orientations, made for
// the 30-400 point sets of the visibility test: flat arrays reused per thread, no allocation once warm.
//
// Points on or inside the current hull (orientation <= 0 against every face) are dropped at once:
// they lie in the closed hull and can never be corners. Coplanar neighbours can leave a vertex in the
// middle of a flat face or edge, so the vertices are filtered at the end: a vertex is a corner exactly
// when its incident triangles span at least three distinct planes (a cone with at most two boundary
// planes contains a line through its apex). Sets that span no volume go to the reference routine.
#include <algorithm>
#include <cmath>
#include <limits>

#include "hull/exact_orientation.hpp"
#include "hull/hull_corners.hpp"

namespace brink {
namespace {

using Point = ExactKernel::Point_3;
constexpr std::int32_t none = -1;

struct Face {
  std::uint32_t v[3];
  std::int32_t adj[3];           // adj[e]: the face across edge v[e] -> v[(e + 1) % 3]
  Vec<3> normal;                 // floating point: (b - a) x (c - a)
  double offset;                 // normal . a, so that height(q) = normal . q - offset
  std::int32_t outside = none;   // head of the list of points strictly above this face
  std::int32_t farthest = none;  // the highest of them
  double farthest_height = 0.0;
  bool alive = true;
  // 1 visible from the apex being added, 2 checked and not visible. Not a byte: a store through a
  // character type may alias anything, and would make the compiler reload every vector's pointer.
  std::int32_t mark = 0;
};

// A horizon edge u -> w of a visible face, and the face beyond it (which keeps that edge as its edge
// `slot`, running w -> u).
struct HorizonEdge {
  std::uint32_t u, w;
  std::int32_t beyond;
  int slot;
};

class IncrementalHull {
 public:
  // False when the points span no volume (or the hull met a case it does not handle).
  bool build(std::span<const Vec<3>> points);
  void corners(std::vector<std::uint32_t>& out);

 private:
  bool initial_simplex(std::uint32_t s[4]);
  std::int32_t add_face(std::uint32_t a, std::uint32_t b, std::uint32_t c);
  int orient(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) const;
  // Sign of q against the plane of f: the stored plane decides when the height is clear of the
  // rounding bound, the exact orientation otherwise. `h` receives the floating-point height.
  int side(const Face& f, std::uint32_t q, double& h) const {
    h = height(f, q);
    if (h > plane_certain_) return 1;
    if (h < -plane_certain_) return -1;
    return orient(f.v[0], f.v[1], f.v[2], q);
  }
  int side(const Face& f, std::uint32_t q) const {
    double h;
    return side(f, q, h);
  }
  bool above(const Face& f, std::uint32_t q) const { return side(f, q) > 0; }
  double height(const Face& f, std::uint32_t q) const {
    return f.normal[0] * x_[q][0] + f.normal[1] * x_[q][1] + f.normal[2] * x_[q][2] - f.offset;
  }
  void assign(std::uint32_t q, std::span<const std::int32_t> candidates);
  bool add_apex(std::int32_t face);
  bool coplanar_faces(const Face& f, const Face& g) const;

  std::span<const Vec<3>> x_;
  Point exact(std::uint32_t i) const { return Point(x_[i][0], x_[i][1], x_[i][2]); }
  // Set when some sign needed exact arithmetic: coplanar points may then hide non-corners among the
  // vertices. While it stays clear, every vertex is a corner (see corners()).
  mutable bool uncertain_ = false;
  double certain_ = -1.0;  // |det| above this has a certain sign; < 0: always ask CGAL
  // The same for height(), the determinant through a face's plane; infinite (always ask orient())
  // when the set is out of the bound's range.
  double plane_certain_ = std::numeric_limits<double>::infinity();
  std::vector<Face> faces_;
  std::vector<std::int32_t> next_;  // outside-list links, per point
  std::vector<std::int32_t> visible_, new_faces_, pending_, reassign_;
  std::vector<HorizonEdge> horizon_;
  std::vector<std::uint32_t> vertices_;         // scratch of corners()
  std::vector<std::int32_t> face_from_vertex_;  // new face whose horizon edge starts at a vertex
  std::vector<std::uint8_t> is_vertex_;         // per point, in corners()
  std::vector<std::vector<std::int32_t>> incident_;
};

// The semi-static filter of CGAL's Orientation_3, with the bound taken once for the whole set from its
// extent (an upper bound of every coordinate difference), so each test costs one determinant.
int IncrementalHull::orient(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) const {
  if (certain_ >= 0.0) {
    const Vec<3>& p = x_[a];
    const double det =
        CGAL::determinant(x_[b][0] - p[0], x_[b][1] - p[1], x_[b][2] - p[2], x_[c][0] - p[0], x_[c][1] - p[1],
                          x_[c][2] - p[2], x_[d][0] - p[0], x_[d][1] - p[1], x_[d][2] - p[2]);
    if (det > certain_) return 1;
    if (det < -certain_) return -1;
  }
  uncertain_ = true;
  return orientation(exact(a), exact(b), exact(c), exact(d));
}

// Inlined by force: as a call it made the insertion loop reload every vector's pointer after each new
// face (5% of the instructions).
inline __attribute__((always_inline)) std::int32_t IncrementalHull::add_face(std::uint32_t a, std::uint32_t b,
                                                                             std::uint32_t c) {
  Face& f = faces_.emplace_back();
  f.v[0] = a;
  f.v[1] = b;
  f.v[2] = c;
  f.adj[0] = f.adj[1] = f.adj[2] = none;
  const Vec<3> u = x_[b] - x_[a], w = x_[c] - x_[a];
  f.normal = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
  f.offset = f.normal[0] * x_[a][0] + f.normal[1] * x_[a][1] + f.normal[2] * x_[a][2];
  return static_cast<std::int32_t>(faces_.size() - 1);
}

bool IncrementalHull::initial_simplex(std::uint32_t s[4]) {
  const std::uint32_t n = static_cast<std::uint32_t>(x_.size());
  s[0] = s[1] = s[2] = s[3] = 0;
  for (std::uint32_t i = 1; i < n; ++i) {
    if (x_[i] < x_[s[0]]) s[0] = i;
    if (x_[s[1]] < x_[i]) s[1] = i;
  }
  if (x_[s[0]] == x_[s[1]]) return false;
  // Farthest from the line, then from the plane, in floating point; exactness is checked after.
  const Vec<3> d = x_[s[1]] - x_[s[0]];
  double best = -1.0;
  for (std::uint32_t i = 0; i < n; ++i) {
    const Vec<3> r = x_[i] - x_[s[0]];
    const Vec<3> c{r[1] * d[2] - r[2] * d[1], r[2] * d[0] - r[0] * d[2], r[0] * d[1] - r[1] * d[0]};
    if (squared_norm<3>(c) > best) best = squared_norm<3>(c), s[2] = i;
  }
  if (CGAL::collinear(exact(s[0]), exact(s[1]), exact(s[2]))) {
    std::uint32_t i = 0;
    while (i < n && CGAL::collinear(exact(s[0]), exact(s[1]), exact(i))) ++i;
    if (i == n) return false;
    s[2] = i;
  }
  const std::int32_t base = add_face(s[0], s[1], s[2]);
  best = -1.0;
  for (std::uint32_t i = 0; i < n; ++i) {
    const double h = std::abs(height(faces_[base], i));
    if (h > best) best = h, s[3] = i;
  }
  faces_.clear();
  if (orient(s[0], s[1], s[2], s[3]) == 0) {
    std::uint32_t i = 0;
    while (i < n && orient(s[0], s[1], s[2], i) == 0) ++i;
    if (i == n) return false;
    s[3] = i;
  }
  return true;
}

void IncrementalHull::assign(std::uint32_t q, std::span<const std::int32_t> candidates) {
  for (const std::int32_t f : candidates) {
    Face& face = faces_[f];
    double h;
    if (side(face, q, h) > 0) {
      next_[q] = face.outside;
      face.outside = static_cast<std::int32_t>(q);
      // The first point above is taken whatever its height: out of the bounds' range heights may be
      // NaN (overflow), and the sign came from exact arithmetic anyway.
      if (face.farthest == none || h > face.farthest_height) {
        face.farthest = static_cast<std::int32_t>(q);
        face.farthest_height = h;
      }
      return;
    }
  }
  // Not above any candidate face: inside the closed hull, never a corner.
}

bool IncrementalHull::build(std::span<const Vec<3>> points) {
  x_ = points;
  const std::uint32_t n = static_cast<std::uint32_t>(points.size());
  faces_.clear();
  if (n < 4) return false;
  uncertain_ = false;
  Vec<3> lo = points[0], hi = points[0];
  for (const auto& x : points)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], x[k]), hi[k] = std::max(hi[k], x[k]);
  // CGAL's bound 5.1107127829973299e-15 * maxx * maxy * maxz, with the extent standing for the largest
  // difference (1% margin for the rounding of the extent itself), within CGAL's range checks.
  double extent[3];
  for (int k = 0; k < 3; ++k) extent[k] = (hi[k] - lo[k]) * 1.01;
  const double smallest = std::min({extent[0], extent[1], extent[2]});
  const double largest = std::max({extent[0], extent[1], extent[2]});
  double magnitude[3];  // bounds |x_k| of every point
  for (int k = 0; k < 3; ++k) magnitude[k] = std::max(std::abs(lo[k]), std::abs(hi[k])) * 1.01;
  const bool in_range =
      smallest > 1e-97 && largest < 1e102 && std::max({magnitude[0], magnitude[1], magnitude[2]}) < 1e102;
  certain_ = in_range ? 5.1107127829973299e-15 * extent[0] * extent[1] * extent[2] : -1.0;
  // height() = n . q - n . a with n = (b - a) x (c - a). With u = 2^-53, N_k = E_(k+1) E_(k+2) bounding
  // |n_k| / 2 and M_k bounding |x_k|: each rounded n_k is off by at most 8 u N_k, each dot product by
  // 14 u sum N_k M_k, the subtraction adds 4 u sum N_k M_k; 32 u in all, doubled for the second order.
  const double spread = extent[1] * extent[2] * magnitude[0] + extent[2] * extent[0] * magnitude[1] +
                        extent[0] * extent[1] * magnitude[2];
  plane_certain_ = in_range ? 64.0 * 0x1p-53 * spread : std::numeric_limits<double>::infinity();
  std::uint32_t s[4];
  if (!initial_simplex(s)) return false;
  // Orient the base triangle so that the fourth point is beneath it, then close the tetrahedron.
  if (orient(s[0], s[1], s[2], s[3]) > 0) std::swap(s[1], s[2]);
  const std::uint32_t a = s[0], b = s[1], c = s[2], d = s[3];
  const std::int32_t f0 = add_face(a, b, c), f1 = add_face(a, d, b), f2 = add_face(b, d, c),
                     f3 = add_face(c, d, a);
  faces_[f0].adj[0] = f1, faces_[f0].adj[1] = f2, faces_[f0].adj[2] = f3;
  faces_[f1].adj[0] = f3, faces_[f1].adj[1] = f2, faces_[f1].adj[2] = f0;
  faces_[f2].adj[0] = f1, faces_[f2].adj[1] = f3, faces_[f2].adj[2] = f0;
  faces_[f3].adj[0] = f2, faces_[f3].adj[1] = f1, faces_[f3].adj[2] = f0;

  next_.assign(n, none);
  face_from_vertex_.assign(n, none);
  const std::int32_t first[4] = {f0, f1, f2, f3};
  for (std::uint32_t q = 0; q < n; ++q)
    if (q != a && q != b && q != c && q != d) assign(q, first);
  pending_.assign(first, first + 4);
  while (!pending_.empty()) {
    const std::int32_t f = pending_.back();
    pending_.pop_back();
    if (faces_[f].alive && faces_[f].outside != none && !add_apex(f)) return false;
  }
  return true;
}

// Adds the farthest point above `face`: removes the faces it sees and cones the horizon to it.
bool IncrementalHull::add_apex(std::int32_t face) {
  const std::uint32_t apex = static_cast<std::uint32_t>(faces_[face].farthest);
  // Faces strictly visible from the apex form a disc; its boundary edges are the horizon.
  // No face is made during the search, so a plain pointer to them stays valid; unlike the vector's
  // own, the compiler can keep it in a register across the push_backs.
  Face* const faces = faces_.data();
  visible_.assign(1, face);
  faces[face].mark = 1;
  horizon_.clear();
  for (std::size_t k = 0; k < visible_.size(); ++k) {
    const std::int32_t g = visible_[k];
    for (int e = 0; e < 3; ++e) {
      const std::int32_t h = faces[g].adj[e];
      Face& beyond = faces[h];
      if (beyond.mark == 0) {
        beyond.mark = above(beyond, apex) ? 1 : 2;
        if (beyond.mark == 1) visible_.push_back(h);
      }
      if (beyond.mark == 2) {
        const int slot = beyond.adj[0] == g ? 0 : beyond.adj[1] == g ? 1 : 2;
        horizon_.push_back({faces[g].v[e], faces[g].v[(e + 1) % 3], h, slot});
      }
    }
  }
  bool ok = true;
  new_faces_.clear();
  for (const HorizonEdge& edge : horizon_) {
    const std::uint32_t u = edge.u;
    const std::int32_t nf = add_face(u, edge.w, apex);
    faces_[nf].adj[0] = edge.beyond;
    faces_[edge.beyond].adj[edge.slot] = nf;
    ok = ok && face_from_vertex_[u] == none;  // a horizon that is not a simple cycle
    face_from_vertex_[u] = nf;
    new_faces_.push_back(nf);
  }
  for (const std::int32_t nf : new_faces_) {
    const std::int32_t next_face = face_from_vertex_[faces_[nf].v[1]];
    ok = ok && next_face != none;
    if (next_face == none) continue;
    faces_[nf].adj[1] = next_face;  // edge w -> apex meets the face of edge (w, .) along apex -> w
    faces_[next_face].adj[2] = nf;
    // Two new faces meet along apex -> w; a certain side here means they are not coplanar (the fast
    // path of corners() needs every pair of adjacent faces checked so).
    if (!uncertain_) side(faces_[nf], faces_[next_face].v[1]);
  }
  for (const std::int32_t nf : new_faces_) face_from_vertex_[faces_[nf].v[0]] = none;
  for (const HorizonEdge& edge : horizon_) faces_[edge.beyond].mark = 0;
  reassign_.clear();
  for (const std::int32_t g : visible_) {
    Face& dead = faces_[g];
    for (std::int32_t q = dead.outside; q != none; q = next_[q])
      if (static_cast<std::uint32_t>(q) != apex) reassign_.push_back(q);
    dead.alive = false;
    dead.outside = none;
    dead.mark = 0;
  }
  if (!ok) return false;
  for (const std::int32_t q : reassign_) assign(static_cast<std::uint32_t>(q), new_faces_);
  for (const std::int32_t nf : new_faces_)
    if (faces_[nf].outside != none) pending_.push_back(nf);
  return true;
}

bool IncrementalHull::coplanar_faces(const Face& f, const Face& g) const {
  for (const std::uint32_t v : g.v) {
    // A shared vertex is coplanar by construction; testing it would only force exact arithmetic.
    if (v == f.v[0] || v == f.v[1] || v == f.v[2]) continue;
    if (side(f, v) != 0) return false;
  }
  return true;
}

void IncrementalHull::corners(std::vector<std::uint32_t>& out) {
  if (!uncertain_) {
    // Every pair of adjacent faces was certainly not coplanar: around each vertex, consecutive faces
    // lie in distinct planes, and on a convex hull a plane's faces around a vertex are consecutive,
    // so each vertex has at least three planes and is a corner.
    is_vertex_.assign(x_.size(), 0);
    for (const Face& f : faces_)
      if (f.alive)
        for (const std::uint32_t v : f.v)
          if (!is_vertex_[v]) is_vertex_[v] = 1, out.push_back(v);
    return;
  }
  if (incident_.size() < x_.size()) incident_.resize(x_.size());
  std::vector<std::uint32_t>& vertices = vertices_;
  vertices.clear();
  for (std::size_t f = 0; f < faces_.size(); ++f) {
    if (!faces_[f].alive) continue;
    for (const std::uint32_t v : faces_[f].v) {
      if (incident_[v].empty()) vertices.push_back(v);
      incident_[v].push_back(static_cast<std::int32_t>(f));
    }
  }
  for (const std::uint32_t v : vertices) {
    const auto& around = incident_[v];
    // Look for three incident triangles in three distinct planes.
    std::int32_t second = none;
    bool corner = false;
    for (const std::int32_t g : around) {
      if (coplanar_faces(faces_[around[0]], faces_[g])) continue;
      if (second == none) {
        second = g;
      } else if (!coplanar_faces(faces_[second], faces_[g])) {
        corner = true;
        break;
      }
    }
    if (corner) out.push_back(v);
    incident_[v].clear();
  }
}

}  // namespace

void hull_corners(std::span<const Vec<3>> points, std::vector<std::uint32_t>& corners) {
  thread_local IncrementalHull hull;
  if (hull.build(points))
    hull.corners(corners);
  else
    reference_hull_corners(points, corners);
}

}  // namespace brink
