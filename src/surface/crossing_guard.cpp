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

template <class Visit>
void CrossingGuard::cubes_of(std::uint32_t t, double margin, Visit&& visit) const {
  const std::uint32_t* x = e_.triangle(t);
  EditMesh::P3 lo = e_.position(x[0]), hi = lo;
  for (int k = 1; k < 3; ++k) {
    const EditMesh::P3 p = e_.position(x[k]);
    for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], p[d]), hi[d] = std::max(hi[d], p[d]);
  }
  std::int64_t a[3], b[3];
  for (int d = 0; d < 3; ++d) {
    a[d] = static_cast<std::int64_t>(std::floor((lo[d] - margin) / cube_));
    b[d] = static_cast<std::int64_t>(std::floor((hi[d] + margin) / cube_));
  }
  for (std::int64_t i = a[0]; i <= b[0]; ++i)
    for (std::int64_t j = a[1]; j <= b[1]; ++j)
      for (std::int64_t k = a[2]; k <= b[2]; ++k) {
        const auto key = (static_cast<std::uint64_t>(i & 0x1fffff) << 42) |
                         (static_cast<std::uint64_t>(j & 0x1fffff) << 21) |
                         static_cast<std::uint64_t>(k & 0x1fffff);
        visit(key);
      }
}

void CrossingGuard::build() {
  built_ = true;
  for (std::uint32_t t = 0; t < e_.triangle_count(); ++t)
    if (e_.alive(t)) cubes_of(t, 0.0, [&](std::uint64_t key) { cubes_[key].push_back(t); });
}

void CrossingGuard::insert(std::span<const std::uint32_t> triangles) {
  if (!built_) return;  // build() will see them
  for (const std::uint32_t t : triangles)
    if (e_.alive(t)) cubes_of(t, 0.0, [&](std::uint64_t key) { cubes_[key].push_back(t); });
}

// Whether t and u meet other than in their shared corners. Two that share an edge are left to the
// collapse's and the flip's turn guards (they can only overlap folded onto one plane).
bool CrossingGuard::crossing(std::uint32_t t, std::uint32_t u) const {
  const std::uint32_t *a = e_.triangle(t), *b = e_.triangle(u);
  const Kernel::Triangle_3 ta(point(e_.position(a[0])), point(e_.position(a[1])), point(e_.position(a[2])));
  const Kernel::Triangle_3 tb(point(e_.position(b[0])), point(e_.position(b[1])), point(e_.position(b[2])));
  if (ta.is_degenerate() || tb.is_degenerate()) return false;
  int shared = 0, sa = -1, sb = -1;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (a[i] == b[j]) ++shared, sa = i, sb = j;
  if (shared == 3) return true;
  if (shared == 2) return false;
  if (shared == 0) return CGAL::do_intersect(ta, tb);
  const Kernel::Segment_3 ea(point(e_.position(a[(sa + 1) % 3])), point(e_.position(a[(sa + 2) % 3])));
  const Kernel::Segment_3 eb(point(e_.position(b[(sb + 1) % 3])), point(e_.position(b[(sb + 2) % 3])));
  return CGAL::do_intersect(ea, tb) || CGAL::do_intersect(eb, ta);
}

bool CrossingGuard::crosses(std::span<const std::uint32_t> edited) {
  if (!built_) build();
  seen_.resize(e_.triangle_count(), 0);
  for (const std::uint32_t t : edited) {
    if (!e_.alive(t)) continue;
    ++stamp_;
    candidates_.clear();
    // The margin: entries lag behind the collapses since they were made, which move a vertex by less
    // than a cube.
    cubes_of(t, cube_, [&](std::uint64_t key) {
      const auto it = cubes_.find(key);
      if (it == cubes_.end()) return;
      for (const std::uint32_t u : it->second)
        if (u != t && u < seen_.size() && seen_[u] != stamp_ && e_.alive(u))
          seen_[u] = stamp_, candidates_.push_back(u);
    });
    for (const std::uint32_t u : edited)  // the edited ones among themselves too
      if (u != t && e_.alive(u) && (u >= seen_.size() || seen_[u] != stamp_)) candidates_.push_back(u);
    for (const std::uint32_t u : candidates_)
      if (crossing(t, u)) return true;
  }
  return false;
}

}  // namespace brink::surface
