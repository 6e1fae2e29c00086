// Particles that the fitted field leaves outside the fluid (in a filament one particle thick, where no
// normal tells one side from the other) and boundary particles without a normal (a lone droplet) are
// added back as disks of radius `offset`: the fluid is the union, min(field, distance to the disks).
#pragma once

#include <limits>
#include <vector>

#include "implicit/local_points.hpp"
#include "spatial/grid.hpp"
#include "validation/interrupt.hpp"

namespace brink::curve {

class DiscUnion {
 public:
  // Exact within `reach` (> radius) of a centre; the caller's grid needs reach >= radius + 2 cells,
  // so that every corner of a cell that the circle crosses has a value.
  DiscUnion(const std::vector<Vec<2>>& centres, double radius, double reach, int threads);

  bool empty() const { return grid_.point_count() == 0; }
  std::size_t size() const { return grid_.point_count(); }

  // Signed distance to the union of the disks within `reach` of a centre; +infinity farther out.
  double operator()(const Vec<2>& x) const;

  // Near one box: its centres gathered once (see local_points.hpp).
  class Local {
   public:
    double operator()(const Vec<2>& x) const;

   private:
    friend class DiscUnion;
    const DiscUnion* disks_ = nullptr;
    implicit::LocalPoints<2> near_;
  };
  Local local(const Vec<2>& lo, const Vec<2>& hi) const;

 private:
  SparseGrid<2> grid_;
  double radius_, reach_;
};

// The particles (all of them, `points` in the field's frame) where field(p) >= 0, then every point of
// `unoriented`.
template <class Field>
std::vector<Vec<2>> outside_particles(const std::vector<Vec<2>>& points,
                                      const std::vector<Vec<2>>& unoriented, const Field& field,
                                      int threads) {
  std::vector<char> outside(points.size(), 0);
  const auto n = static_cast<std::int64_t>(points.size());
  InterruptCheck stop;  // Ctrl-C from Python
#pragma omp parallel for num_threads(threads) schedule(dynamic, 256)
  for (std::int64_t i = 0; i < n; ++i)
    if (!stop.requested()) outside[i] = field(points[i]) >= 0.0;  // NaN: not near the surface
  stop.throw_if_requested("curves");
  std::vector<Vec<2>> out;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (outside[i]) out.push_back(points[i]);
  out.insert(out.end(), unoriented.begin(), unoriented.end());
  return out;
}

}  // namespace brink::curve
