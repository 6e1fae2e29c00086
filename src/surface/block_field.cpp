#include "surface/block_field.hpp"

namespace brink::surface {

BlockField::BlockField(const Vec<3>& origin, double spacing, std::vector<CellCoord<3>> blocks, double outside)
    : origin_(origin), spacing_(spacing), blocks_(std::move(blocks)), outside_(outside) {
  table_.build(blocks_);
  // In steps, between which Ctrl-C from Python is asked: gigabytes on a fine grid.
  InterruptCheck stop;
  const std::size_t total = blocks_.size() * per_block, step = std::size_t{1} << 22;
  values_.reserve(total);
  while (values_.size() < total && !stop.requested())
    values_.insert(values_.end(), std::min(step, total - values_.size()), outside);
  stop.throw_if_requested("surface");
}

}  // namespace brink::surface
