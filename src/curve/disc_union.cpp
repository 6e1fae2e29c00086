#include "curve/disc_union.hpp"

#include <algorithm>
#include <cmath>

namespace brink::curve {

DiscUnion::DiscUnion(const std::vector<Vec<2>>& centres, double radius, double reach, int threads)
    : radius_(radius), reach_(reach) {
  grid_.build(centres, Vec<2>{0.0, 0.0}, reach_, threads);
}

double DiscUnion::operator()(const Vec<2>& x) const {
  double nearest2 = std::numeric_limits<double>::infinity();
  grid_.for_each_within(x, reach_, [&](std::uint32_t, double r2) { nearest2 = std::min(nearest2, r2); });
  return std::isinf(nearest2) ? nearest2 : std::sqrt(nearest2) - radius_;
}

DiscUnion::Local DiscUnion::local(const Vec<2>& lo, const Vec<2>& hi) const {
  Local l;
  l.disks_ = this;
  l.near_.gather(grid_, {}, lo, hi, reach_);
  return l;
}

double DiscUnion::Local::operator()(const Vec<2>& x) const {
  const double reach2 = disks_->reach_ * disks_->reach_;
  double nearest2 = std::numeric_limits<double>::infinity();
  for (const Vec<2>& p : near_.points) {
    const double r2 = squared_distance<2>(p, x);
    if (r2 <= reach2) nearest2 = std::min(nearest2, r2);
  }
  return std::isinf(nearest2) ? nearest2 : std::sqrt(nearest2) - disks_->radius_;
}

}  // namespace brink::curve
