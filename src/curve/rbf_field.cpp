#include "curve/rbf_field.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>

#include "brink/error.hpp"
#include "validation/team.hpp"

namespace brink::curve {
namespace {

// phi(r) = r^2 log r, written in r^2 to avoid a square root.
double tps(double r2) {
  return r2 > 0.0 ? 0.5 * r2 * std::log(r2) : 0.0;
}

}  // namespace

RbfField::RbfField(const std::vector<Vec<2>>& points, const std::vector<Vec<2>>& normals, double epsilon,
                   double offset, double band, std::size_t max_points, int threads)
    : band_(band) {
  const std::size_t m = points.size();
  if (m > max_points)
    throw InputError(fmt::format(
        "rbf: {} boundary particles exceed rbf_max_particles = {} (a dense system of {} unknowns); use the "
        "imls field",
        m, max_points, 3 * m + 3));
  grid_.build(points, Vec<2>{0.0, 0.0}, band, threads);

  Vec<2> lo = points[0], hi = points[0];
  for (const auto& p : points)
    for (int k = 0; k < 2; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  centre_ = 0.5 * (lo + hi);
  scale_ = 1.0 / std::sqrt(squared_distance<2>(lo, hi));

  const std::size_t n = 3 * m;
  centres_.resize(n);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n + 3));
  for (std::size_t i = 0; i < m; ++i) {
    const Vec<2> q = points[i] + offset * normals[i];
    centres_[i] = scale_ * (q - centre_);
    centres_[m + i] = scale_ * (q + epsilon * normals[i] - centre_);
    centres_[2 * m + i] = scale_ * (q - epsilon * normals[i] - centre_);
    rhs[static_cast<Eigen::Index>(m + i)] = scale_ * epsilon;
    rhs[static_cast<Eigen::Index>(2 * m + i)] = -scale_ * epsilon;
  }
  const auto N = static_cast<Eigen::Index>(n);
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(N + 3, N + 3);
  for (Eigen::Index r = 0; r < N; ++r) {
    for (Eigen::Index c = 0; c < r; ++c)
      a(r, c) = a(c, r) = tps(squared_distance<2>(centres_[r], centres_[c]));
    a(r, N) = a(N, r) = 1.0;
    a(r, N + 1) = a(N + 1, r) = centres_[r][0];
    a(r, N + 2) = a(N + 2, r) = centres_[r][1];
  }
  const ThreadLimit limit(threads);  // Eigen's blocked LU runs a team of omp_get_max_threads() otherwise
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(a);
  const double rcond = lu.rcond();
  if (!(rcond > 1e-15))
    throw InputError(fmt::format(
        "rbf: the system is singular (reciprocal condition {:.3g}): boundary particles coincide or lie "
        "closer than epsilon = {} to each other's off-surface points",
        rcond, epsilon));
  const Eigen::VectorXd x = lu.solve(rhs);
  weights_.assign(x.data(), x.data() + n);
  for (int k = 0; k < 3; ++k) affine_[k] = x[N + k];
}

double RbfField::sum(const Vec<2>& x) const {
  const Vec<2> y = scale_ * (x - centre_);
  double f = affine_[0] + affine_[1] * y[0] + affine_[2] * y[1];
  for (std::size_t k = 0; k < centres_.size(); ++k)
    f += weights_[k] * tps(squared_distance<2>(y, centres_[k]));
  return f / scale_;
}

double RbfField::operator()(const Vec<2>& x) const {
  bool near = false;
  grid_.for_each_within(x, band_, [&](std::uint32_t, double) { near = true; });
  return near ? sum(x) : std::numeric_limits<double>::quiet_NaN();
}

RbfField::Local RbfField::local(const Vec<2>& lo, const Vec<2>& hi) const {
  Local l;
  l.field_ = this;
  l.near_.gather(grid_, {}, lo, hi, band_);
  return l;
}

double RbfField::Local::operator()(const Vec<2>& x) const {
  const double band2 = field_->band_ * field_->band_;
  for (const Vec<2>& p : near_.points)
    if (squared_distance<2>(p, x) <= band2) return field_->sum(x);
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace brink::curve
