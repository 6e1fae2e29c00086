// Implemented in src/validation/ (points.cpp).
// Particle positions checked once per frame. Every stage needs the same facts of its positions (their
// dimension, a whole number of points, finite coordinates); the public calls check them once and pass
// the checked positions down, so one frame's stages do not scan them again. A caller that chains the
// stages itself (find_boundary, boundary_normals, reconstruct_surface ...) can do the same: check once
// with check_points() and pass the result to each stage's overload that takes it.
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <string_view>

namespace brink {

class ValidatedPoints;

// Checks `coordinates` (dim values per particle, interleaved: x0 y0 [z0] x1 ...) and returns them as
// checked positions. Throws InputError "<stage>: ..." for a dimension other than 2 or 3, a coordinate
// count that is not a multiple of dim, a NaN or infinite coordinate (the message gives the particle
// index) or more than 2^32 - 2 particles (slots are 32-bit, one value is a sentinel).
ValidatedPoints check_points(std::span<const double> coordinates, int dim, std::string_view stage = "points");

// Positions that passed check_points(): only it makes one. A view, cheap to copy: the caller keeps the
// coordinates alive and unchanged while it is used.
class ValidatedPoints {
 public:
  std::span<const double> coordinates() const { return coordinates_; }
  int dim() const { return dim_; }
  std::size_t size() const { return count_; }  // particles
  bool empty() const { return count_ == 0; }
  // The per-axis minimum of the coordinates (z = 0 in 2D; all 0 without particles), in the data's
  // length unit: the lower corner the stages anchor their grids at.
  const std::array<double, 3>& lower() const { return lower_; }
  // Its first D values, for code templated on the dimension.
  template <int D>
  std::array<double, D> lower() const {
    std::array<double, D> corner;
    for (int k = 0; k < D; ++k) corner[k] = lower_[k];
    return corner;
  }

 private:
  ValidatedPoints() = default;
  friend ValidatedPoints check_points(std::span<const double>, int, std::string_view);

  std::span<const double> coordinates_;
  int dim_ = 0;
  std::size_t count_ = 0;
  std::array<double, 3> lower_{};
};

}  // namespace brink
