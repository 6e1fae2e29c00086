// Corners (extreme points) of the convex hull of a small point set: the points that are not in the
// convex hull of the others. Points on an edge or in a face are not corners. Exact predicates, so the
// answer is that of the given double coordinates, whatever their degeneracy (collinear, coplanar,
// cospherical); a set of lower dimension gets the corners of its lower-dimensional hull.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "spatial/vec.hpp"

namespace brink {

// Appends to `corners` the indices (into `points`) of the corners, in no particular order. Exact
// duplicates count once: one index of a duplicated corner is reported. Throws InternalError when the
// hull library fails.
// 2D: CGAL's convex_hull_2 (faster than a monotone chain of our own on these sets).
// 3D: an incremental hull specialised for the small sets of the visibility test, on CGAL's exact
// predicates, faster than CGAL's extreme_points_3 and Qhull (figures: docs/performance.md,
// "Measured choices").
void hull_corners(std::span<const Vec<2>> points, std::vector<std::uint32_t>& corners);
void hull_corners(std::span<const Vec<3>> points, std::vector<std::uint32_t>& corners);

// The 3D answer from CGAL's extreme_points_3: the reference the fast routine is tested against, and
// its fallback for sets that span no volume.
void reference_hull_corners(std::span<const Vec<3>> points, std::vector<std::uint32_t>& corners);

}  // namespace brink
