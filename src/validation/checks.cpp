#include "validation/checks.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "brink/error.hpp"

namespace brink {

void Checks::positive(std::string_view name, double value) const {
  if (!std::isfinite(value) || value <= 0.0)
    throw InputError(fmt::format("{}: {} must be a finite number > 0 (got {})", stage, name, value));
}

void Checks::non_negative(std::string_view name, double value) const {
  if (!std::isfinite(value) || value < 0.0)
    throw InputError(fmt::format("{}: {} must be a finite number >= 0 (got {})", stage, name, value));
}

void Checks::above(std::string_view name, double value, double bound) const {
  if (!std::isfinite(value) || value <= bound)
    throw InputError(fmt::format("{}: {} must be a finite number > {} (got {})", stage, name, bound, value));
}

void Checks::fraction(std::string_view name, double value) const {
  if (!(value > 0.0 && value <= 1.0))
    throw InputError(fmt::format("{}: {} must be in (0, 1] (got {})", stage, name, value));
}

void Checks::below_one(std::string_view name, double value) const {
  if (!(value >= 0.0 && value < 1.0))
    throw InputError(fmt::format("{}: {} must be in [0, 1) (got {})", stage, name, value));
}

void Checks::at_most(std::string_view name, double value, std::string_view bound_name, double bound) const {
  if (value > bound)
    throw InputError(
        fmt::format("{}: {} must be <= {} (got {} > {})", stage, name, bound_name, value, bound));
}

void Checks::length(std::string_view name, double value) const {
  if (!(value >= kMinLength && value <= kMaxLength))
    throw InputError(
        fmt::format("{}: {} must be between {} and {} (got {})", stage, name, kMinLength, kMaxLength, value));
}

void Checks::threads(int threads) const {
  if (threads < 0 || threads > kMaxThreads)
    throw InputError(
        fmt::format("{}: threads must be 0 (all cores) to {} (got {})", stage, kMaxThreads, threads));
}

void Checks::kernel(int kernel, int kernel_count) const {
  if (kernel < 0 || kernel >= kernel_count)
    throw InputError(fmt::format("{}: unknown SPH kernel ({})", stage, kernel));
}

}  // namespace brink
