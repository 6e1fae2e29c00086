// An implicit function from oriented points, in 2D (the curves) or 3D (the surfaces): at each x the
// signed distance to a surface fitted locally (Fit, see fits.hpp) to the Gaussian-weighted points
// nearby, minus an offset. One grid search for both dimensions and every fit.
#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "implicit/fits.hpp"
#include "implicit/local_points.hpp"
#include "spatial/grid.hpp"

namespace brink::implicit {

template <int D, class Fit>
class PointSetField {
 public:
  // points and unit normals in one frame (coordinates >= 0); h the Gaussian's width in
  // w = exp(-r^2 / h^2), cut at 3h; the zero set lies `offset` outward of the fitted surfaces; NaN
  // beyond `band` of every point.
  PointSetField(const std::vector<Vec<D>>& points, const std::vector<Vec<D>>& normals, double h,
                double offset, double band, int threads);

  double operator()(const Vec<D>& x) const;

  // The same field near one box: its points gathered once (see local_points.hpp), and for each of the
  // box's 2^D halves (kSplit parts per axis) the indices of those near it, made when a value in it is
  // first asked. A value then scans about half of the box's points, in the same order, so its sums and
  // their bits are those of the whole list. (Quarters scanned fewer but cost more to make: the 113K
  // bunny's reconstruct took 3 % more CPU.)
  class Local {
   public:
    double operator()(const Vec<D>& x) const;

    // Its arrays go back to its thread's spares, for the next block's Local there: a fill of the
    // 1.9M Enright frame made 500K allocations of them, and at 2 threads the two waited on malloc's
    // one lock (0.1 CPU s). Their contents are cleared before reuse, so the values are the same.
    Local() = default;
    Local(Local&&) noexcept = default;
    Local& operator=(Local&&) noexcept = default;
    ~Local();

   private:
    friend class PointSetField;
    void take_spares();
    static constexpr int kSplit = 2;
    static constexpr int kParts = D == 2 ? kSplit * kSplit : kSplit * kSplit * kSplit;
    static constexpr std::uint32_t kNotMade = UINT32_MAX;
    static constexpr int kWhole = kParts;  // the pseudo-part of all the points
    // The part holding x, or kWhole when x lies outside the box or the list is short.
    int part_of(const Vec<D>& x) const;
    void make_part(int part) const;
    const PointSetField* field_ = nullptr;
    LocalPoints<D> near_;
    Vec<D> lo_{}, step_{};
    // The parts' members: their indices in near_, and their coordinates, one array per axis, so that
    // the distances of a part are one loop over consecutive values (which the compiler vectorises).
    mutable std::vector<std::uint32_t> members_;
    mutable std::array<std::vector<double>, D> member_axis_;
    mutable std::array<std::uint32_t, kParts + 1> first_{}, count_{};
    // A value's squared distances, then its points within reach (position in the part, squared
    // distance): one block, one thread.
    mutable std::vector<double> r2_;
    mutable std::vector<std::pair<std::uint32_t, double>> within_;
  };
  Local local(const Vec<D>& lo, const Vec<D>& hi) const;

 private:
  template <class Visit>
  double value(const Vec<D>& x, Visit&& for_each_point) const;

  SparseGrid<D> grid_;
  std::vector<Vec<D>> normals_;  // by grid slot
  double inv_h2_, cutoff2_, band2_, radius_, offset_;
};

template <int D>
using ApssField = PointSetField<D, ApssFit<D>>;
template <int D>
using ImlsField = PointSetField<D, ImlsFit<D>>;

extern template class PointSetField<2, ApssFit<2>>;
extern template class PointSetField<3, ApssFit<3>>;
extern template class PointSetField<2, ImlsFit<2>>;
extern template class PointSetField<3, ImlsFit<3>>;

}  // namespace brink::implicit
