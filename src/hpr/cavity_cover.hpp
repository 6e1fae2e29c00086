// Half cells whose particles cannot have a cavity viewpoint (Eq. 3), found without their neighbour
// means. A viewpoint lies rho from its particle and needs an empty ball of radius clearance * rho
// round it. Nodes on a lattice of an eighth of the cell edge stand for every point of space: a point
// is within half a lattice diagonal of the node at the centre of its lattice box, so where a particle
// lies within (clearance * rho - that) of every node whose box a half cell's viewpoints could lie in,
// every such ball holds a particle and the cavity test would find none there. On the 1.9M Enright
// frame the means took half of detection's time for 7 viewpoints.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "spatial/binned_block.hpp"
#include "spatial/grid.hpp"

namespace brink {

template <int D>
class CavityCover {
 public:
  static constexpr int nodes_per_edge = 8;
  // One bit per node of a cell, axis 0 fastest: a word per 8 x 8 layer.
  static constexpr int kLayers = D == 3 ? nodes_per_edge : 1;
  using NodeBits = std::array<std::uint64_t, kLayers>;

  // Marks the nodes of every cell with `candidate[c]` (its neighbours all full: the cells the cavity
  // test reads) and of their neighbours that a particle of their own half cell covers; `neighbours`
  // as neighbour_table() gives it for `offsets`.
  CavityCover(const SparseGrid<D>& grid, const HalfCells<D>& halves, std::span<const std::int32_t> neighbours,
              std::span<const CellCoord<D>> offsets, const std::vector<std::uint8_t>& candidate, double rho,
              double clearance, int threads);

  // The half cells (bit h: HalfCells' half h) of the candidate cell `c` none of whose particles can
  // have a cavity viewpoint; `block` is c's. The nodes their own halves did not cover are looked up
  // in the block, up to the first that no particle covers.
  unsigned free_halves(std::int64_t c, const BinnedBlock<D>& block) const;

 private:
  // The nodes of cell c that a particle of the same half cell covers.
  NodeBits covered_by_own_half(const HalfCells<D>& halves, std::int64_t c) const;
  Vec<D> lower_corner(std::int64_t c) const;

  const SparseGrid<D>& grid_;
  std::span<const std::int32_t> neighbours_;
  std::span<const CellCoord<D>> offsets_;
  double spacing_ = 0.0, reach_ = 0.0;
  int below_ = 0, above_ = 0;  // the nodes a half cell's viewpoints reach, from its first node
  bool usable_ = false;
  std::vector<NodeBits> bits_;  // per cell (the candidates and their neighbours)
};

extern template class CavityCover<2>;
extern template class CavityCover<3>;

}  // namespace brink
