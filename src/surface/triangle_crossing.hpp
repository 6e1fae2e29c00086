// Whether two triangles of a mesh cross, by CGAL's exact predicates: the test behind every edit that
// must not make the mesh intersect itself (sliver removal's cuts and collapses, particle insertion,
// the pull onto the particles).
#pragma once

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include <array>
#include <cstdint>

namespace brink::surface {

// Whether triangles a and b (corner indices; `position(v)` gives corner v as {x, y, z}) meet other
// than in the corners they share. Two that share an edge are left to the edits' turn guards (they can
// only overlap folded onto one plane); two with the same corners are a doubled triangle, a crossing;
// one without a plane crosses nothing (inspect_mesh counts those).
template <class Position>
bool triangles_cross(const std::uint32_t* a, const std::uint32_t* b, const Position& position) {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  const auto point = [&](std::uint32_t v) {
    const std::array<double, 3> p = position(v);
    return Kernel::Point_3(p[0], p[1], p[2]);
  };
  const Kernel::Triangle_3 ta(point(a[0]), point(a[1]), point(a[2]));
  const Kernel::Triangle_3 tb(point(b[0]), point(b[1]), point(b[2]));
  if (ta.is_degenerate() || tb.is_degenerate()) return false;
  int shared = 0, sa = -1, sb = -1;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (a[i] == b[j]) ++shared, sa = i, sb = j;
  if (shared == 3) return true;
  if (shared == 2) return false;
  if (shared == 0) return CGAL::do_intersect(ta, tb);
  // One corner shared: they cross iff the edge opposite it in one meets the other triangle.
  const Kernel::Segment_3 ea(point(a[(sa + 1) % 3]), point(a[(sa + 2) % 3]));
  const Kernel::Segment_3 eb(point(b[(sb + 1) % 3]), point(b[(sb + 2) % 3]));
  return CGAL::do_intersect(ea, tb) || CGAL::do_intersect(eb, ta);
}

}  // namespace brink::surface
