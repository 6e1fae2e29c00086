// The normals the band's fits use: the plane through each boundary particle's boundary neighbours,
// oriented as its colour-field normal. The boundary particles lie on the surface, so the plane
// through them is its tangent plane up to the curvature's symmetric part, where the summed kernel
// gradient of the paper leans towards wherever the interior is denser (on the 113K bunny 12.5
// degrees off the reference on average, the planes 4.3; the fits' distances follow the normals).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "spatial/grid.hpp"
#include "spatial/vec.hpp"

namespace brink::surface {

// For each of `points` (with the unit `normals` of the colour field, in the same order): the unit
// normal of the least-squares plane through the points within `radius` of it (itself included),
// turned to the side of its own normal. Its own normal is kept where that plane says nothing about the
// surface: fewer than 5 points, or points not flat (the smallest spread over a quarter of the middle
// one: a corner, a blob, a rough fluid surface). A plane far from the given normal is taken too: on the 14K
// bunny, keeping the colour-field normal where the two differ by more than 60 degrees brought a handle back.
// Deterministic for any thread count.
//
// With `particles` (all of them, in a grid whose local frame is the points' minus `origin`) and their
// `is_boundary` flags (by input index), each normal, kept or not, is then turned away from the interior
// particles within 2 `radius` (the sum of their offsets along it): where the colour field's normal
// points into the fluid (2 of 22,804 on the 98K bunny, each a pocket 1 rho deep), the plane's took
// its side. Where fewer than 3 interior particles lie within 2 `radius` (a thin part, a sheet's
// rim, a splash's front: the plane may lie across the part) the colour field's normal is kept.
std::vector<Vec<3>> plane_normals(const std::vector<Vec<3>>& points, const std::vector<Vec<3>>& normals,
                                  double radius, int threads, const SparseGrid<3>* particles = nullptr,
                                  std::span<const std::uint8_t> is_boundary = {}, const Vec<3>& origin = {});

// Which build sums the interior sides: "avx2" (x86-64 processors that have it) or "baseline" (the
// rest, or where BRINK_PORTABLE_VECTORS is set). Both give the same normals to the bit.
const char* interior_side_build();

// plane_normals in two steps, for a caller that computes the given normals only where they are read:
// the planes and their sides first, then the given normals of the points that need_given() marks.
// Where a point has a plane and the interior particles decide its side (at least 3, their sum not
// exactly 0), its normal is the plane's turned away from them whichever way the given one points (the
// sum along -n is exactly minus the sum along n), so those points read no given normal: on the 113K
// bunny 165 of 24,064 do; all of them without `particles`.
class PlaneNormals {
 public:
  PlaneNormals(const std::vector<Vec<3>>& points, double radius, int threads, const SparseGrid<3>* particles,
               std::span<const std::uint8_t> is_boundary, const Vec<3>& origin);
  // Per point: 1 where finish() reads its given normal.
  const std::vector<std::uint8_t>& need_given() const { return need_given_; }
  // plane_normals' result, to the bit: `given` is read only where need_given().
  std::vector<Vec<3>> finish(const std::vector<Vec<3>>& given) const;

 private:
  bool has_plane(std::uint32_t i) const {  // planes_[i] is a unit vector, or zero where there is none
    return planes_[i][0] != 0.0 || planes_[i][1] != 0.0 || planes_[i][2] != 0.0;
  }

  const std::vector<Vec<3>>& points_;
  double radius_;
  int threads_;
  const SparseGrid<3>* particles_;
  Vec<3> origin_;
  std::vector<std::uint8_t> interior_;    // per slot of *particles_
  std::vector<Vec<3>> planes_;            // per point: the plane's unit normal, either sign, or zero
  std::vector<Vec<3>> decided_;           // per point: its normal where the interior decided it
  std::vector<std::uint8_t> need_given_;  // per point
};

}  // namespace brink::surface
