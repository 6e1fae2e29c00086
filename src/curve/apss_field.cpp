#include "curve/apss_field.hpp"

#include <algorithm>
#include <limits>

namespace brink::curve {

ApssField::ApssField(const std::vector<Vec<2>>& points, const std::vector<Vec<2>>& normals, double h,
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

// The circle s(y) = u0 + u . y + u4 |y|^2 in coordinates y = p - x (so x is the origin), fitted with
// the closed form of Guennebaud & Gross (2007, Sec. 3.2): u4 from the covariance of positions and
// normals, then u so that grad s matches the mean normal, then u0 so that s vanishes at the mean
// position.
template <class Visit>
double ApssField::value(const Vec<2>& x, Visit&& for_each_point) const {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  double nearest = std::numeric_limits<double>::infinity();
  double sw = 0.0, pn = 0.0, pp = 0.0;
  Vec<2> mp{}, mn{};
  for_each_point([&](const Vec<2>& q, const Vec<2>& n, double r2) {
    nearest = std::min(nearest, r2);
    if (r2 > cutoff2_) return;
    const double w = std::exp(-r2 * inv_h2_);
    const Vec<2> p = q - x;
    sw += w;
    mp = mp + w * p;
    mn = mn + w * n;
    pn += w * (p[0] * n[0] + p[1] * n[1]);
    pp += w * r2;
  });
  if (nearest > band2_ || !(sw > 0.0)) return nan;
  mp = (1.0 / sw) * mp;
  mn = (1.0 / sw) * mn;
  pn /= sw;
  pp /= sw;
  const double spread = pp - squared_norm<2>(mp);  // weighted variance of the positions
  const double u4 = spread > 1e-12 * pp ? 0.5 * (pn - (mp[0] * mn[0] + mp[1] * mn[1])) / spread : 0.0;
  const Vec<2> u = mn - (2.0 * u4) * mp;
  const double u0 = -(u[0] * mp[0] + u[1] * mp[1]) - u4 * pp;
  const double g2 = squared_norm<2>(u);  // |grad s|^2 at x
  if (!(g2 > 0.0)) return nan;
  // Centre c = -u / (2 u4), r^2 = |c|^2 - u0 / u4. The signed distance from x to the circle, negative
  // on the fluid's side (inside it for u4 > 0, outside for u4 < 0), is |c| - r or r - |c|; both reduce
  // to 2 u0 / (|u| (1 + sqrt(1 - k))) with k = 4 u0 u4 / |u|^2, which has no cancellation and turns
  // into the line's u0 / |u| as u4 -> 0. k > 1 (no real circle: the points disagree) is clamped.
  const double k = std::min(1.0, 4.0 * u0 * u4 / g2);
  return 2.0 * u0 / (std::sqrt(g2) * (1.0 + std::sqrt(1.0 - k))) - offset_;
}

double ApssField::operator()(const Vec<2>& x) const {
  return value(x, [&](auto&& visit) {
    grid_.for_each_within(x, radius_,
                          [&](std::uint32_t s, double r2) { visit(grid_.local_point(s), normals_[s], r2); });
  });
}

ApssField::Local ApssField::local(const Vec<2>& lo, const Vec<2>& hi) const {
  Local l;
  l.field_ = this;
  l.near_.gather(grid_, normals_, lo, hi, radius_);
  return l;
}

double ApssField::Local::operator()(const Vec<2>& x) const {
  const double r2max = field_->radius_ * field_->radius_;
  return field_->value(x, [&](auto&& visit) {
    for (std::size_t k = 0; k < near_.points.size(); ++k) {
      const double r2 = squared_distance<2>(near_.points[k], x);
      if (r2 <= r2max) visit(near_.points[k], near_.normals[k], r2);
    }
  });
}

}  // namespace brink::curve
