#include "implicit/point_set_field.hpp"

#include <algorithm>
#include <limits>

namespace brink::implicit {

template <int D, class Fit>
PointSetField<D, Fit>::PointSetField(const std::vector<Vec<D>>& points, const std::vector<Vec<D>>& normals,
                                     double h, double offset, double band, int threads)
    : inv_h2_(1.0 / (h * h)),
      cutoff2_(9.0 * h * h),
      band2_(band * band),
      radius_(std::max(3.0 * h, band)),
      offset_(offset) {
  // 2D: cells of a third of the search radius; the search reads 7 x 7 of them and skips the corners
  // beyond the circle, about half the particles that 3 x 3 cells of the full radius would hold. 3D:
  // a half (5^3 cells; 7^3 lookups cost more than the points they save on a surface).
  grid_.build(points, Vec<D>{}, radius_ / (D == 2 ? 3.0 : 2.0), threads);
  normals_.resize(points.size());
  for (std::uint32_t s = 0; s < grid_.point_count(); ++s) normals_[s] = normals[grid_.input_index(s)];
}

template <int D, class Fit>
template <class Visit>
double PointSetField<D, Fit>::value(const Vec<D>& x, Visit&& for_each_point) const {
  double nearest = std::numeric_limits<double>::infinity();
  Fit fit;
  for_each_point([&](const Vec<D>& q, const Vec<D>& n, double r2) {
    nearest = std::min(nearest, r2);
    if (r2 > cutoff2_) return;
    fit.add(std::exp(-r2 * inv_h2_), q - x, n, r2);
  });
  if (nearest > band2_) return std::numeric_limits<double>::quiet_NaN();
  return fit.distance() - offset_;
}

template <int D, class Fit>
double PointSetField<D, Fit>::operator()(const Vec<D>& x) const {
  return value(x, [&](auto&& visit) {
    grid_.for_each_within(x, radius_,
                          [&](std::uint32_t s, double r2) { visit(grid_.local_point(s), normals_[s], r2); });
  });
}

namespace {

// A Local's arrays, kept by each thread between its blocks.
template <int D>
struct LocalArrays {
  std::vector<Vec<D>> points, normals;
  std::vector<std::uint32_t> members;
  std::array<std::vector<double>, D> axis;
  std::vector<double> r2;
  std::vector<std::pair<std::uint32_t, double>> within;
};

constexpr std::size_t kSpares = 4;  // a thread holds one Local at a time; a few more are not worth keeping

// Reserved at once, so that a destructor's push_back never allocates (nor throws).
template <int D>
std::vector<LocalArrays<D>>& spare_arrays() {
  static thread_local std::vector<LocalArrays<D>> spares = [] {
    std::vector<LocalArrays<D>> v;
    v.reserve(kSpares);
    return v;
  }();
  return spares;
}

}  // namespace

template <int D, class Fit>
PointSetField<D, Fit>::Local::~Local() {
  if (near_.points.capacity() == 0) return;  // moved from, or never gathered: nothing to keep
  std::vector<LocalArrays<D>>& spares = spare_arrays<D>();
  if (spares.size() >= kSpares) return;
  spares.push_back({std::move(near_.points), std::move(near_.normals), std::move(members_),
                    std::move(member_axis_), std::move(r2_), std::move(within_)});
}

template <int D, class Fit>
void PointSetField<D, Fit>::Local::take_spares() {
  std::vector<LocalArrays<D>>& spares = spare_arrays<D>();
  if (spares.empty()) return;
  LocalArrays<D>& a = spares.back();
  near_.points = std::move(a.points), near_.normals = std::move(a.normals), members_ = std::move(a.members);
  member_axis_ = std::move(a.axis), r2_ = std::move(a.r2), within_ = std::move(a.within);
  spares.pop_back();
  near_.points.clear(), near_.normals.clear(), members_.clear(), r2_.clear(), within_.clear();
  for (auto& axis : member_axis_) axis.clear();
}

template <int D, class Fit>
typename PointSetField<D, Fit>::Local PointSetField<D, Fit>::local(const Vec<D>& lo, const Vec<D>& hi) const {
  Local l;
  l.take_spares();
  l.field_ = this;
  l.near_.gather(grid_, normals_, lo, hi, radius_);
  l.lo_ = lo;
  for (int k = 0; k < D; ++k) l.step_[k] = (hi[k] - lo[k]) / Local::kSplit;
  l.count_.fill(Local::kNotMade);
  return l;
}

template <int D, class Fit>
int PointSetField<D, Fit>::Local::part_of(const Vec<D>& x) const {
  // Short lists are scanned whole: a part's list would cost more than it saves.
  if (near_.points.size() <= 32) return kWhole;
  int part = 0;
  for (int k = D - 1; k >= 0; --k) {
    if (!(step_[k] > 0.0)) return kWhole;
    const double t = (x[k] - lo_[k]) / step_[k];
    if (!(t >= -1e-9 && t <= kSplit + 1e-9)) return kWhole;
    part = part * kSplit + std::clamp(static_cast<int>(std::floor(t)), 0, kSplit - 1);
  }
  return part;
}

template <int D, class Fit>
void PointSetField<D, Fit>::Local::make_part(int part) const {
  first_[part] = static_cast<std::uint32_t>(members_.size());
  auto add = [&](std::size_t i) {
    members_.push_back(static_cast<std::uint32_t>(i));
    for (int k = 0; k < D; ++k) member_axis_[k].push_back(near_.points[i][k]);
  };
  if (part == kWhole) {
    for (std::size_t i = 0; i < near_.points.size(); ++i) add(i);
  } else {
    // The part's box, grown by a millionth of a part against the rounding of part_of(): every point
    // within the radius of a position in the part lies within the radius of the grown box.
    Vec<D> lo, hi;
    for (int k = 0, rest = part; k < D; ++k, rest /= kSplit) {
      const double grow = 1e-6 * step_[k];
      lo[k] = lo_[k] + (rest % kSplit) * step_[k] - grow;
      hi[k] = lo_[k] + (rest % kSplit + 1) * step_[k] + grow;
    }
    const double r2max = field_->radius_ * field_->radius_ * (1.0 + 1e-12);
    for (std::size_t i = 0; i < near_.points.size(); ++i) {
      double gap2 = 0.0;
      for (int k = 0; k < D; ++k) {
        const double g = std::max({lo[k] - near_.points[i][k], near_.points[i][k] - hi[k], 0.0});
        gap2 += g * g;
      }
      if (gap2 <= r2max) add(i);
    }
  }
  count_[part] = static_cast<std::uint32_t>(members_.size()) - first_[part];
}

template <int D, class Fit>
double PointSetField<D, Fit>::Local::operator()(const Vec<D>& x) const {
  const PointSetField& f = *field_;
  const double r2max = f.radius_ * f.radius_;
  const int part = part_of(x);
  if (count_[part] == kNotMade) make_part(part);
  const std::size_t first = first_[part], n = count_[part];
  // The squared distances first (the same sums as squared_distance(), one loop the compiler
  // vectorises), then those within reach kept without a branch (whether a point lies within is a coin
  // flip for the branch predictor), and only then the weights, so that a position beyond the band
  // (NaN) costs no exp. The fit adds the same points in the same order as value(), so its bits are
  // the same.
  if (within_.size() < n) within_.resize(n), r2_.resize(n);
  double* __restrict r2 = r2_.data();
  const double* __restrict axis[D];
  for (int k = 0; k < D; ++k) axis[k] = member_axis_[k].data() + first;
  for (std::size_t j = 0; j < n; ++j) {  // vectorised: no branch, no store but r2[j]
    double s = 0.0;
    for (int k = 0; k < D; ++k) {
      const double d = axis[k][j] - x[k];
      s += d * d;
    }
    r2[j] = s;
  }
  // The band (<= the reach) decides on the nearest point, before the points within reach are kept:
  // most positions asked lie beyond it (57 % on the 113K bunny). A minimum in four lanes, which is
  // the same minimum in any order.
  constexpr double inf = std::numeric_limits<double>::infinity();
  double lane[4] = {inf, inf, inf, inf};
  std::size_t j = 0;
  for (; j + 4 <= n; j += 4)
    for (int l = 0; l < 4; ++l) lane[l] = std::min(lane[l], r2[j + l]);
  for (; j < n; ++j) lane[0] = std::min(lane[0], r2[j]);
  if (std::min(std::min(lane[0], lane[1]), std::min(lane[2], lane[3])) > f.band2_)
    return std::numeric_limits<double>::quiet_NaN();
  std::pair<std::uint32_t, double>* within = within_.data();
  std::size_t count = 0;
  for (std::size_t j = 0; j < n; ++j) {
    within[count] = {static_cast<std::uint32_t>(j), r2[j]};
    count += r2[j] <= r2max;
  }
  const std::uint32_t* index = members_.data() + first;
  Fit fit;
  for (std::size_t j = 0; j < count; ++j) {
    const auto [m, d2] = within[j];
    if (d2 > f.cutoff2_) continue;
    const std::uint32_t k = index[m];
    fit.add(std::exp(-d2 * f.inv_h2_), near_.points[k] - x, near_.normals[k], d2);
  }
  return fit.distance() - f.offset_;
}

template class PointSetField<2, ApssFit<2>>;
template class PointSetField<3, ApssFit<3>>;
template class PointSetField<2, ImlsFit<2>>;
template class PointSetField<3, ImlsFit<3>>;

}  // namespace brink::implicit
