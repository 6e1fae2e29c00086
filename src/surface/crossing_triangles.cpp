#include "surface/crossing_triangles.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "spatial/grid.hpp"
#include "spatial/vec.hpp"
#include "surface/occupancy.hpp"
#include "surface/triangle_crossing.hpp"

namespace brink::surface {
namespace {

using P3 = std::array<double, 3>;
using Box = std::array<P3, 2>;

bool overlap(const Box& a, const Box& b) {
  for (int k = 0; k < 3; ++k)
    if (a[1][k] < b[0][k] || b[1][k] < a[0][k]) return false;
  return true;
}

// The corners y shares with x, and (when it is one) its place in y.
int shared_corners(const std::uint32_t* x, const std::uint32_t* y, int& at) {
  int count = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (x[i] == y[j]) ++count, at = j;
  return count;
}

// A triangle's plane through its first corner, for off_plane().
struct Plane {
  P3 a0, n;
  double edges2;  // |e1|^2 |e2|^2
};

Plane plane_of(const std::array<P3, 3>& a) {
  const P3 e1 = a[1] - a[0], e2 = a[2] - a[0];
  return {a[0], cross(e1, e2), dot(e1, e1) * dot(e2, e2)};
}

// Whether the corners of b but `skip` (its corner shared with a, or -1) lie strictly on one side of
// a's plane, beyond any rounding: a sound filter before the exact test, as such triangles meet at most
// in that corner. `scale2`: the square of the coordinates' largest magnitude.
bool off_plane(const Plane& a, const std::array<P3, 3>& b, int skip, double scale2) {
  double d[3], far2 = 0.0;
  for (int i = 0; i < 3; ++i) {
    const P3 r = b[i] - a.a0;
    d[i] = dot(a.n, r), far2 = std::max(far2, dot(r, r));
  }
  // The normal's error is a few ulps of |e1| |e2|, each difference's a few ulps of the coordinates:
  // 1e-12 of both (|e1| |e2| |r| + |n| scale) is thousands of times the worst rounding; its square is
  // bounded by twice the sum of the squares, so that no square root is taken.
  const double bound2 = 2e-24 * (a.edges2 * far2 + dot(a.n, a.n) * scale2);
  bool above = true, below = true;
  for (int i = 0; i < 3; ++i)
    if (i != skip) {
      const bool clear = d[i] * d[i] > bound2;
      above = above && clear && d[i] > 0.0, below = below && clear && d[i] < 0.0;
    }
  return above || below;
}

}  // namespace

void mark_crossing_triangles(const SurfaceMesh& mesh, std::span<const std::uint32_t> tested,
                             std::span<std::uint8_t> crossing, int threads,
                             std::span<std::uint32_t> partner) {
  const std::size_t nt = mesh.triangle_count();
  if (tested.empty() || nt == 0) return;
  const int team = threads > 0 ? threads : omp_get_max_threads();
  const auto position = [&](std::uint32_t v) {
    const double* p = &mesh.vertices[3 * std::size_t(v)];
    return P3{p[0], p[1], p[2]};
  };
  P3 lo = position(0);
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], mesh.vertices[3 * v + k]);
  double scale = 0.0;
  for (const double c : mesh.vertices) scale = std::max(scale, std::abs(c));
  const double scale2 = scale * scale;
  // A triangle's box, its centre (relative to the mesh's lowest corner) and half diagonal.
  const auto box_of = [&](std::uint32_t t) {
    const std::uint32_t* c = &mesh.triangles[3 * std::size_t(t)];
    Box b = {position(c[0]), position(c[0])};
    for (int k = 1; k < 3; ++k) {
      const P3 p = position(c[k]);
      for (int i = 0; i < 3; ++i) b[0][i] = std::min(b[0][i], p[i]), b[1][i] = std::max(b[1][i], p[i]);
    }
    return b;
  };
  const auto centre_of = [&](const Box& b) {
    return Vec<3>{0.5 * (b[0][0] + b[1][0]) - lo[0], 0.5 * (b[0][1] + b[1][1]) - lo[1],
                  0.5 * (b[0][2] + b[1][2]) - lo[2]};
  };
  const auto radius_of = [](const Box& b) {
    double d2 = 0.0;
    for (int i = 0; i < 3; ++i) d2 += (b[1][i] - b[0][i]) * (b[1][i] - b[0][i]);
    return 0.5 * std::sqrt(d2);
  };
  std::vector<double> radius(nt);
