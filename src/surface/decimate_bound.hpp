// The error bound that decimate_mesh() keeps through its half-edge collapses, tracked locally so that
// a collapse is tested in microseconds (CGAL's polyhedral envelope took about 2 ms a collapse):
// every removed input vertex stays assigned to a face of the current mesh within max_error of it, and
// a collapse is refused when a point of the removed vertex's faces, or the removed vertex itself,
// would end farther than max_error from every face around the kept vertex, when a point of a new edge
// may lie farther than max_error from the input (the distance's Lipschitz cone over halved pieces), or
// when a test point inside a new triangle (a grid one median input edge apart) lies farther than 0.9
// max_error from it. Between those inside points the result is not proven; measured, it stays within
// max_error.
#pragma once

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "brink/surface.hpp"

namespace brink::surface {

using DecimateKernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using DecimatePoint = DecimateKernel::Point_3;
using DecimateMesh = CGAL::Surface_mesh<DecimatePoint>;

class CollapseBound {
 public:
  using Vertex = DecimateMesh::Vertex_index;
  using Face = DecimateMesh::Face_index;

  // `input_index` names each vertex of `mesh` (a copy of `input`) by its input vertex.
  CollapseBound(const SurfaceMesh& input, const DecimateMesh& mesh,
                DecimateMesh::Property_map<Vertex, std::uint32_t> input_index, double max_error);

  // Whether collapsing `removed` onto `kept` (which stays at its position) keeps the bound; remembers
  // the points to place for commit().
  bool allows(const DecimateMesh& mesh, Vertex removed, Vertex kept);
  // After the collapse that allows() last passed: each of its points assigned to the nearest face
  // around `kept`.
  void commit(const DecimateMesh& mesh, Vertex kept);

  std::size_t collapses() const { return collapses_; }
  // The largest distance from a removed input vertex to its face (at most max_error).
  double largest_vertex_error(const DecimateMesh& mesh) const;

 private:
  using P = std::array<double, 3>;
  P input_point(std::uint32_t v) const { return {xyz_[3 * v], xyz_[3 * v + 1], xyz_[3 * v + 2]}; }
  // The squared distance from x to an input triangle within sqrt(within2) of it: the one that held the
  // last point, one a short walk from it, or one around a seed input vertex; infinity for none.
  double near_input(const P& x, double within2);
  // Whether every point of the segment lies within max_error of the input, given upper bounds on the
  // distances of its ends: proven by the distance's Lipschitz cone, halving the segment up to
  // kMaxEdgeDepth times (refused where it cannot be).
  bool segment_near_input(const P& from, double d_from, const P& to, double d_to, int depth);
  // Whether the test points inside the triangle, a barycentric grid spacing_ apart, all lie near_input().
  bool interior_near_input(const std::array<P, 3>& t);
  // The new edges are where the result folds and strays farthest from the input (on the bundled bunny
  // at 0.05 rho: 1.4 max_error with only each edge's midpoint tested, 1.2 with points one input edge
  // apart), so they are proven; halving a new edge at most this many times (pieces of 1/256).
  static constexpr int kMaxEdgeDepth = 8;
  // Test points inside a triangle must lie within this share of max_error, so that the result between
  // them stays within max_error (at 1, 1.05 max_error on the bundled bunny at 0.1 rho).
  static constexpr double kTestPointShare = 0.9;
  // At most this many test steps along an edge of the grid inside a triangle (253 test points inside).
  static constexpr int kMaxSteps = 24;
  // At most this many steps of near_input()'s walk before it asks the seeds.
  static constexpr int kWalkSteps = 8;

  const std::vector<double>& xyz_;
  std::vector<std::uint32_t> triangles_;  // the input's, 3 a triangle
  // The input triangles around each input vertex (CSR).
  std::vector<std::uint32_t> around_start_, around_;
  DecimateMesh::Property_map<Vertex, std::uint32_t> input_index_;
  double max_error_, bound2_, test_point2_;  // squared: max_error, and kTestPointShare of it
  double spacing_ = 0.0;  // the test points' spacing inside a triangle: the input's median edge
  std::uint32_t last_near_ = 0;
  // The removed input vertices each face answers for.
  std::vector<std::vector<std::uint32_t>> assigned_;
  // allows()'s, for commit(): the removed vertex's faces, the points to place, the seeds.
  std::vector<Face> fan_;
  std::vector<std::uint32_t> pending_, seeds_;
  std::size_t collapses_ = 0;
};

}  // namespace brink::surface
