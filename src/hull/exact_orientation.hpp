// Exact orientation predicates on double coordinates (CGAL's filtered predicates: a floating-point
// evaluation with a certified error bound, exact arithmetic only when that bound is not enough).
#pragma once

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include "spatial/vec.hpp"

namespace brink {

using ExactKernel = CGAL::Exact_predicates_inexact_constructions_kernel;

// > 0 when c is to the left of the directed line a -> b, < 0 to the right, 0 when collinear.
inline int orientation(const ExactKernel::Point_2& a, const ExactKernel::Point_2& b,
                       const ExactKernel::Point_2& c) {
  return static_cast<int>(CGAL::orientation(a, b, c));
}

// > 0 when d is on the side of plane (a, b, c) from which a, b, c appear counterclockwise, 0 when coplanar.
inline int orientation(const ExactKernel::Point_3& a, const ExactKernel::Point_3& b,
                       const ExactKernel::Point_3& c, const ExactKernel::Point_3& d) {
  return static_cast<int>(CGAL::orientation(a, b, c, d));
}

}  // namespace brink
