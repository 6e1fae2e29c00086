#include "surface/crossing_guard.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <cmath>

namespace brink::surface {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

Kernel::Point_3 point(const EditMesh::P3& p) {
  return {p[0], p[1], p[2]};
}

}  // namespace

EditMesh::P3 CrossingGuard::centroid(std::uint32_t t) const {
  const std::uint32_t* x = e_.triangle(t);
  P3 c = {0, 0, 0};
  for (int k = 0; k < 3; ++k)
    for (int d = 0; d < 3; ++d) c[d] += e_.position(x[k])[d] / 3.0;
  return c;
}

// The cube of p, clamped to the box's (a point outside lands in its border cube: the query's range
// covers it there too).
std::uint64_t CrossingGuard::key(const P3& p) const {
  std::uint64_t k = 0;
  for (int d = 2; d >= 0; --d) {
    const auto i = std::clamp(static_cast<std::int64_t>(std::floor((p[d] - lo_[d]) / cube_)), std::int64_t{0},
                              n_[d] - 1);
    k = k * static_cast<std::uint64_t>(n_[d]) + static_cast<std::uint64_t>(i);
  }
  return k;
}

void CrossingGuard::build() {
  built_ = true;
  P3 hi = {-INFINITY, -INFINITY, -INFINITY};
  lo_ = {INFINITY, INFINITY, INFINITY};
  for (std::uint32_t v = 0; v < e_.vertex_count(); ++v) {
    const P3 p = e_.position(v);
    for (int d = 0; d < 3; ++d) lo_[d] = std::min(lo_[d], p[d]), hi[d] = std::max(hi[d], p[d]);
  }
  for (int d = 0; d < 3; ++d)
    n_[d] = std::max<std::int64_t>(1, static_cast<std::int64_t>((hi[d] - lo_[d]) / cube_) + 1);
  std::vector<std::uint64_t> keys(e_.triangle_count());
  start_.assign(static_cast<std::size_t>(n_[0] * n_[1] * n_[2]) + 1, 0);
  for (std::uint32_t t = 0; t < e_.triangle_count(); ++t) {
    if (!e_.alive(t)) continue;
    const P3 c = centroid(t);
    for (int k = 0; k < 3; ++k) {
      const P3 p = e_.position(e_.triangle(t)[k]);
      reach_ = std::max(reach_, std::sqrt((p[0] - c[0]) * (p[0] - c[0]) + (p[1] - c[1]) * (p[1] - c[1]) +
                                          (p[2] - c[2]) * (p[2] - c[2])));
    }
    keys[t] = key(c);
    ++start_[keys[t] + 1];
  }
  for (std::size_t i = 1; i < start_.size(); ++i) start_[i] += start_[i - 1];
  filed_.resize(start_.back());
  std::vector<std::uint32_t> next(start_.begin(), start_.end() - 1);
  for (std::uint32_t t = 0; t < e_.triangle_count(); ++t)
    if (e_.alive(t)) filed_[next[keys[t]]++] = t;
}

void CrossingGuard::insert(std::span<const std::uint32_t> triangles) {
  if (!built_) return;  // build() will see them
  for (const std::uint32_t t : triangles) {
    if (!e_.alive(t)) continue;
    const P3 c = centroid(t);
    for (int k = 0; k < 3; ++k) {
      const P3 p = e_.position(e_.triangle(t)[k]);
      reach_ = std::max(reach_, std::sqrt((p[0] - c[0]) * (p[0] - c[0]) + (p[1] - c[1]) * (p[1] - c[1]) +
                                          (p[2] - c[2]) * (p[2] - c[2])));
    }
    extra_[key(c)].push_back(t);
  }
}

