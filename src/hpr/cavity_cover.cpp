#include "hpr/cavity_cover.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

#include "validation/interrupt.hpp"

namespace brink {

namespace {

constexpr int kNodes = CavityCover<3>::nodes_per_edge;
constexpr int kHalf = kNodes / 2;  // nodes per half cell and axis
constexpr int kMostLookedAt = 64;  // nodes per half cell looked at in the block
// The median candidate cell may leave at most 1 in this many of its nodes to its neighbours or the block.
constexpr int kMostLeftPerCell = 64;
// The particles' mean spacing (cell edge / (particles per candidate cell)^(1/D)) above which the
// nodes are not marked: the 113K bunny's is 0.85 rho (13 a cell), and its own halves cover 79 % of
// its nodes.
constexpr double kWidestSpacing = 0.8;  // rho

// The bits of the rows [lo0, hi0] x [lo1, hi1] of one layer.
std::uint64_t layer_mask(int lo0, int hi0, int lo1, int hi1) {
  const std::uint64_t row = ((std::uint64_t{1} << (hi0 + 1)) - 1) & ~((std::uint64_t{1} << lo0) - 1);
  std::uint64_t mask = 0;
  for (int y = lo1; y <= hi1; ++y) mask |= row << (kNodes * y);
  return mask;
}

}  // namespace

template <int D>
CavityCover<D>::CavityCover(const SparseGrid<D>& grid, const HalfCells<D>& halves,
                            std::span<const std::int32_t> neighbours, std::span<const CellCoord<D>> offsets,
                            const std::vector<std::uint8_t>& candidate, double rho, double clearance,
                            int threads)
    : grid_(grid), neighbours_(neighbours), offsets_(offsets) {
  const double edge = grid.cell_size();
  spacing_ = edge / kNodes;
  // A viewpoint lies rho from its particle up to rounding (the 1e-6); the 1e-3 rho keeps the proof
  // clear of rounding in the distances, which is far smaller.
  const double half_diagonal = 0.5 * spacing_ * std::sqrt(static_cast<double>(D));
  reach_ = clearance * rho - half_diagonal - 1e-3 * rho;
  const double out = rho * (1.0 + 1e-6);
  // The nodes whose boxes the viewpoints of a half cell's particles can lie in, from its lower
  // corner's node on each axis.
  below_ = static_cast<int>(std::floor(-out / spacing_));
  above_ = static_cast<int>(std::floor((0.5 * edge + out) / spacing_));
  usable_ = reach_ > 0.0 && below_ >= -kNodes && kHalf + above_ < 2 * kNodes;
  if (!usable_) return;

  const std::int64_t cell_count = static_cast<std::int64_t>(grid.cell_count());
  const std::size_t per_cell = offsets.size();
  // Too few particles per cell for the nodes to be covered, measured without marking them.
  std::size_t candidates = 0, particles = 0;
  for (std::int64_t c = 0; c < cell_count; ++c)
    if (candidate[c]) ++candidates, particles += grid.cell_end(c) - grid.cell_begin(c);
  if (static_cast<double>(particles) <
      std::pow(edge / (kWidestSpacing * rho), D) * static_cast<double>(candidates)) {
    usable_ = false;
    return;
  }
  bits_.resize(grid.cell_count());
  InterruptCheck stop;
  const auto mark = [&](const std::vector<std::uint8_t>& cells) {
#pragma omp parallel for num_threads(threads) schedule(dynamic, 64)
    for (std::int64_t c = 0; c < cell_count; ++c)
      if (cells[c] && !stop.requested()) bits_[c] = covered_by_own_half(halves, c);
    stop.throw_if_requested("hpr");
  };
  mark(candidate);
  // Where the particles are too sparse for the nodes, the proofs fail and cost more than they save:
  // the median cell's own halves leave 32 of its 512 nodes on PySPH's dam break at rho auto (18
  // particles a cell, no cell proven), 16 on a jittered lattice at rho = 1.5 spacings (27, none), 4 at
  // 1.6 (33: 80 % proven), 1 on the 1.9M Enright frame (64: 70 %). A median, not a mean: cells by a
  // cavity or the surface leave many.
  std::vector<std::uint16_t> left;
  for (std::int64_t c = 0; c < cell_count; ++c)
    if (candidate[c]) {
      int covered = 0;
      for (const std::uint64_t w : bits_[c]) covered += std::popcount(w);
      left.push_back(static_cast<std::uint16_t>(kLayers * 64 - covered));
    }
  if (left.empty()) return;
  std::nth_element(left.begin(), left.begin() + static_cast<std::ptrdiff_t>(left.size() / 2), left.end());
  usable_ = left[left.size() / 2] <= kLayers * 64 / kMostLeftPerCell;
  if (!usable_) return;
  // The candidates' neighbours at the surface, whose nodes are covered only in part.
  std::vector<std::uint8_t> rest(grid.cell_count(), 0);
  for (std::int64_t c = 0; c < cell_count; ++c)
    if (candidate[c])
      for (std::size_t o = 0; o < per_cell; ++o) {
        const std::int32_t n = neighbours[c * per_cell + o];
        rest[n] = !candidate[n];
      }
  mark(rest);
}

template <int D>
typename CavityCover<D>::NodeBits CavityCover<D>::covered_by_own_half(const HalfCells<D>& halves,
                                                                      std::int64_t c) const {
  const Vec<D> lower = lower_corner(c);
  const double reach2 = reach_ * reach_;
  NodeBits bits{};
  for (std::size_t h = 0; h < HalfCells<D>::per_cell; ++h) {
    std::array<int, 3> first{0, 0, 0};  // the half's first node
    for (int k = 0; k < D; ++k) first[k] = kHalf * static_cast<int>((h >> k) & 1);
    for (std::uint32_t j = halves.begin(c, h); j < halves.end(c, h); ++j) {
      // Squared offsets to the half's nodes, per axis; a node is covered where their sum is in reach.
      double d2[3][kHalf] = {};
      for (int k = 0; k < D; ++k)
        for (int i = 0; i < kHalf; ++i) {
          const double d = lower[k] + (first[k] + i + 0.5) * spacing_ - halves.axis(k)[j];
          d2[k][i] = d * d;
        }
      for (int z = 0; z < (D == 3 ? kHalf : 1); ++z) {
        std::uint64_t layer = 0;
        for (int y = 0; y < kHalf; ++y)
          for (int x = 0; x < kHalf; ++x)
            layer |= std::uint64_t{d2[0][x] + d2[1][y] + d2[2][z] <= reach2}
                     << (first[0] + x + kNodes * (first[1] + y));
        bits[D == 3 ? first[2] + z : 0] |= layer;
      }
    }
  }
  return bits;
}

template <int D>
Vec<D> CavityCover<D>::lower_corner(std::int64_t c) const {
  Vec<D> lower;
  for (int k = 0; k < D; ++k)
    lower[k] = static_cast<double>(grid_.cell(static_cast<std::size_t>(c))[k]) * grid_.cell_size();
  return lower;
}

template <int D>
unsigned CavityCover<D>::free_halves(std::int64_t c, const BinnedBlock<D>& block) const {
  if (!usable_) return 0;
  const std::size_t per_cell = offsets_.size(), around = per_cell + 1;  // the last: c itself
  const auto cell_at = [&](std::size_t o) { return o == per_cell ? c : neighbours_[c * per_cell + o]; };
  const auto offset_at = [&](std::size_t o) { return o == per_cell ? CellCoord<D>{} : offsets_[o]; };
  // What this call knows of the nodes of c and its neighbours: covered (the halves' marks, and the
  // block's answers), and found not covered.
  std::array<NodeBits, 27> covered, bare{};
  for (std::size_t o = 0; o < around; ++o) covered[o] = bits_[cell_at(o)];
  unsigned free = 0;
  for (unsigned h = 0; h < HalfCells<D>::per_cell; ++h) {
    // The nodes whose boxes the viewpoints of the half's particles can lie in, counted from c's
    // lower corner (from -kNodes: the lower neighbours, to 2 kNodes - 1: the upper ones), and per
    // neighbour the part in it.
    std::array<std::array<int, 2>, 27> layers;
    std::array<std::uint64_t, 27> mask{};
    int unknown = 0;
    bool failed = false;
    for (std::size_t o = 0; o < around && !failed; ++o) {
      const CellCoord<D> at = offset_at(o);
      std::array<std::array<int, 2>, 3> part{{{0, 0}, {0, 0}, {0, 0}}};
      bool empty = false;
      for (int k = 0; k < D; ++k) {
        const int shift = kNodes * static_cast<int>(at[k]), half = kHalf * static_cast<int>((h >> k) & 1);
        part[k] = {std::max(half + below_, shift) - shift,
                   std::min(half + above_, shift + kNodes - 1) - shift};
        empty = empty || part[k][0] > part[k][1];
      }
      if (empty) continue;
      layers[o] = part[2];
      mask[o] = layer_mask(part[0][0], part[0][1], part[1][0], part[1][1]);
      for (int z = part[2][0]; z <= part[2][1]; ++z) {
        failed = failed || (bare[o][z] & mask[o]) != 0;
        unknown += std::popcount(mask[o] & ~covered[o][z]);
      }
    }
    // Where the halves left many nodes (sparse particles, or the surface), the search for each would
    // cost more than the half's own test: no proof is tried.
    if (failed || unknown > kMostLookedAt) continue;
    for (std::size_t o = 0; o < around && !failed; ++o) {
      if (mask[o] == 0) continue;
      const Vec<D> lower = lower_corner(cell_at(o));
      for (int z = layers[o][0]; z <= layers[o][1] && !failed; ++z)
        for (std::uint64_t w = mask[o] & ~covered[o][z]; w != 0 && !failed; w &= w - 1) {
          const int bit = std::countr_zero(w);
          const int index[3] = {bit % kNodes, bit / kNodes, z};
          Vec<D> node;
          for (int k = 0; k < D; ++k) node[k] = lower[k] + (index[k] + 0.5) * spacing_;
          const std::uint64_t one = std::uint64_t{1} << bit;
          if (block.any_closer_than(node, reach_))
            covered[o][z] |= one;
          else
            bare[o][z] |= one, failed = true;
        }
    }
    if (!failed) free |= 1u << h;
  }
  return free;
}

template class CavityCover<2>;
template class CavityCover<3>;

}  // namespace brink
