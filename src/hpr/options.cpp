#include "brink/options.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>

#include "brink/error.hpp"

namespace brink {

void validate(const DetectOptions& o) {
  if (!std::isfinite(o.rho) || o.rho <= 0.0)
    throw InputError(fmt::format("rho must be a finite number > 0 (got {})", o.rho));
  if (!std::isfinite(o.gamma) || o.gamma <= 1.0)
    throw InputError(fmt::format("gamma must be a finite number > 1 (got {})", o.gamma));
  if (o.flip == FlipKind::spherical && (!std::isfinite(o.spherical_radius) || o.spherical_radius <= 1.0))
    throw InputError(
        fmt::format("the spherical flip radius must be finite and > 1 (got {})", o.spherical_radius));
  if (!std::isfinite(o.visibility_radius) || o.visibility_radius <= 0.0)
    throw InputError(fmt::format("visibility_radius must be finite and > 0 (got {})", o.visibility_radius));
  if (!(o.cavity_clearance > 0.0 && o.cavity_clearance <= 1.0))
    throw InputError(fmt::format("cavity_clearance must be in (0, 1] (got {})", o.cavity_clearance));
  if (o.threads < 0) throw InputError(fmt::format("threads must be >= 0 (got {})", o.threads));
}

}  // namespace brink
