// The error bound that decimate_mesh() keeps through its half-edge collapses, tracked locally so that
// a collapse is tested in microseconds (CGAL's polyhedral envelope took about 2 ms a collapse):
// every removed input vertex stays assigned to a face of the current mesh within max_error of it, and
// a collapse is refused when a point of the removed vertex's faces, or the removed vertex itself,
// would end farther than max_error from every face around the kept vertex, or when a new triangle's
// test points (edge midpoints, centroid, the points halfway from it to the corners) lie farther than
// max_error from the input triangles around them.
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
  // Whether x lies within the bound of an input triangle around one of the seed input vertices.
  bool near_input(const P& x, const std::vector<std::uint32_t>& seeds) const;

  const std::vector<double>& xyz_;
  std::vector<std::uint32_t> triangles_;  // the input's, 3 a triangle
  // The input triangles around each input vertex (CSR).
  std::vector<std::uint32_t> around_start_, around_;
  DecimateMesh::Property_map<Vertex, std::uint32_t> input_index_;
  double bound2_;
  // The removed input vertices each face answers for.
  std::vector<std::vector<std::uint32_t>> assigned_;
  // allows()'s, for commit(): the removed vertex's faces, the points to place, the seeds.
  std::vector<Face> fan_;
  std::vector<std::uint32_t> pending_, seeds_;
  std::size_t collapses_ = 0;
};

}  // namespace brink::surface
