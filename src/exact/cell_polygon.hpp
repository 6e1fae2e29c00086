// A convex polygon cut down line by line: the Voronoi cell of one particle in 2D, clipped to a square.
#pragma once

#include <vector>

#include "spatial/vec.hpp"

namespace brink::exact {

// Vertices in counter-clockwise order; buffers are reused between cells.
class CellPolygon {
 public:
  // Restarts with the square [-half_width, half_width]^2.
  void reset_box(double half_width);

  // Keeps the part where dot(normal, x) <= offset (points on the line are kept). Returns true when some
  // vertex was cut away. The polygon must not lie entirely outside.
  bool clip(const Vec<2>& normal, double offset);

  // Largest squared distance of a vertex from the origin.
  double max_squared_radius() const { return max_r2_; }
  // A vertex at that distance.
  const Vec<2>& farthest_vertex() const;

  std::size_t vertex_count() const { return pts_.size(); }
  const Vec<2>& vertex(std::size_t i) const { return pts_[i]; }

 private:
  std::vector<Vec<2>> pts_, out_;
  std::vector<double> side_;
  double max_r2_ = 0.0;
};

}  // namespace brink::exact
