// estimate_rho: k-th nearest-neighbour distances on a sorted-cell grid, twice: a first pass on a few
// particles with a cell guessed from the bounding box, then the measured pass with cells of the
// distance found, so a far splash that inflates the box costs only the first pass.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "brink/error.hpp"
#include "brink/sampling.hpp"

namespace brink {

namespace {

constexpr std::size_t kMeasured = 20000;  // particles whose distances are measured
constexpr std::size_t kFirstPass = 1000;
constexpr double kFactor = 2.0;
// The most the median k-th neighbour distance may be over the median nearest one: 1 to 1.5 on lattices
// and SPH frames, 2 to 3 on random or anisotropic samplings; clusters of fewer than k + 1 particles
// far apart (droplets alone) give more (a frame of 4-particle drops 6 spacings apart: 6), and there
// the k-th neighbour is in another cluster.
constexpr double kMostClustered = 4.0;
constexpr std::int64_t kMaxCells = std::int64_t{1} << 20;  // per axis: 3 x 21 bits fit a key
// A particle with fewer than k others within this many cells counts as far (infinitely): a lone
// droplet must not cost a search through the whole box.
constexpr std::int64_t kMaxRing = 16;

class CellGrid {
 public:
  CellGrid(std::span<const double> c, int dim, double cell) : c_(c), dim_(dim) {
    const std::size_t n = c.size() / static_cast<std::size_t>(dim);
    for (int a = 0; a < dim; ++a) {
      lo_[a] = std::numeric_limits<double>::infinity();
      double hi = -lo_[a];
      for (std::size_t i = 0; i < n; ++i) {
        lo_[a] = std::min(lo_[a], c[i * dim + a]);
        hi = std::max(hi, c[i * dim + a]);
      }
      cell = std::max(cell, (hi - lo_[a]) / static_cast<double>(kMaxCells - 2));  // keys stay in range
    }
    cell_ = cell;
    entries_.resize(n);
    for (std::size_t i = 0; i < n; ++i) entries_[i] = {key(cell_of(i)), static_cast<std::uint32_t>(i)};
    std::sort(entries_.begin(), entries_.end());
  }

  // Distance from particle i to its k-th nearest other particle (infinity if there are fewer).
  double kth_distance(std::size_t i, std::size_t k, std::vector<double>& found) const {
    const std::array<std::int64_t, 3> home = cell_of(i);
    found.clear();
    for (std::int64_t ring = 0;; ++ring) {
      visit_ring(home, ring, [&](std::uint32_t j) {
        if (j == i) return;
        double d2 = 0;
        for (int a = 0; a < dim_; ++a) {
          const double d = c_[j * dim_ + a] - c_[i * dim_ + a];
          d2 += d * d;
        }
        found.push_back(d2);
      });
      // Every particle outside rings 0..ring is farther than ring * cell.
      if (found.size() >= k) {
        std::nth_element(found.begin(), found.begin() + static_cast<std::ptrdiff_t>(k - 1), found.end());
        const double kth = std::sqrt(found[k - 1]);
        if (kth <= static_cast<double>(ring) * cell_) return kth;
      }
      if (ring >= kMaxRing) return std::numeric_limits<double>::infinity();
    }
  }

 private:
  std::array<std::int64_t, 3> cell_of(std::size_t i) const {
    std::array<std::int64_t, 3> g{0, 0, 0};
    for (int a = 0; a < dim_; ++a) g[a] = static_cast<std::int64_t>((c_[i * dim_ + a] - lo_[a]) / cell_) + 1;
    return g;
  }
  static std::uint64_t key(const std::array<std::int64_t, 3>& g) {
    return (static_cast<std::uint64_t>(g[0]) << 42) | (static_cast<std::uint64_t>(g[1]) << 21) |
           static_cast<std::uint64_t>(g[2]);
  }
  template <class Visit>
  void visit_cell(const std::array<std::int64_t, 3>& g, Visit&& visit) const {
    for (int a = 0; a < 3; ++a)
      if (g[a] < 0 || g[a] >= kMaxCells) return;
    const std::uint64_t k = key(g);
    auto it = std::lower_bound(entries_.begin(), entries_.end(), Entry{k, 0});
    for (; it != entries_.end() && it->key == k; ++it) visit(it->index);
  }
  // The cells at Chebyshev distance `ring` from `home`.
  template <class Visit>
  void visit_ring(const std::array<std::int64_t, 3>& home, std::int64_t ring, Visit&& visit) const {
    const std::int64_t zr = dim_ == 3 ? ring : 0;
    for (std::int64_t dx = -ring; dx <= ring; ++dx)
      for (std::int64_t dy = -ring; dy <= ring; ++dy)
        for (std::int64_t dz = -zr; dz <= zr; ++dz) {
          const bool on_ring = std::max({std::abs(dx), std::abs(dy), std::abs(dz)}) == ring;
          if (on_ring) visit_cell({home[0] + dx, home[1] + dy, home[2] + dz}, visit);
        }
  }

