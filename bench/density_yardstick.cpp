#include "density_yardstick.hpp"

#include <cmath>

#include "spatial/grid.hpp"
#include "spatial/point_copy.hpp"

namespace brink::bench {
namespace {

// Monaghan's cubic spline, support 2h, normalised in d dimensions.
inline double cubic_spline(double r, double h, double norm) {
  const double q = r / h;
  if (q >= 2.0) return 0.0;
  if (q >= 1.0) return norm * 0.25 * (2.0 - q) * (2.0 - q) * (2.0 - q);
  return norm * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
}

template <int D>
std::vector<double> density(std::span<const double> coordinates, double h, int threads) {
  const std::size_t n = coordinates.size() / D;
  std::vector<Vec<D>> points;
  const Vec<D> lo = copy_points<D>(coordinates, threads, points);
  SparseGrid<D> grid;
  grid.build(points, lo, 2.0 * h, threads);
  const double norm = D == 2 ? 10.0 / (7.0 * M_PI * h * h) : 1.0 / (M_PI * h * h * h);
  const double support2 = 4.0 * h * h;
  std::vector<double> sorted(n, 0.0), out(n);
  const std::int64_t cells = static_cast<std::int64_t>(grid.cell_count());
#pragma omp parallel num_threads(threads)
  {
    std::vector<std::int32_t> around;
#pragma omp for schedule(dynamic, 64)
    for (std::int64_t c = 0; c < cells; ++c) {
      around.clear();
      const auto& cell = grid.cell(static_cast<std::size_t>(c));
      CellCoord<D> o;
      o.fill(-1);
      while (true) {
        CellCoord<D> nb;
        for (int k = 0; k < D; ++k) nb[k] = cell[k] + o[k];
        const std::int32_t id = grid.find(nb);
        if (id >= 0) around.push_back(id);
        int k = 0;
        while (k < D && o[k] == 1) o[k++] = -1;
        if (k == D) break;
        ++o[k];
      }
      for (std::uint32_t s = grid.cell_begin(c); s < grid.cell_end(c); ++s) {
        const Vec<D>& x = grid.local_point(s);
        double sum = 0.0;
        for (const std::int32_t id : around)
          for (std::uint32_t t = grid.cell_begin(id); t < grid.cell_end(id); ++t) {
            const double d2 = squared_distance<D>(x, grid.local_point(t));
            if (d2 < support2) sum += cubic_spline(std::sqrt(d2), h, norm);
          }
        sorted[s] = sum;
      }
    }
  }
  for (std::uint32_t s = 0; s < n; ++s) out[grid.input_index(s)] = sorted[s];
  return out;
}

}  // namespace

std::vector<double> sph_density(std::span<const double> coordinates, int dim, double h, int threads) {
  return dim == 2 ? density<2>(coordinates, h, threads) : density<3>(coordinates, h, threads);
}

}  // namespace brink::bench
