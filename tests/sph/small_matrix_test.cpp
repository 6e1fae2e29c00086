// Closed-form symmetric eigenvalues and solves against matrices with known spectra.
#include "sph/small_matrix.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace brink::sph {
namespace {

// R diag(e) R^T for the rotation R about a unit axis by angle t (Rodrigues).
Matrix<3> rotated_diagonal(const Vec<3>& e, const Vec<3>& axis, double t) {
  const double c = std::cos(t), s = std::sin(t);
  Matrix<3> r;
  const double x = axis[0], y = axis[1], z = axis[2];
  r[0] = {c + x * x * (1 - c), x * y * (1 - c) - z * s, x * z * (1 - c) + y * s};
  r[1] = {y * x * (1 - c) + z * s, c + y * y * (1 - c), y * z * (1 - c) - x * s};
  r[2] = {z * x * (1 - c) - y * s, z * y * (1 - c) + x * s, c + z * z * (1 - c)};
  Matrix<3> m{};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      for (int k = 0; k < 3; ++k) m[a][b] += r[a][k] * e[k] * r[b][k];
  return m;
}

TEST(SmallMatrix, Smallest2x2Eigenvalue) {
  EXPECT_NEAR(smallest_eigenvalue<2>({{{2.0, 1.0}, {1.0, 2.0}}}), 1.0, 1e-15);
  EXPECT_NEAR(smallest_eigenvalue<2>({{{0.5, 0.0}, {0.0, 0.9}}}), 0.5, 1e-15);
  EXPECT_NEAR(smallest_eigenvalue<2>({{{1.0, 1.0}, {1.0, 1.0}}}), 0.0, 1e-15);  // singular
}

TEST(SmallMatrix, Smallest3x3Eigenvalue) {
  const Vec<3> axis = {1 / std::sqrt(3.0), 1 / std::sqrt(3.0), 1 / std::sqrt(3.0)};
  EXPECT_NEAR(smallest_eigenvalue<3>(rotated_diagonal({0.3, 1.0, 2.0}, axis, 0.7)), 0.3, 1e-12);
  EXPECT_NEAR(smallest_eigenvalue<3>(rotated_diagonal({2.0, 0.5, 0.5}, {0, 0.6, 0.8}, 1.1)), 0.5, 1e-12);
  EXPECT_NEAR(smallest_eigenvalue<3>(rotated_diagonal({1.0, 1.0, 0.0}, {0.6, 0, 0.8}, 0.4)), 0.0, 1e-12);
  EXPECT_NEAR(smallest_eigenvalue<3>({{{0.7, 0, 0}, {0, 0.7, 0}, {0, 0, 0.7}}}), 0.7, 1e-15);
  EXPECT_NEAR(smallest_eigenvalue<3>({{{3, 0, 0}, {0, -1, 0}, {0, 0, 2}}}), -1.0, 1e-12);
}

TEST(SmallMatrix, SolveInvertsTheProduct) {
  const Matrix<3> a = rotated_diagonal({0.3, 1.0, 2.0}, {0.0, 0.6, 0.8}, 0.9);
  const Vec<3> x = {0.2, -1.5, 0.7};
  Vec<3> b{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) b[i] += a[i][j] * x[j];
  const Vec<3> y = solve<3>(a, b);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(y[i], x[i], 1e-12);

  const Matrix<2> m = {{{2.0, 0.5}, {0.5, 1.0}}};
  const Vec<2> z = solve<2>(m, {2.0 * 1.0 + 0.5 * -2.0, 0.5 * 1.0 + 1.0 * -2.0});
  EXPECT_NEAR(z[0], 1.0, 1e-14);
  EXPECT_NEAR(z[1], -2.0, 1e-14);
}

}  // namespace
}  // namespace brink::sph