#pragma omp parallel for schedule(static) num_threads(team)
  for (std::size_t t = 0; t < nt; ++t) radius[t] = radius_of(box_of(static_cast<std::uint32_t>(t)));
  // Summed in order, not by threads: the mean sets the cells, so the partner found, for any team.
  double largest = 0.0, sum = 0.0;
  for (const double r : radius) largest = std::max(largest, r), sum += r;
  if (!(largest > 0.0)) return;
  // Two tiers by radius: the query of a pair's two spheres reaches the sum of their radii, so the few
  // triangles over 1.5 times the mean radius (the largest about 2.5 times it on the bunnies) get a
  // grid of their own, and the others' queries reach only their own radius plus 1.5 means. The tiers,
  // their cells and so the order in which a query meets its candidates are the whole mesh's, whatever
  // part of it the grids hold (below).
  const double mean = sum / double(nt), cut = 1.5 * mean;
  std::array<double, 2> tier_largest = {0.0, 0.0};
  for (std::size_t t = 0; t < nt; ++t) {
    double& l = tier_largest[radius[t] > cut];
    l = std::max(l, radius[t]);
  }
  // Only the triangles near a tested one can cross it (their spheres meet): where few are tested (an
  // edit's part of the mesh), the grids hold those alone, and cost what the edit touches.
  std::vector<std::uint8_t> is_tested(nt, 0);
  for (const std::uint32_t t : tested) is_tested[t] = 1;
  std::vector<std::uint8_t> member(nt, 1);
  if (4 * tested.size() < nt) {
    std::vector<double> centres;
    std::vector<std::uint32_t> all;
    for (const std::uint32_t t : tested) {
      const Vec<3> c = centre_of(box_of(t));
      all.push_back(static_cast<std::uint32_t>(all.size()));
      centres.insert(centres.end(), c.begin(), c.end());
    }
    const Occupancy near(centres, all, 2.0 * largest);
#pragma omp parallel for schedule(static) num_threads(team)
    for (std::size_t t = 0; t < nt; ++t)
      member[t] = is_tested[t] || near.near(centre_of(box_of(static_cast<std::uint32_t>(t))).data());
  }
  struct Tier {
    std::vector<std::uint32_t> triangle;  // by slot of the grid
    std::vector<double> radius;
    std::vector<Box> box;
    double largest = 0.0;
    SparseGrid<3> grid;
  };
  std::array<Tier, 2> tiers;
  std::vector<std::uint32_t> slot_of(nt, 0);  // a member's slot in its tier's grid
  for (int k = 0; k < 2; ++k) {
    Tier& tier = tiers[k];
    std::vector<std::uint32_t> members;
    std::vector<Vec<3>> centres;
    for (std::uint32_t t = 0; t < nt; ++t)
      if (member[t] && (radius[t] > cut) == (k == 1))
        members.push_back(t), centres.push_back(centre_of(box_of(t)));
    if (members.empty()) continue;
    tier.largest = tier_largest[k];
    // Cells of the mean reach: a query looks up 2 to 3 cells a side.
    tier.grid.build(std::span<const Vec<3>>(centres), Vec<3>{}, mean + tier.largest, team);
    // The radii and boxes in the grid's order: a query reads them in runs, not at random.
    tier.triangle.resize(members.size()), tier.radius.resize(members.size()), tier.box.resize(members.size());
    for (std::uint32_t q = 0; q < members.size(); ++q) {
      const std::uint32_t t = members[tier.grid.input_index(q)];
      tier.triangle[q] = t, tier.radius[q] = radius[t], tier.box[q] = box_of(t);
      slot_of[t] = q;
    }
  }
  // A candidate's place in the order a query meets it: the small triangles' grid first, each in slot
  // order. The partner reported is the first crossing one in that order.
  const auto place = [&](std::uint32_t t) { return (std::uint64_t(radius[t] > cut) << 32) | slot_of[t]; };
  // The tested triangles in the grid's order too, neighbouring queries looking up the same cells
  // (by a pass over the slots: a sort of them cost as much as the queries); the large ones last.
  std::vector<std::uint32_t> order;  // each tested triangle once, though `tested` may repeat one
  order.reserve(tested.size());
  for (const Tier& tier : tiers)
    for (const std::uint32_t t : tier.triangle)
      if (is_tested[t]) order.push_back(t);
  // Each pair is tested once: two tested triangles by the query of the lower-numbered one. Every
  // crossing pair is kept (no early stop), so that both get their answer and the first partner.
  std::vector<std::vector<std::array<std::uint32_t, 2>>> found(static_cast<std::size_t>(team));
