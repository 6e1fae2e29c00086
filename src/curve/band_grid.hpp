// The grid nodes near the boundary particles, where the implicit function is evaluated: square tiles
// of nodes, stored only where some particle's band reaches, so memory follows the curve's length and
// not the data's extent (a far droplet costs nothing).
#pragma once

#include <cmath>
#include <compare>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "spatial/vec.hpp"
#include "validation/interrupt.hpp"

namespace brink::curve {

inline constexpr int kTile = 16;  // nodes per tile side

struct TileKey {
  std::int64_t i, j;
  auto operator<=>(const TileKey&) const = default;
};

class BandGrid {
 public:
  // Node (i, j) lies at (i, j) * cell in the points' frame; the tiles cover every node within `radius`
  // of a point (points with coordinates >= 0 keep the indices non-negative).
  BandGrid(std::span<const Vec<2>> points, double radius, double cell);

  double cell() const { return cell_; }
  std::size_t tile_count() const { return keys_.size(); }
  const TileKey& tile(std::size_t t) const { return keys_[t]; }
  // Index of the tile, or -1.
  std::int64_t find_tile(const TileKey& key) const;

  Vec<2> position(std::int64_t i, std::int64_t j) const {
    return {static_cast<double>(i) * cell_, static_cast<double>(j) * cell_};
  }
  // Value at node (a, b) of tile t (0 <= a, b < kTile); NaN where not evaluated.
  double value(std::size_t t, int a, int b) const { return values_[t * kTile * kTile + b * kTile + a]; }
  // Value at global node (i, j); NaN outside the tiles.
  double value_at(std::int64_t i, std::int64_t j) const;

  // values(node) = f(position) for every node of every tile; f returns NaN outside the band. The
  // tiles are shared among `threads` threads; each node is computed alone, so the values do not
  // depend on their number.
  //
  // With `lipschitz` > 0, f is taken to change by at most that much per unit length (a distance-like
  // field: 1), and is first computed on every other node. A block of 2 x 2 cells whose corners share a
  // sign and all lie farther from zero than lipschitz x its diagonal cannot hold the zero level set:
  // its nodes get the corners' sign and smallest magnitude instead of their own values. Every node on
  // an edge that the level set crosses keeps its computed value.
  template <class F>
  void evaluate(F&& f, int threads, double lipschitz = 0.0) {
    evaluate_tiles([&](const Vec<2>&, const Vec<2>&) { return [&](const Vec<2>& x) { return f(x); }; },
                   threads, lipschitz);
  }
  // The same with make(lo, hi) giving each tile its own f, for the nodes in the box [lo, hi] (the
  // fields gather the points near the tile once, see local_points.hpp).
  template <class Make>
  void evaluate_tiles(Make&& make, int threads, double lipschitz = 0.0);

 private:
  double cell_;
  std::vector<TileKey> keys_;  // sorted
  std::vector<double> values_;
};

template <class Make>
void BandGrid::evaluate_tiles(Make&& make, int threads, double lipschitz) {
  constexpr int kStep = 2, kCoarse = kTile / kStep + 1;
  const auto tiles = static_cast<std::int64_t>(keys_.size());
  const double reach = lipschitz * kStep * cell_ * std::sqrt(2.0);
  InterruptCheck stop;  // Ctrl-C from Python: the rest of the tiles are skipped
#pragma omp parallel for num_threads(threads) schedule(dynamic, 4)
  for (std::int64_t t = 0; t < tiles; ++t) {
    if (stop.requested()) continue;
    const std::int64_t i0 = keys_[t].i * kTile, j0 = keys_[t].j * kTile;
    double* v = &values_[t * kTile * kTile];
    const auto f = make(position(i0, j0), position(i0 + kTile, j0 + kTile));
    auto at = [&](int a, int b) { return f(position(i0 + a, j0 + b)); };
    if (!(lipschitz > 0.0)) {
      for (int b = 0; b < kTile; ++b)
        for (int a = 0; a < kTile; ++a) v[b * kTile + a] = at(a, b);
      continue;
    }
    double coarse[kCoarse][kCoarse];  // [b][a], the last row and column on the next tiles' first nodes
    for (int b = 0; b < kCoarse; ++b)
      for (int a = 0; a < kCoarse; ++a) coarse[b][a] = at(a * kStep, b * kStep);
    for (int cb = 0; cb + 1 < kCoarse; ++cb)
      for (int ca = 0; ca + 1 < kCoarse; ++ca) {
        const double c[4] = {coarse[cb][ca], coarse[cb][ca + 1], coarse[cb + 1][ca], coarse[cb + 1][ca + 1]};
        double least = INFINITY;
        bool negative = c[0] < 0.0, far = true;
        for (double x : c) {
          far = far && std::isfinite(x) && (x < 0.0) == negative && std::abs(x) > reach;
          least = std::min(least, std::abs(x));
        }
        for (int b = cb * kStep; b < (cb + 1) * kStep; ++b)
          for (int a = ca * kStep; a < (ca + 1) * kStep; ++a) {
            double& node = v[b * kTile + a];
            if (a % kStep == 0 && b % kStep == 0)
              node = coarse[b / kStep][a / kStep];
            else
              node = far ? (negative ? -least : least) : at(a, b);
          }
      }
  }
  stop.throw_if_requested("curves");
}

}  // namespace brink::curve