// Whether t and u meet other than in their shared corners. Two that share an edge are left to the
// collapse's and the flip's turn guards (they can only overlap folded onto one plane).
bool CrossingGuard::crossing(std::uint32_t t, std::uint32_t u) const {
  const std::uint32_t *a = e_.triangle(t), *b = e_.triangle(u);
  const Kernel::Triangle_3 ta(point(e_.position(a[0])), point(e_.position(a[1])), point(e_.position(a[2])));
  const Kernel::Triangle_3 tb(point(e_.position(b[0])), point(e_.position(b[1])), point(e_.position(b[2])));
  if (ta.is_degenerate() || tb.is_degenerate()) return false;  // no plane: inspect_mesh counts them
  int shared = 0, sa = -1, sb = -1;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (a[i] == b[j]) ++shared, sa = i, sb = j;
  if (shared == 3) return true;
  if (shared == 2) return false;
  if (shared == 0) return CGAL::do_intersect(ta, tb);
  // One corner shared: they cross iff the edge opposite it in one meets the other triangle.
  const Kernel::Segment_3 ea(point(e_.position(a[(sa + 1) % 3])), point(e_.position(a[(sa + 2) % 3])));
  const Kernel::Segment_3 eb(point(e_.position(b[(sb + 1) % 3])), point(e_.position(b[(sb + 2) % 3])));
  return CGAL::do_intersect(ea, tb) || CGAL::do_intersect(eb, ta);
}

bool CrossingGuard::crosses(std::span<const std::uint32_t> edited) {
  if (!built_) build();
  for (const std::uint32_t t : edited) {
    if (!e_.alive(t)) continue;
    seen_.resize(e_.triangle_count(), 0);
    ++stamp_;
    candidates_.clear();
    // Corners of t within reach_ of its centroid, those of another as well, plus a cube for the
    // triangles filed before they moved: centroids within that of t's box.
    const std::uint32_t* x = e_.triangle(t);
    P3 lo = e_.position(x[0]), hi = lo;
    for (int k = 1; k < 3; ++k)
      for (int d = 0; d < 3; ++d)
        lo[d] = std::min(lo[d], e_.position(x[k])[d]), hi[d] = std::max(hi[d], e_.position(x[k])[d]);
    const double margin = reach_ + cube_;
    std::int64_t a[3], b[3];
    for (int d = 0; d < 3; ++d) {
      a[d] =
          std::max<std::int64_t>(0, static_cast<std::int64_t>(std::floor((lo[d] - margin - lo_[d]) / cube_)));
      b[d] = std::min<std::int64_t>(n_[d] - 1,
                                    static_cast<std::int64_t>(std::floor((hi[d] + margin - lo_[d]) / cube_)));
    }
    auto consider = [&](std::uint32_t u) {
      if (u == t || seen_[u] == stamp_ || !e_.alive(u)) return;
      seen_[u] = stamp_;
      const std::uint32_t* y = e_.triangle(u);
      for (int d = 0; d < 3; ++d) {  // boxes apart: no crossing
        const double p = e_.position(y[0])[d], q = e_.position(y[1])[d], r = e_.position(y[2])[d];
        if (std::max({p, q, r}) < lo[d] || std::min({p, q, r}) > hi[d]) return;
      }
      candidates_.push_back(u);
    };
    for (std::int64_t k = a[2]; k <= b[2]; ++k)
      for (std::int64_t j = a[1]; j <= b[1]; ++j)
        for (std::int64_t i = a[0]; i <= b[0]; ++i) {
          const auto cube = static_cast<std::uint64_t>((k * n_[1] + j) * n_[0] + i);
          for (std::uint32_t f = start_[cube]; f < start_[cube + 1]; ++f) consider(filed_[f]);
          if (const auto it = extra_.find(cube); it != extra_.end())
            for (const std::uint32_t u : it->second) consider(u);
        }
    for (const std::uint32_t u : edited)  // the edited ones among themselves too
      if (u < seen_.size()) consider(u);
    for (const std::uint32_t u : candidates_)
      if (crossing(t, u)) return true;
  }
  return false;
}

}  // namespace brink::surface
