// A convex polyhedron cut down plane by plane: the Voronoi cell of one particle, clipped to a cube.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "spatial/vec.hpp"

namespace brink::exact {

// The polyhedron is kept as a graph in which every vertex has exactly three edges (a cube cut by planes
// stays that way, because a plane only ever meets edges, never vertices: a vertex on the plane counts as
// kept). Each vertex lists its three neighbours in the same rotational order, which encodes the faces
// without storing them. Clipping only reads this combinatorial structure, so rounding can never make it
// inconsistent; at worst a vertex within rounding of a plane survives. Buffers are reused between cells.
class CellPolyhedron {
 public:
  // Restarts with the cube [-half_width, half_width]^3.
  void reset_box(double half_width);

  // Keeps the part where dot(normal, x) <= offset (points on the plane are kept). Returns true when
  // some vertex was cut away. The polyhedron must not lie entirely outside (a cell always keeps its
  // own particle, the origin, strictly inside).
  bool clip(const Vec<3>& normal, double offset);

  // Largest squared distance of a vertex from the origin.
  double max_squared_radius() const { return max_r2_; }
  // A vertex at that distance.
  const Vec<3>& farthest_vertex() const;

  std::size_t vertex_count() const { return verts_.size(); }
  const Vec<3>& vertex(std::size_t i) const { return verts_[i].x; }
  // The k-th neighbour (k = 0, 1, 2) of vertex i; the rotation k -> k + 1 walks around i in one sense.
  int neighbour(std::size_t i, int k) const { return verts_[i].next[k]; }
  // Slot of vertex i in the list of its k-th neighbour.
  int back_slot(std::size_t i, int k) const { return verts_[i].back[k]; }

 private:
  struct Vertex {
    Vec<3> x;
    double r2;                         // squared distance from the origin
    std::array<std::int32_t, 3> next;  // neighbour indices
    std::array<std::int8_t, 3> back;   // verts_[next[k]].next[back[k]] == this vertex
  };
  // A vertex created on edge (inside vertex, outside vertex).
  struct Cut {
    std::int32_t out;
    std::int8_t slot;  // slot of the inside vertex in the outside vertex's list
  };

  void link(std::int32_t a, int ka, std::int32_t b, int kb);

  std::vector<Vertex> verts_;
  std::vector<double> side_;       // signed plane value per vertex, > 0 is cut
  std::vector<std::int32_t> out_;  // the cut vertices, ascending
  std::vector<Cut> cuts_;
  double max_r2_ = 0.0;
};

}  // namespace brink::exact
