// check_points(): the one check of a frame's positions (brink/points.hpp), counted for the tests.
#include "brink/points.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "brink/error.hpp"
#include "validation/check_count.hpp"

namespace brink {

ValidatedPoints check_points(std::span<const double> coordinates, int dim, std::string_view stage) {
  count_position_check();
  if (dim != 2 && dim != 3)
    throw InputError(fmt::format("{}: dimension must be 2 or 3 (got {})", stage, dim));
  const std::size_t d = static_cast<std::size_t>(dim);
  if (coordinates.size() % d != 0)
    throw InputError(fmt::format("{}: {} coordinates are not a whole number of {}D points", stage,
                                 coordinates.size(), dim));
  const std::size_t count = coordinates.size() / d;
  if (count > std::numeric_limits<std::uint32_t>::max() - 1)
    throw InputError(fmt::format("{}: {} particles exceed the supported 2^32 - 2", stage, count));
  ValidatedPoints points;
  points.coordinates_ = coordinates;
  points.dim_ = dim;
  points.count_ = count;
  if (count == 0) return points;
  // The lower corner in the same pass: from the first particle, then each one in input order.
  const auto scan = [&]<std::size_t D>() {
    for (std::size_t k = 0; k < D; ++k) points.lower_[k] = coordinates[k];
    for (std::size_t i = 0; i < count; ++i)
      for (std::size_t k = 0; k < D; ++k) {
        const double x = coordinates[i * D + k];
        if (!std::isfinite(x))
          throw InputError(fmt::format("{}: particle {} has a non-finite coordinate ({})", stage, i, x));
        points.lower_[k] = std::min(points.lower_[k], x);
      }
  };
  if (dim == 2)
    scan.template operator()<2>();
  else
    scan.template operator()<3>();
  return points;
}

}  // namespace brink
