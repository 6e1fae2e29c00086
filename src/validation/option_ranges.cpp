#include "validation/option_ranges.hpp"

#include "validation/checks.hpp"

namespace brink {
namespace {

constexpr int kKernelCount = 3;  // SphKernel's enumerators

// The rest density the kernel methods take from the data, or the one given.
void reference(const Checks& c, double percentile, double density) {
  c.fraction("reference_percentile", percentile);
  c.non_negative("reference_density", density);
}

}  // namespace

void validate(const DetectOptions& o) {
  const Checks c{"hpr"};
  c.positive("rho", o.rho);
  c.above("gamma", o.gamma, 1.0);
  if (o.flip == FlipKind::spherical) c.above("spherical_radius", o.spherical_radius, 1.0);
  c.positive("visibility_radius", o.visibility_radius);
  c.fraction("cavity_clearance", o.cavity_clearance);
  c.threads(o.threads);
}

void validate(const ExactOptions& o) {
  const Checks c{"exact"};
  c.positive("rho", o.rho);
  c.below_one("tie_tolerance", o.tie_tolerance);
  c.threads(o.threads);
}

void validate(const MullerOptions& o) {
  const Checks c{"muller"};
  c.positive("h", o.h);
  c.non_negative("gradient_threshold", o.gradient_threshold);
  c.kernel(static_cast<int>(o.kernel), kKernelCount);
  c.threads(o.threads);
}

void validate(const HeOptions& o) {
  const Checks c{"he"};
  c.positive("h", o.h);
  c.non_negative("offset_threshold", o.offset_threshold);
  c.non_negative("density_threshold", o.density_threshold);
  reference(c, o.reference_percentile, o.reference_density);
  c.kernel(static_cast<int>(o.kernel), kKernelCount);
  c.threads(o.threads);
}

void validate(const OrthmannOptions& o) {
  const Checks c{"orthmann"};
  c.positive("h", o.h);
  c.non_negative("area_threshold", o.area_threshold);
  reference(c, o.reference_percentile, o.reference_density);
  c.kernel(static_cast<int>(o.kernel), kKernelCount);
  c.threads(o.threads);
}

void validate(const MarroneOptions& o) {
  const Checks c{"marrone"};
  c.positive("h", o.h);
  c.non_negative("lambda_surface", o.lambda_surface);
  c.non_negative("lambda_interior", o.lambda_interior);
  c.at_most("lambda_surface", o.lambda_surface, "lambda_interior", o.lambda_interior);
  reference(c, o.reference_percentile, o.reference_density);
  c.kernel(static_cast<int>(o.kernel), kKernelCount);
  c.threads(o.threads);
}

}  // namespace brink
