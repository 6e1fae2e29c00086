#include "surface/triangle_quality.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "surface/edges.hpp"
#include "surface/mesh_measures.hpp"

namespace brink::surface {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

namespace {

// The smallest corner angle of a triangle with doubled area `area2` and corner dot products `dot`, in
// degrees: the min of atan2(area2, dot[k]) * 180 / pi over the corners. area2 is common to the corners,
// so the smallest angle is at the largest dot; the others take an atan2 only when their angle could be
// within 1e-12 of it (a lower bound of the gap by the mean value theorem), far beyond libm's error, so
// the min is that of all three to the bit. Ties, zero area and non-finite values take all three.
double smallest_angle(double area2, const std::array<double, 3>& dot) {
  const auto degrees = [area2](double d) { return std::atan2(area2, d) * 180.0 / M_PI; };
  int best = 0;
  for (int k = 1; k < 3; ++k)
    if (dot[k] > dot[best]) best = k;
  const double radians = std::atan2(area2, dot[best]);
  double smallest = std::min(180.0, radians * 180.0 / M_PI);  // as a min from 180: a NaN is passed over
  for (int k = 0; k < 3; ++k) {
    if (k == best) continue;
    const double wide = std::max(dot[best] * dot[best], dot[k] * dot[k]) + area2 * area2;
    // The angle grows by at least (dot[best] - dot[k]) * area2 / wide from the best corner to this one.
    const bool clearly_wider = (dot[best] - dot[k]) * area2 > (1e-12 * radians + 1e-300) * wide;
    if (!clearly_wider) smallest = std::min(smallest, degrees(dot[k]));
  }
  return smallest;
}

// Whether CGAL::collinear(p0, p1, p2) is surely false from the double cross product of e0 = p1 - p0 and
// e1 = p2 - p1: a component larger than 1e-12 of the sum of its two products' magnitudes, far beyond
// the few units in the last place that rounding the differences and products can move it, so the
// exact one is not zero. Tiny, huge or NaN values answer false (CGAL decides).
bool surely_not_collinear(const std::array<double, 3>& e0, const std::array<double, 3>& e1) {
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    const double a = e0[i] * e1[j], b = e0[j] * e1[i];
    const double scale = std::abs(a) + std::abs(b);
    if (scale > 1e-200 && scale < 1e200 && std::abs(a - b) > 1e-12 * scale) return true;
  }
  return false;
}

}  // namespace

void measure_triangles(const SurfaceMesh& mesh, MeshTopology& top) {
  constexpr double kNearDegenerate = 1.0;  // degrees
  // The median edge is over each triangle's three edges, so an interior edge counts twice. On a closed,
  // manifold, consistently oriented mesh every edge is in two triangles, once each way, so the lengths of
  // the edges that run up (to a higher vertex) are each edge once, the same bits (the length of -e is that
  // of e), and the median of the doubled list is theirs at half the rank: half the lengths to select.
  const bool each_edge_twice =
      top.boundary_edges == 0 && top.non_manifold_edges == 0 && top.misoriented_edges == 0;
  std::vector<double> lengths;
  lengths.reserve(each_edge_twice ? mesh.triangles.size() / 2 + 3 : mesh.triangles.size());
  std::size_t edge_uses = 0;
  double least = 180.0;
  // A triangle whose smallest angle is surely above both the least so far and kNearDegenerate changes
  // neither: its angle at the largest dot is above psi (radians) where dot < area2 cot(psi), with psi
  // 1e-9 above the larger of the two, far beyond atan2's error; no atan2 then. cot_psi is 0 (never
  // true for a finite, positive area) until the least falls under 60 degrees.
  double bound_for = 180.0, cot_psi = 0.0;
  for (std::uint32_t t = 0; t < mesh.triangle_count(); ++t) {
    if (degenerate(mesh, t)) continue;
    std::array<std::array<double, 3>, 3> p;
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < 3; ++i) p[k][i] = mesh.vertices[3 * std::size_t(mesh.triangles[3 * t + k]) + i];
    std::array<std::array<double, 3>, 3> e;  // e[k]: from corner k to the next
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < 3; ++i) e[k][i] = p[(k + 1) % 3][i] - p[k][i];
    if (!surely_not_collinear(e[0], e[1]) && CGAL::collinear(Kernel::Point_3(p[0][0], p[0][1], p[0][2]),
                                                             Kernel::Point_3(p[1][0], p[1][1], p[1][2]),
                                                             Kernel::Point_3(p[2][0], p[2][1], p[2][2])))
      ++top.zero_area_triangles;
    const auto n = cross(e[0], e[1]);
    const double area2 = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    std::array<double, 3> dot;  // at corner k, between its outgoing edge and the reversed incoming one
    for (int k = 0; k < 3; ++k) {
      const auto& out = e[k];
      const auto& in = e[(k + 2) % 3];
      dot[k] = -(out[0] * in[0] + out[1] * in[1] + out[2] * in[2]);
      edge_uses += 1;
      if (!each_edge_twice || mesh.triangles[3 * t + k] < mesh.triangles[3 * t + (k + 1) % 3])
        lengths.push_back(std::sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2]));
    }
    const double largest_dot = std::max({dot[0], dot[1], dot[2]});
    if (area2 > 0.0 && largest_dot < area2 * cot_psi) continue;  // surely wider: changes nothing
    const double smallest = smallest_angle(area2, dot);
    least = std::min(least, smallest);
    if (const double above = std::max(least, kNearDegenerate); above < 60.0 && above != bound_for) {
      bound_for = above;
      cot_psi = 1.0 / std::tan(above * (1.0 + 1e-9) * M_PI / 180.0);
    }
    top.near_degenerate_triangles += smallest < kNearDegenerate;
  }
  if (lengths.empty()) return;
  top.min_angle_degrees = least;
  const double shortest = *std::min_element(lengths.begin(), lengths.end());
  // The doubled list's rank uses / 2 over its size; its element there is the single list's at half of that.
  const std::size_t rank = edge_uses / 2;
  auto middle = lengths.begin() + static_cast<std::ptrdiff_t>(each_edge_twice ? rank / 2 : rank);
  std::nth_element(lengths.begin(), middle, lengths.end());
  top.shortest_edge_ratio = *middle > 0.0 ? shortest / *middle : 0.0;
}

}  // namespace brink::surface
