#include "surface/plane_normals.hpp"

#include <Eigen/Eigenvalues>

#include "spatial/grid.hpp"
#include "sph/particles.hpp"
#include "validation/interrupt.hpp"

namespace brink::surface {

std::vector<Vec<3>> plane_normals(const std::vector<Vec<3>>& points, const std::vector<Vec<3>>& normals,
                                  double radius, int threads, const SparseGrid<3>* particles,
                                  std::span<const std::uint8_t> is_boundary, const Vec<3>& origin) {
  std::vector<Vec<3>> out = normals;
  if (points.empty()) return out;
  SparseGrid<3> grid;
  Vec<3> lo = points[0];
  for (const Vec<3>& p : points)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]);
  grid.build(points, lo, radius, threads);
  constexpr int kMinimum = 5;
  // Flatter than a quarter: the points of a gmsh surface give hundredths; an SPH fluid's rough
  // surface (PySPH's dam break at rho = 1.3 spacings) more, and there its planes (kept at up to a
  // half) made a handle at t = 0.6 that the colour field's normals did not.
  constexpr double kFlat = 0.25;
  InterruptCheck stop;  // Ctrl-C from Python: the rest keep their normals
  sph::parallel_for(static_cast<std::uint32_t>(points.size()), threads, [&](std::uint32_t i) {
    if (stop.requested()) return;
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
    Eigen::Vector3d n = eigen.eigenvectors().col(0).normalized();
    const Vec<3>& given = normals[i];
    if (n[0] * given[0] + n[1] * given[1] + n[2] * given[2] < 0.0) n = -n;
    out[i] = {n[0], n[1], n[2]};
  });
  stop.throw_if_requested("surface");  // the signal was taken here: later stages would not see it
  if (!particles) return out;
  constexpr int kInteriorMinimum = 3;
  sph::parallel_for(static_cast<std::uint32_t>(points.size()), threads, [&](std::uint32_t i) {
    if (stop.requested()) return;
    const Vec<3> centre = points[i] - origin;
    Vec<3>& n = out[i];
    double along = 0.0;
    int count = 0;
    particles->for_each_within(centre, 2.0 * radius, [&](std::uint32_t s, double) {
      if (is_boundary[particles->input_index(s)]) return;
      const Vec<3> d = particles->local_point(s) - centre;
      along += d[0] * n[0] + d[1] * n[1] + d[2] * n[2];
      ++count;
    });
    if (count < kInteriorMinimum)
      n = normals[i];
    else if (along > 0.0)
      n = -1.0 * n;
  });
  stop.throw_if_requested("surface");
  return out;
}

}  // namespace brink::surface
