#include "curve/imls_field.hpp"

#include <algorithm>
#include <limits>

namespace brink::curve {

ImlsField::ImlsField(const std::vector<Vec<2>>& points, const std::vector<Vec<2>>& normals, double h,
                     double offset, double band, int threads)
    : inv_h2_(1.0 / (h * h)),
      cutoff2_(9.0 * h * h),
      band2_(band * band),
      radius_(std::max(3.0 * h, band)),
      offset_(offset) {
  // Cells of a third of the search radius: the search reads 7 x 7 of them and skips the corners beyond
  // the circle, about half the particles that 3 x 3 cells of the full radius would hold.
  grid_.build(points, Vec<2>{0.0, 0.0}, radius_ / 3.0, threads);
  normals_.resize(points.size());
  for (std::uint32_t s = 0; s < grid_.point_count(); ++s) normals_[s] = normals[grid_.input_index(s)];
}

template <class Visit>
double ImlsField::value(const Vec<2>& x, Visit&& for_each_point) const {
  double nearest = std::numeric_limits<double>::infinity();
  double num = 0.0, den = 0.0;
  for_each_point([&](const Vec<2>& q, const Vec<2>& n, double r2) {
    nearest = std::min(nearest, r2);
    if (r2 > cutoff2_) return;
    const double w = std::exp(-r2 * inv_h2_);
    const Vec<2> d = x - q;
    num += w * (d[0] * n[0] + d[1] * n[1]);
    den += w;
  });
  if (nearest > band2_ || !(den > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  return num / den - offset_;
}

double ImlsField::operator()(const Vec<2>& x) const {
  return value(x, [&](auto&& visit) {
    grid_.for_each_within(x, radius_,
                          [&](std::uint32_t s, double r2) { visit(grid_.local_point(s), normals_[s], r2); });
  });
}

ImlsField::Local ImlsField::local(const Vec<2>& lo, const Vec<2>& hi) const {
  Local l;
  l.field_ = this;
  l.near_.gather(grid_, normals_, lo, hi, radius_);
  return l;
}

double ImlsField::Local::operator()(const Vec<2>& x) const {
  const double r2max = field_->radius_ * field_->radius_;
  return field_->value(x, [&](auto&& visit) {
    for (std::size_t k = 0; k < near_.points.size(); ++k) {
      const double r2 = squared_distance<2>(near_.points[k], x);
      if (r2 <= r2max) visit(near_.points[k], near_.normals[k], r2);
    }
  });
}

}  // namespace brink::curve