#pragma omp parallel for schedule(dynamic, 256) num_threads(team)
  for (std::size_t o = 0; o < order.size(); ++o) {
    std::vector<std::array<std::uint32_t, 2>>& pairs = found[static_cast<std::size_t>(omp_get_thread_num())];
    const std::uint32_t t = order[o];
    const Tier& own = tiers[radius[t] > cut];
    const Vec<3> centre = own.grid.local_point(slot_of[t]);
    const Box& box = own.box[slot_of[t]];
    const double r = radius[t];
    const std::uint32_t* x = &mesh.triangles[3 * std::size_t(t)];
    const std::array<P3, 3> a = {position(x[0]), position(x[1]), position(x[2])};
    const Plane pa = plane_of(a);
    for (const Tier& tier : tiers) {
      if (tier.triangle.empty()) continue;
      tier.grid.for_each_within(centre, r + tier.largest, [&](std::uint32_t s, double d2) {
        const std::uint32_t u = tier.triangle[s];
        if (u == t || (is_tested[u] && u < t)) return;
        if (d2 > (r + tier.radius[s]) * (r + tier.radius[s]) || !overlap(box, tier.box[s])) return;
        const std::uint32_t* y = &mesh.triangles[3 * std::size_t(u)];
        // Triangles with an edge in common are left to the edits' turn guards (as triangles_cross
        // does); those with one corner in common cross where the edge opposite it meets the other (a
        // thin part's two sides pulled through each other next to a vertex they share).
        int in_y = -1, in_x = -1;
        const int shared = shared_corners(x, y, in_y);
        if (shared == 2) return;
        if (shared == 1) shared_corners(y, x, in_x);
        const std::array<P3, 3> b = {position(y[0]), position(y[1]), position(y[2])};
        if (shared < 3 && (off_plane(pa, b, in_y, scale2) || off_plane(plane_of(b), a, in_x, scale2))) return;
        if (triangles_cross(x, y, position)) pairs.push_back({t, u});
      });
    }
  }
  // Per triangle its answer: kNone, or the place of its first partner.
  constexpr std::uint64_t kNone = UINT64_MAX;
  std::vector<std::uint64_t> first(nt, kNone);
  std::vector<std::uint32_t> with(nt, 0);
  const auto note = [&](std::uint32_t t, std::uint32_t u) {
    if (place(u) < first[t]) first[t] = place(u), with[t] = u;
  };
  for (const auto& pairs : found)
    for (const auto& [t, u] : pairs) {
      note(t, u);
      if (is_tested[u]) note(u, t);
    }
  for (std::size_t n = 0; n < tested.size(); ++n) {
    if (first[tested[n]] == kNone) continue;
    crossing[n] = 1;
    if (!partner.empty()) partner[n] = with[tested[n]];
  }
}

}  // namespace brink::surface
