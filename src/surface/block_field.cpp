#include "surface/block_field.hpp"

namespace brink::surface {

BlockField::BlockField(const Vec<3>& origin, double spacing, std::vector<CellCoord<3>> blocks, double outside)
    : origin_(origin), spacing_(spacing), blocks_(std::move(blocks)), outside_(outside) {
  table_.build(blocks_);
  values_.assign(blocks_.size() * per_block, outside);
}

}  // namespace brink::surface
