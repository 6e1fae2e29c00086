// Algebraic point set surfaces (Guennebaud & Gross 2007), in 2D: at each x, a circle (or line) fitted
// by weighted least squares to the nearby oriented points, positions and normals together; the field
// is the signed distance from x to that circle. Exact on circles, where the tangent-line average of
// IMLS drifts outward on convex parts and inward on concave ones by about h^2 / (4 R).
#pragma once

#include <vector>

#include "curve/local_points.hpp"
#include "spatial/grid.hpp"

namespace brink::curve {

class ApssField {
 public:
  // points and unit normals in one frame; h the Gaussian's width (cut at 3h); the zero set lies
  // `offset` outward of the fitted circles; NaN beyond `band` of every point.
  ApssField(const std::vector<Vec<2>>& points, const std::vector<Vec<2>>& normals, double h, double offset,
            double band, int threads);

  double operator()(const Vec<2>& x) const;

  // The same field near one box: its points gathered once (see local_points.hpp).
  class Local {
   public:
    double operator()(const Vec<2>& x) const;

   private:
    friend class ApssField;
    const ApssField* field_ = nullptr;
    LocalPoints near_;
  };
  Local local(const Vec<2>& lo, const Vec<2>& hi) const;

 private:
  template <class Visit>
  double value(const Vec<2>& x, Visit&& for_each_point) const;

  SparseGrid<2> grid_;
  std::vector<Vec<2>> normals_;  // by grid slot
  double inv_h2_, cutoff2_, band2_, radius_, offset_;
};

}  // namespace brink::curve
