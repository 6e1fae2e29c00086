// The envelope of the sheet particles (sheets.hpp): a signed distance built from their Gaussian sum
// s(x) = sum_j exp(-|x - q_j|^2 / h^2). Over a flat sheet of spacing a the sum is N exp(-z^2 / h^2) at
// height z, N = pi h^2 / a^2 the sheet's own density, so d(x) = h sqrt(ln(N / s(x))) is the distance
// to the sheet, smoothed over the particles and rounded at its rim. The envelope d = a / 2 is a slab
// one spacing thick: each particle's share a^3 of the volume. N is taken at the particles (the sum at
// each), averaged with the same weights at x, so a sheet's spacing needs no parameter.
#pragma once

#include <vector>

#include "spatial/grid.hpp"

namespace brink::surface {

class SheetField {
 public:
  // points in the grid frame (coordinates >= 0); h the Gaussian's width, cut at 3h; NaN beyond `band`
  // of every point; the envelope's half thickness at least `least_half` (see implicit_surface.cpp).
  SheetField(const std::vector<Vec<3>>& points, double h, double band, double least_half, int threads);

  bool empty() const { return grid_.point_count() == 0; }

  // d(x) - a / 2: negative inside the envelope, like the point-set fields (point_set_field.hpp).
  double operator()(const Vec<3>& x) const;

  // The same near one box: its points gathered once.
  class Local {
   public:
    double operator()(const Vec<3>& x) const;

   private:
    friend class SheetField;
    const SheetField* field_ = nullptr;
    std::vector<Vec<3>> points_;
    std::vector<double> density_;
  };
  Local local(const Vec<3>& lo, const Vec<3>& hi) const;

 private:
  // Sums over the points that for_each(visit) visits with visit(point, its density, r^2).
  template <class ForEach>
  double value(ForEach&& for_each) const;

  SparseGrid<3> grid_;
  std::vector<double> density_;  // N at each point, by grid slot
  double h_, inv_h2_, cutoff2_, band2_, radius_, least_half_;
};

}  // namespace brink::surface
