// Implicit moving least squares over oriented points (Kolluri 2005; Shen et al. 2004): the
// Gaussian-weighted mean of the signed distances to the points' tangent lines.
#pragma once

#include <vector>

#include "curve/local_points.hpp"
#include "spatial/grid.hpp"

namespace brink::curve {

class ImlsField {
 public:
  // points and unit normals in one frame (coordinates >= 0); h the Gaussian's width (cut at 3h); the
  // zero set lies `offset` outward of the tangent lines; NaN beyond `band` of every point.
  ImlsField(const std::vector<Vec<2>>& points, const std::vector<Vec<2>>& normals, double h, double offset,
            double band, int threads);

  // f(x) = sum_i w_i (x - p_i) . n_i / sum_i w_i - offset, w_i = exp(-|x - p_i|^2 / h^2).
  double operator()(const Vec<2>& x) const;

  // The same field near one box: its points gathered once (see local_points.hpp).
  class Local {
   public:
    double operator()(const Vec<2>& x) const;

   private:
    friend class ImlsField;
    const ImlsField* field_ = nullptr;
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