  struct Entry {
    std::uint64_t key;
    std::uint32_t index;
    bool operator<(const Entry& o) const { return key != o.key ? key < o.key : index < o.index; }
  };
  std::span<const double> c_;
  int dim_;
  std::array<double, 3> lo_{0, 0, 0};
  double cell_ = 1;
  std::vector<Entry> entries_;
};

double median_kth_distance(const CellGrid& grid, std::size_t n, std::size_t k, std::size_t measured) {
  measured = std::min(measured, n);
  std::vector<double> distances, scratch;
  distances.reserve(measured);
  for (std::size_t s = 0; s < measured; ++s) {
    // Evenly spaced in input order, so that the result does not depend on anything but the data.
    const std::size_t i = s * n / measured;  // s < 20000, n < 2^32: no overflow
    distances.push_back(grid.kth_distance(i, k, scratch));
  }
  auto mid = distances.begin() + static_cast<std::ptrdiff_t>(distances.size() / 2);
  std::nth_element(distances.begin(), mid, distances.end());
  return *mid;
}

}  // namespace

double estimate_rho(std::span<const double> coordinates, int dim) {
  if (dim != 2 && dim != 3) throw InputError(fmt::format("estimate_rho: dim must be 2 or 3 (got {})", dim));
  const std::size_t n = coordinates.size() / static_cast<std::size_t>(dim);
  const std::size_t k = 2 * static_cast<std::size_t>(dim);
  if (n < k + 1)
    throw InputError(
        fmt::format("estimate_rho: {} particles; estimating rho needs at least {} (give `rho`)", n, k + 1));
  if (n > std::numeric_limits<std::uint32_t>::max())
    throw InputError("estimate_rho: more than 2^32 - 1 particles");
  for (std::size_t i = 0; i < coordinates.size(); ++i)
    if (!std::isfinite(coordinates[i]))
      throw InputError(fmt::format("estimate_rho: particle {} has a non-finite coordinate", i / dim));

  // First pass: a cell of the mean spacing the bounding box suggests.
  double volume = 1, extent = 0;
  for (int a = 0; a < dim; ++a) {
    double lo = coordinates[a], hi = coordinates[a];
    for (std::size_t i = 0; i < n; ++i) {
      lo = std::min(lo, coordinates[i * dim + a]);
      hi = std::max(hi, coordinates[i * dim + a]);
    }
    volume *= hi - lo;
    extent = std::max(extent, hi - lo);
  }
  double cell = volume > 0 ? std::pow(volume / static_cast<double>(n), 1.0 / dim)
                           : extent / std::pow(static_cast<double>(n), 1.0 / dim);
  if (!(cell > 0)) throw InputError("estimate_rho: every particle is at the same place");
  for (int attempt = 0; attempt < 4; ++attempt, cell *= kMaxRing) {
    const double rough = median_kth_distance(CellGrid(coordinates, dim, cell), n, k, kFirstPass);
    if (std::isfinite(rough)) {
      if (rough > 0) cell = rough;
      break;
    }
  }
  const CellGrid grid(coordinates, dim, cell);
  const double median = median_kth_distance(grid, n, k, kMeasured);
  if (!(median > 0))
    throw InputError(
        "estimate_rho: the median distance to the nearest particles is 0 (duplicates?); give `rho`");
  if (!std::isfinite(2 * median))
    throw InputError(
        "estimate_rho: most particles have no near neighbours (or their distances overflow): the sampling is "
        "too sparse or uneven to estimate rho; give `rho`");
  if (const double nearest = median_kth_distance(grid, n, 1, kMeasured);
      nearest > 0 && median > kMostClustered * nearest)
    throw InputError(
        fmt::format("estimate_rho: the particles are clustered: the median distance to the {}th nearest "
                    "particle ({:.6g}) is {:.1f} times that to the nearest ({:.6g}), so clusters of fewer "
                    "than {} particles lie apart (droplets?) and no one rho fits both; give `rho`",
                    k, median, median / nearest, nearest, k + 1));
  return kFactor * median;
}

}  // namespace brink
