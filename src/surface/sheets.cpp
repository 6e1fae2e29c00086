#include "surface/sheets.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "spatial/grid.hpp"
#include "sph/particles.hpp"
#include "validation/interrupt.hpp"

namespace brink::surface {
namespace {

// Eigenvalues of a symmetric 3x3 matrix (upper triangle), ascending: the trigonometric solution of the
// characteristic cubic (Smith 1961).
std::array<double, 3> eigenvalues(const double a[3][3]) {
  const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
  const double q = (a[0][0] + a[1][1] + a[2][2]) / 3.0;
  const double d0 = a[0][0] - q, d1 = a[1][1] - q, d2 = a[2][2] - q;
  const double p = std::sqrt((d0 * d0 + d1 * d1 + d2 * d2 + 2.0 * off) / 6.0);
  if (p == 0.0) return {q, q, q};
  const double b00 = d0 / p, b11 = d1 / p, b22 = d2 / p;
  const double b01 = a[0][1] / p, b02 = a[0][2] / p, b12 = a[1][2] / p;
  const double det =
      b00 * (b11 * b22 - b12 * b12) - b01 * (b01 * b22 - b12 * b02) + b02 * (b01 * b12 - b11 * b02);
  const double phi = std::acos(std::clamp(0.5 * det, -1.0, 1.0)) / 3.0;
  const double hi = q + 2.0 * p * std::cos(phi),
               lo = q + 2.0 * p * std::cos(phi + 2.0 * std::numbers::pi / 3.0);
  return {lo, 3.0 * q - hi - lo, hi};
}

// A unit eigenvector of the symmetric matrix a (upper triangle) for its eigenvalue l: the longest cross
// product of two rows of a - l I.
Vec<3> eigenvector(const double a[3][3], double l) {
  const Vec<3> r[3] = {
      {a[0][0] - l, a[0][1], a[0][2]}, {a[0][1], a[1][1] - l, a[1][2]}, {a[0][2], a[1][2], a[2][2] - l}};
  Vec<3> best{};
  double longest = -1.0;
  for (int i = 0; i < 3; ++i) {
    const Vec<3>&u = r[i], &v = r[(i + 1) % 3];
    const Vec<3> c = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    const double length = squared_norm<3>(c);
    if (length > longest) longest = length, best = c;
  }
  return (1.0 / std::sqrt(longest)) * best;
}

}  // namespace

std::vector<std::uint8_t> sheet_particles(const SparseGrid<3>& grid,
                                          std::span<const std::uint8_t> is_boundary, double rho,
                                          int threads) {
  std::vector<std::uint8_t> sheet(grid.point_count(), 0);
  // By grid slot: at least 3 neighbours within rho, all boundary particles (the thin parts' test below).
  std::vector<std::uint8_t> may_be_thin(grid.point_count(), 0);
  // The flags in slot order, read next to the positions (by input index each neighbour's was a cache
  // miss: the first loop below took 3 % of the 113K bunny's reconstruct).
  std::vector<std::uint8_t> boundary(grid.point_count());
  for (std::uint32_t s = 0; s < boundary.size(); ++s) boundary[s] = is_boundary[grid.input_index(s)];
  constexpr double kThickness = 0.25, kSpan = 0.25, kBalance = 0.25;
  InterruptCheck stop;  // Ctrl-C from Python: the rest of the particles are skipped
  sph::parallel_for(static_cast<std::uint32_t>(grid.point_count()), threads, [&](std::uint32_t s) {
    if (stop.requested()) return;
    if (!boundary[s]) return;
    const std::uint32_t i = grid.input_index(s);
    const Vec<3>& x = grid.local_point(s);
    double m[3][3] = {};
    int count = 0;
    bool all_boundary = true;  // the detector flags every particle of a one-particle-thick sheet
    grid.for_each_within(x, rho, [&](std::uint32_t t, double) {
      // After an interior neighbour nothing below is read: most boundary particles (a volume's
      // surface) have one within rho.
      if (t == s || !all_boundary) return;
      all_boundary = boundary[t];
      if (!all_boundary) return;
      const Vec<3> d = grid.local_point(t) - x;
      for (int a = 0; a < 3; ++a)
        for (int b = a; b < 3; ++b) m[a][b] += d[a] * d[b];
      ++count;
    });
    if (count < 3 || !all_boundary) return;
    may_be_thin[s] = 1;
    const std::array<double, 3> e = eigenvalues(m);
    if (!(e[1] >= kSpan * e[2]) || !(e[0] < e[1])) return;  // on a line, or no plane stands out
    const Vec<3> normal = eigenvector(m, e[0]);
    // Flat within rho, and balanced across the plane within 2 rho: the mean offset across it at most a
    // quarter of the mean distance. Half a ball of particles (a surface, whose next layer may lie
    // just beyond rho) gives a half; a film curved to a radius of 5 rho about 0.1.
    bool flat = true;
    int above = 0, below = 0;
    double across_sum = 0.0, distance_sum = 0.0;
    const double r2 = rho * rho;
    grid.for_each_within(x, 2.0 * rho, [&](std::uint32_t t, double d2) {
      const Vec<3> d = grid.local_point(t) - x;
      const double across = d[0] * normal[0] + d[1] * normal[1] + d[2] * normal[2];
      if (d2 <= r2) flat = flat && std::abs(across) <= kThickness * rho;
      across_sum += across;
      distance_sum += std::sqrt(d2);
      if (d2 - across * across > r2) return;  // only straight above or below: not the sheet's own bend
      above += across > 0.5 * rho;
      below += across < -0.5 * rho;
    });
    // Fluid on both sides of a sheet (where it crosses a volume) fills both about equally.
    const bool one_sided = std::min(above, below) < kBalance * std::max(above, below);
    sheet[i] = flat && !one_sided && std::abs(across_sum) <= kBalance * distance_sum ? kSheet : 0;
  });
  // A sheet particle with no other within rho is a surface particle that passed by chance (on the 98K
  // bunny, one on a flat stretch whose next layer lies just beyond rho): a sheet of one particle has no
  // area to wrap, and its envelope stood 0.9 rho off the surface there. It keeps its normal. Found
  // before any is cleared, so that the order does not matter.
  std::vector<std::uint32_t> lone;
  for (std::uint32_t s = 0; s < grid.point_count(); ++s) {
    if (sheet[grid.input_index(s)] != kSheet) continue;
    bool alone = true;
    grid.for_each_within(grid.local_point(s), rho, [&](std::uint32_t t, double) {
      alone = alone && (t == s || sheet[grid.input_index(t)] != kSheet);
    });
    if (alone) lone.push_back(grid.input_index(s));
  }
  for (const std::uint32_t i : lone) sheet[i] = 0;
  // Thin parts: no interior particle within 1.5 rho, and those particles flatter than a ball (the
  // smallest eigenvalue of their spread at most half the largest; a slab two particles thick gives
  // a fifth to a quarter, three thick a half to two thirds), so that boundary flags on every particle of a
  // volume (rho below the spacing) do not pass for one. A volume's face has its inside within about one
  // spacing (rho / 1.3 to rho / 1.5 at the usual spacings); on the 14K bunny (gmsh's, sampled more
  // densely at its surface) 26 of 6,009 boundary particles are thin, at the tip of an ear.
  constexpr double kFlat = 0.5;
  stop.throw_if_requested("surface");
  sph::parallel_for(static_cast<std::uint32_t>(grid.point_count()), threads, [&](std::uint32_t s) {
    if (stop.requested()) return;
    const std::uint32_t i = grid.input_index(s);
    if (!may_be_thin[s] || sheet[i] == kSheet) return;
    const Vec<3>& x = grid.local_point(s);
    bool interior = false;
    int count = 0;
    double sum[3] = {}, m[3][3] = {};
    grid.for_each_within(x, 1.5 * rho, [&](std::uint32_t t, double) {
      interior = interior || !boundary[t];
      const Vec<3> d = grid.local_point(t) - x;
      for (int a = 0; a < 3; ++a) {
        sum[a] += d[a];
        for (int b = a; b < 3; ++b) m[a][b] += d[a] * d[b];
      }
      ++count;
    });
    if (interior) return;
    for (int a = 0; a < 3; ++a)
      for (int b = a; b < 3; ++b) m[a][b] -= sum[a] * sum[b] / count;
    const std::array<double, 3> e = eigenvalues(m);
    if (e[0] <= kFlat * e[2]) sheet[i] = kThin;
  });
  stop.throw_if_requested("surface");
  // The rim: boundary particles within rho of a sheet particle (where a sheet joins a volume, the
  // particles next to the volume are not flat), so that the envelope reaches the volume. Marked from
  // the sheet particles, which are few.
  for (std::uint32_t s = 0; s < grid.point_count(); ++s) {
    if (sheet[grid.input_index(s)] != kSheet) continue;
    grid.for_each_within(grid.local_point(s), rho, [&](std::uint32_t t, double) {
      std::uint8_t& f = sheet[grid.input_index(t)];
      if (boundary[t] && f == 0) f = kSheetRim;
    });
  }
  return sheet;
}

}  // namespace brink::surface
