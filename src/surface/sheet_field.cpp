#include "surface/sheet_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "sph/particles.hpp"

namespace brink::surface {

SheetField::SheetField(const std::vector<Vec<3>>& points, double h, double band, double least_half,
                       int threads)
    : h_(h),
      inv_h2_(1.0 / (h * h)),
      cutoff2_(9.0 * h * h),
      band2_(band * band),
      radius_(std::max(3.0 * h, band)),
      least_half_(least_half) {
  grid_.build(points, Vec<3>{}, 0.5 * radius_, threads);
  density_.assign(grid_.point_count(), 0.0);
  sph::parallel_for(static_cast<std::uint32_t>(grid_.point_count()), threads, [&](std::uint32_t s) {
    double sum = 0.0;
    grid_.for_each_within(grid_.local_point(s), 3.0 * h_,
                          [&](std::uint32_t, double r2) { sum += std::exp(-r2 * inv_h2_); });
    density_[s] = sum;
  });
}

template <class ForEach>
double SheetField::value(ForEach&& for_each) const {
  double nearest = std::numeric_limits<double>::infinity(), sum = 0.0, weighted = 0.0;
  for_each([&](double density, double r2) {
    nearest = std::min(nearest, r2);
    if (r2 > cutoff2_) return;
    const double w = std::exp(-r2 * inv_h2_);
    sum += w;
    weighted += w * density;
  });
  if (nearest > band2_ || !(sum > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  const double n = weighted / sum;  // the sheet's own density N, near x
  const double distance = h_ * std::sqrt(std::max(0.0, std::log(n / sum)));
  const double half_spacing = 0.5 * h_ * std::sqrt(std::numbers::pi / n);
  return distance - std::max(half_spacing, least_half_);
}

double SheetField::operator()(const Vec<3>& x) const {
  return value([&](auto&& visit) {
    grid_.for_each_within(x, radius_, [&](std::uint32_t s, double r2) { visit(density_[s], r2); });
  });
}

SheetField::Local SheetField::local(const Vec<3>& lo, const Vec<3>& hi) const {
  Local l;
  l.field_ = this;
  if (empty()) return l;
  // Most blocks lie far from every sheet particle (on a volume's surface the sheets are a thin part
  // here and there): the box of the grid's full cells settles them without a search.
  const double cell = grid_.cell_size();
  double apart2 = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double first = static_cast<double>(grid_.cells_lo()[k]) * cell,
                 last = static_cast<double>(grid_.cells_hi()[k] + 1) * cell;
    const double margin = rounding_margin(cell, std::max({std::abs(lo[k]), std::abs(hi[k]), std::abs(last)}));
    const double g = std::max(0.0, std::max(first - hi[k], lo[k] - last) - margin);
    apart2 += g * g;
  }
  if (apart2 > radius_ * radius_) return l;
  const Vec<3> centre = 0.5 * (lo + hi);
  const double reach = radius_ + 0.5 * std::sqrt(squared_distance<3>(lo, hi));
  grid_.for_each_within(centre, reach, [&](std::uint32_t s, double) {
    const Vec<3>& p = grid_.local_point(s);
    double gap2 = 0.0;
    for (int k = 0; k < 3; ++k) {
      const double g = std::max({lo[k] - p[k], p[k] - hi[k], 0.0});
      gap2 += g * g;
    }
    if (gap2 > radius_ * radius_) return;
    l.points_.push_back(p);
    l.density_.push_back(density_[s]);
  });
  return l;
}

double SheetField::Local::operator()(const Vec<3>& x) const {
  if (points_.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double r2max = field_->radius_ * field_->radius_;
  return field_->value([&](auto&& visit) {
    for (std::size_t k = 0; k < points_.size(); ++k) {
      const double r2 = squared_distance<3>(points_[k], x);
      if (r2 <= r2max) visit(density_[k], r2);
    }
  });
}

}  // namespace brink::surface
