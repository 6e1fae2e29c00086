#include "band/block_grid.hpp"

#include "spatial/huge_pages.hpp"

namespace brink::band {
namespace {

std::int64_t floor_div(std::int64_t a, std::int64_t b) {
  return a >= 0 ? a / b : -((-a + b - 1) / b);
}

}  // namespace

template <int D, int Edge>
BlockGrid<D, Edge>::BlockGrid(const Vec<D>& origin, double spacing, std::vector<CellCoord<D>> blocks,
                              double outside)
    : origin_(origin), spacing_(spacing), blocks_(std::move(blocks)), outside_(outside) {
  table_.build(blocks_);
  // In steps, between which Ctrl-C from Python is asked: gigabytes on a fine grid.
  InterruptCheck stop;
  const std::size_t total = blocks_.size() * per_block, step = std::size_t{1} << 22;
  values_.reserve(total);
  advise_huge_pages(values_.data(), total * sizeof(double));
  while (values_.size() < total && !stop.requested())
    values_.insert(values_.end(), std::min(step, total - values_.size()), outside);
  stop.throw_if_requested(kStage);
}

template <int D, int Edge>
BlockGrid<D, Edge>::BlockGrid(const Vec<D>& origin, double spacing, std::vector<CellCoord<D>> blocks,
                              double outside, Unfilled)
    : origin_(origin), spacing_(spacing), blocks_(std::move(blocks)), outside_(outside) {
  table_.build(blocks_);
  const std::size_t total = blocks_.size() * per_block;
  values_.reserve(total);
  advise_huge_pages(values_.data(), total * sizeof(double));
  values_.resize(total);  // unwritten: no page is touched here
}

template <int D, int Edge>
double BlockGrid<D, Edge>::value_at(const CellCoord<D>& v) const {
  CellCoord<D> block;
  for (int k = 0; k < D; ++k) block[k] = floor_div(v[k], Edge);
  const std::int32_t b = find(block);
  if (b < 0) return outside_;
  int i = 0;
  for (int k = D - 1; k >= 0; --k) i = i * Edge + static_cast<int>(v[k] - Edge * block[k]);
  return values(static_cast<std::size_t>(b))[i];
}

// The two grids of the stacks: 2D tiles of 16 x 16 vertices, 3D blocks of 8 x 8 x 8.
template class BlockGrid<2, 16>;
template class BlockGrid<3, 8>;

}  // namespace brink::band
