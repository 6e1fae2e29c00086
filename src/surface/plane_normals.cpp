#include "surface/plane_normals.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "spatial/grid.hpp"
#include "sph/particles.hpp"
#include "validation/interrupt.hpp"

namespace brink::surface {

namespace {

// The interior particles within `reach` of `centre` (local positions of `grid`, `interior` by slot):
// how many, and the sign of the sum of their offsets along n taken one by one in slot order (0: exactly
// zero, where plane_normals keeps the side n had).
struct InteriorSide {
  int count = 0;
  int sign = 0;
};

// Four lanes of vector arithmetic (two SSE2 or NEON registers, or one AVX one), written with the
// compilers' vector extensions so that the same code serves every target.
using V4 = double __attribute__((vector_size(32)));
using M4 = std::int64_t __attribute__((vector_size(32)));

struct Lanes {
  double sum[4] = {}, size[4] = {};
  std::int64_t count = 0;
};

// Adds to `lanes` the terms (offset from centre along n) of the slots [first, end) that are interior
// and within reach (reach2 its square), their magnitudes, and how many there are. Inlined into each
// build of it below.
__attribute__((always_inline)) inline void add_run_body(const Vec<3>* points, const std::uint8_t* interior,
                                                        std::uint32_t first, std::uint32_t end,
                                                        const Vec<3>& centre, double reach2, const Vec<3>& n,
                                                        Lanes& lanes) {
  const V4 cx = {centre[0], centre[0], centre[0], centre[0]},
           cy = {centre[1], centre[1], centre[1], centre[1]},
           cz = {centre[2], centre[2], centre[2], centre[2]};
  const V4 nx = {n[0], n[0], n[0], n[0]}, ny = {n[1], n[1], n[1], n[1]}, nz = {n[2], n[2], n[2], n[2]};
  const V4 r2 = {reach2, reach2, reach2, reach2};
  const M4 magnitude = {INT64_MAX, INT64_MAX, INT64_MAX, INT64_MAX};  // all bits but the sign's
  V4 sum = {}, size = {};
  M4 count = {};
  std::uint32_t s = first;
  auto add = [&](const V4& x, const V4& y, const V4& z, const M4& flagged) {
    const V4 dx = x - cx, dy = y - cy, dz = z - cz;
    const M4 counted = flagged & (dx * dx + dy * dy + dz * dz <= r2);
    const M4 term = __builtin_bit_cast(M4, V4(dx * nx + dy * ny + dz * nz)) & counted;  // 0.0 where not
    sum += __builtin_bit_cast(V4, term);
    size += __builtin_bit_cast(V4, term & magnitude);
    count -= counted;  // each counted lane is -1
  };
  for (; s + 4 <= end; s += 4) {
    const Vec<3>* p = points + s;
    const std::uint8_t* f = interior + s;
    add(V4{p[0][0], p[1][0], p[2][0], p[3][0]}, V4{p[0][1], p[1][1], p[2][1], p[3][1]},
        V4{p[0][2], p[1][2], p[2][2], p[3][2]}, M4{-(f[0] != 0), -(f[1] != 0), -(f[2] != 0), -(f[3] != 0)});
  }
  if (s < end) {  // the rest in the first lanes, the others not counted
    V4 x = {}, y = {}, z = {};
    M4 f = {};
    for (int l = 0; s < end; ++s, ++l)
      x[l] = points[s][0], y[l] = points[s][1], z[l] = points[s][2], f[l] = -(interior[s] != 0);
    add(x, y, z, f);
  }
  for (int l = 0; l < 4; ++l) lanes.sum[l] += sum[l], lanes.size[l] += size[l], lanes.count += count[l];
}

// The run's sum built for the baseline and, on x86-64, for AVX2, taken where the processor has it and
// BRINK_PORTABLE_VECTORS is not set (the tests run both; the 1.9M Enright frame: 0.35 -> 0.11 s).
// Neither build fuses a multiply and an add, so both compute each term to the bit; only the lanes'
// sums differ, and they decide a sign only where it is certain.
void add_run_baseline(const Vec<3>* points, const std::uint8_t* interior, std::uint32_t first,
                      std::uint32_t end, const Vec<3>& centre, double reach2, const Vec<3>& n, Lanes& lanes) {
  add_run_body(points, interior, first, end, centre, reach2, n, lanes);
}
#if defined(__x86_64__) && defined(__GNUC__)
#define BRINK_AVX2_RUN 1
__attribute__((target("avx2"))) void add_run_avx2(const Vec<3>* points, const std::uint8_t* interior,
                                                  std::uint32_t first, std::uint32_t end,
                                                  const Vec<3>& centre, double reach2, const Vec<3>& n,
                                                  Lanes& lanes) {
  add_run_body(points, interior, first, end, centre, reach2, n, lanes);
}
#endif

using AddRun = void (*)(const Vec<3>*, const std::uint8_t*, std::uint32_t, std::uint32_t, const Vec<3>&,
                        double, const Vec<3>&, Lanes&);

AddRun chosen_add_run() {
  static const AddRun chosen = [] {
#ifdef BRINK_AVX2_RUN
    if (std::getenv("BRINK_PORTABLE_VECTORS") == nullptr && __builtin_cpu_supports("avx2"))
      return &add_run_avx2;
#endif
    return &add_run_baseline;
  }();
  return chosen;
}

InteriorSide interior_side(const SparseGrid<3>& grid, const std::vector<std::uint8_t>& interior,
                           const Vec<3>& centre, double reach, const Vec<3>& n) {
  const double reach2 = reach * reach;
  InteriorSide side;
  // Summed in four lanes, with the terms' magnitudes: one serial chain of additions was most of the
  // time this took (5.5 % of the 113K bunny's reconstruct). Both that serial sum and the lanes' lie
  // within (count + 2) u |terms| of the exact one (Higham, Sec. 4.2), so where the lanes' sum is
  // farther from 0 than twice that (with room) the serial sum has its sign; otherwise it is taken.
  // Four particles at a time in vectors (each term's operations those of the serial sum, so the same
  // bits), the lanes kept in registers through a run and added up at its end (kept in memory that the
  // run's callback reached by reference, every term waited on the last one's store).
  Lanes lanes;
  const Vec<3>* points = grid.point_count() > 0 ? &grid.local_point(0) : nullptr;  // no run when empty
  const std::uint8_t* inside = interior.data();
  const AddRun add_run = chosen_add_run();
  grid.for_each_run_within(centre, reach, [&](std::uint32_t first, std::uint32_t end) {
    add_run(points, inside, first, end, centre, reach2, n, lanes);
  });
  side.count = static_cast<int>(lanes.count);
  const double* lane = lanes.sum;
  const double* size = lanes.size;
  const double sum = (lane[0] + lane[1]) + (lane[2] + lane[3]);
  const double magnitude = (size[0] + size[1]) + (size[2] + size[3]);
  if (std::abs(sum) > 1e-15 * (side.count + 4) * magnitude) {
    side.sign = sum > 0.0 ? 1 : -1;
    return side;
  }
  double along = 0.0;  // too close to call: the serial sum itself
  grid.for_each_within(centre, reach, [&](std::uint32_t s, double) {
    if (!interior[s]) return;
    const Vec<3> d = grid.local_point(s) - centre;
    along += d[0] * n[0] + d[1] * n[1] + d[2] * n[2];
  });
  side.sign = along > 0.0 ? 1 : along < 0.0 ? -1 : 0;
  return side;
}

constexpr int kMinimum = 5;          // points in a plane
constexpr int kInteriorMinimum = 3;  // interior particles that decide its side
// Flatter than a quarter: the points of a gmsh surface give hundredths; an SPH fluid's rough
// surface (PySPH's dam break at rho = 1.3 spacings) more, and there its planes (kept at up to a
// half) made a handle at t = 0.6 that the colour field's normals did not.
constexpr double kFlat = 0.25;

}  // namespace

const char* interior_side_build() {
  return chosen_add_run() == &add_run_baseline ? "baseline" : "avx2";
}

std::vector<Vec<3>> plane_normals(const std::vector<Vec<3>>& points, const std::vector<Vec<3>>& normals,
                                  double radius, int threads, const SparseGrid<3>* particles,
                                  std::span<const std::uint8_t> is_boundary, const Vec<3>& origin) {
  return PlaneNormals(points, radius, threads, particles, is_boundary, origin).finish(normals);
}

PlaneNormals::PlaneNormals(const std::vector<Vec<3>>& points, double radius, int threads,
                           const SparseGrid<3>* particles, std::span<const std::uint8_t> is_boundary,
                           const Vec<3>& origin)
    : points_(points),
      radius_(radius),
      threads_(threads),
      particles_(particles),
      origin_(origin),
      planes_(points.size(), Vec<3>{}),
      decided_(points.size(), Vec<3>{}),
      need_given_(points.size(), 1) {
  if (points.empty()) return;
  SparseGrid<3> grid;
  Vec<3> lo = points[0];
  for (const Vec<3>& p : points)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]);
  grid.build(points, lo, radius, threads);
  InterruptCheck stop;  // Ctrl-C from Python: the rest keep their normals
  // Both loops take the points in the grid's slot order, so that neighbouring points read the same
  // cells while they are in cache (in the input's order the loads missed it: the second loop took a
  // fifth longer on the 113K bunny). Each point's result is its own: the order changes no bits.
  sph::parallel_for(static_cast<std::uint32_t>(points.size()), threads, [&](std::uint32_t slot) {
    if (stop.requested()) return;
    const std::uint32_t i = grid.input_index(slot);
    const Vec<3> centre = points[i] - lo;
    // Offsets from the particle itself, so that the sums stay small; then centred on their mean.
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
    int count = 0;
    grid.for_each_within(centre, radius, [&](std::uint32_t s, double) {
      const Vec<3> d = grid.local_point(s) - centre;
      const Eigen::Vector3d e(d[0], d[1], d[2]);
      sum += e;
      second += e * e.transpose();
      ++count;
    });
    if (count < kMinimum) return;
    const Eigen::Vector3d mean = sum / count;
    const Eigen::Matrix3d spread = second / count - mean * mean.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
    eigen.computeDirect(spread);
    const Eigen::Vector3d& l = eigen.eigenvalues();  // ascending
    if (!(l[0] <= kFlat * l[1])) return;
    const Eigen::Vector3d n = eigen.eigenvectors().col(0).normalized();
    planes_[i] = {n[0], n[1], n[2]};
  });
  stop.throw_if_requested("surface");  // the signal was taken here: later stages would not see it
  if (!particles) return;
  // The flags in the grid's slot order, read next to the positions: by input index each was a cache
  // miss.
  interior_.resize(particles->point_count());
  for (std::uint32_t s = 0; s < interior_.size(); ++s) interior_[s] = !is_boundary[particles->input_index(s)];
  sph::parallel_for(static_cast<std::uint32_t>(points.size()), threads, [&](std::uint32_t slot) {
    if (stop.requested()) return;
    const std::uint32_t i = grid.input_index(slot);
    if (!has_plane(i)) return;  // the given normal
    const Vec<3>& n = planes_[i];
    const InteriorSide side = interior_side(*particles, interior_, points[i] - origin, 2.0 * radius, n);
    if (side.count < kInteriorMinimum || side.sign == 0) return;
    decided_[i] = side.sign > 0 ? -1.0 * n : n;
    need_given_[i] = 0;
  });
  stop.throw_if_requested("surface");
}

