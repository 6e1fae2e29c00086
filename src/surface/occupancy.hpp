// Which points lie near a few marked ones, in one lookup each: a dense grid of cubes over the marked
// points' box, each flagged when a marked point lies within two cubes of it.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace brink::surface {

// near() is true for every point within `reach` of a marked point (`points`: x y z each; `marked`:
// indices into them, at least one), and for some a little farther.
class Occupancy {
 public:
  Occupancy(std::span<const double> points, const std::vector<std::uint32_t>& marked, double reach) {
    std::array<double, 3> lo = {points[3 * marked[0]], points[3 * marked[0] + 1], points[3 * marked[0] + 2]},
                          hi = lo;
    for (const std::uint32_t v : marked)
      for (int k = 0; k < 3; ++k)
        lo[k] = std::min(lo[k], points[3 * v + k]), hi[k] = std::max(hi[k], points[3 * v + k]);
    // Cubes of half the reach, two on each side flagged: a tighter cover than one of the reach. No
    // more than a million cubes or 16 per marked point: on a large frame the cubes grow instead.
    double side = 0.5 * reach;
    for (;; side *= 2.0) {
      std::size_t cubes = 1;
      for (int k = 0; k < 3; ++k) cubes *= static_cast<std::size_t>((hi[k] - lo[k]) / side) + 5;
      if (cubes <= std::max<std::size_t>(16 * marked.size(), 1 << 20)) break;
    }
    for (int k = 0; k < 3; ++k)
      lo_[k] = lo[k] - 2.0 * side, n_[k] = static_cast<std::int64_t>((hi[k] - lo[k]) / side) + 5;
    inverse_ = 1.0 / side;
    flags_.assign(static_cast<std::size_t>(n_[0] * n_[1] * n_[2]), 0);
    for (const std::uint32_t v : marked) {
      std::int64_t c[3];
      for (int k = 0; k < 3; ++k) c[k] = cube(points[3 * v + k], k);
      for (std::int64_t z = c[2] - 2; z <= c[2] + 2; ++z)
        for (std::int64_t y = c[1] - 2; y <= c[1] + 2; ++y)
          for (std::int64_t x = c[0] - 2; x <= c[0] + 2; ++x) flags_[index(x, y, z)] = 1;
    }
  }
  bool near(const double* p) const {
    std::int64_t c[3];
    for (int k = 0; k < 3; ++k) {
      const double t = (p[k] - lo_[k]) * inverse_;
      if (!(t >= 0.0 && t < static_cast<double>(n_[k]))) return false;
      c[k] = static_cast<std::int64_t>(t);
    }
    return flags_[index(c[0], c[1], c[2])] != 0;
  }

 private:
  // A marked point's cube lies at least two from the box's faces: its neighbours are in the box.
  std::int64_t cube(double x, int k) const {
    return std::clamp<std::int64_t>(static_cast<std::int64_t>((x - lo_[k]) * inverse_), 2, n_[k] - 3);
  }
  std::size_t index(std::int64_t x, std::int64_t y, std::int64_t z) const {
    return static_cast<std::size_t>((z * n_[1] + y) * n_[0] + x);
  }
  std::array<double, 3> lo_{};
  std::int64_t n_[3] = {0, 0, 0};
  double inverse_ = 0.0;
  std::vector<std::uint8_t> flags_;
};

}  // namespace brink::surface
