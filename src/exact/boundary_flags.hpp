// exact_boundary() without its checks, for a caller that made them once for the frame (the registry,
// the shares): the positions checked by check_points() and the options validated.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "brink/exact.hpp"
#include "brink/points.hpp"

namespace brink::exact {

std::vector<std::uint8_t> boundary_flags(const ValidatedPoints& points, const ExactOptions& options);

// The same for a share of a bigger frame whose lower corner is `frame_lower` (see brink/share.hpp).
std::vector<std::uint8_t> boundary_flags(const ValidatedPoints& points, const ExactOptions& options,
                                         const std::array<double, 3>& frame_lower);

}  // namespace brink::exact