std::vector<Vec<3>> PlaneNormals::finish(const std::vector<Vec<3>>& given) const {
  std::vector<Vec<3>> out = decided_;
  std::vector<std::uint32_t> rest;
  for (std::uint32_t i = 0; i < need_given_.size(); ++i)
    if (need_given_[i]) rest.push_back(i);
  InterruptCheck stop;
  sph::parallel_for(static_cast<std::uint32_t>(rest.size()), threads_, [&](std::uint32_t r) {
    if (stop.requested()) return;
    const std::uint32_t i = rest[r];
    const Vec<3>& plane = planes_[i];
    // The plane turned to the given normal's side, or the given normal where there is no plane.
    const bool turned = plane[0] * given[i][0] + plane[1] * given[i][1] + plane[2] * given[i][2] < 0.0;
    Vec<3> n = !has_plane(i) ? given[i] : turned ? -1.0 * plane : plane;
    if (particles_) {
      const InteriorSide side = interior_side(*particles_, interior_, points_[i] - origin_, 2.0 * radius_, n);
      if (side.count < kInteriorMinimum)
        n = given[i];
      else if (side.sign > 0)
        n = -1.0 * n;
    }
    out[i] = n;
  });
  stop.throw_if_requested("surface");
  return out;
}

}  // namespace brink::surface
