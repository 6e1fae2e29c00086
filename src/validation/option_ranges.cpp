#include "validation/option_ranges.hpp"

#include "validation/check_count.hpp"
#include "validation/checks.hpp"

namespace brink {
namespace {

constexpr int kKernelCount = 3;  // SphKernel's enumerators

// The flip's exponent and the spherical flip's radius: |q|^-gamma and 2R/|q| must stay finite for
// the neighbours' scaled offsets |q| (which are >= 1/8 or so for any sane sampling); past these the
// flipped points overflow to infinity and the hull's exact predicates cannot take them.
constexpr double kMaxGamma = 100.0;
constexpr double kMaxSphericalRadius = 1e6;

struct Threshold {
  const char* name;
  double value;
};

// What every kernel method checks: its smoothing length, its thresholds (finite, >= 0), kernel and
// thread count, and, for the methods that use one, the rest density taken from the data or given.
template <class Options>
void kernel_method(const Checks& c, const Options& o, std::initializer_list<Threshold> thresholds) {
  c.length("h", o.h);
  for (const Threshold& t : thresholds) c.non_negative(t.name, t.value);
  c.kernel(static_cast<int>(o.kernel), kKernelCount);
  c.threads(o.threads);
  if constexpr (requires { o.reference_density; }) {
    c.fraction("reference_percentile", o.reference_percentile);
    c.non_negative("reference_density", o.reference_density);
  }
}

}  // namespace

void validate(const DetectOptions& o) {
  count_option_check();
  const Checks c{"hpr"};
  c.length("rho", o.rho);
  c.above("gamma", o.gamma, 1.0);
  c.at_most("gamma", o.gamma, "its maximum", kMaxGamma);
  if (o.flip == FlipKind::spherical) {
    c.above("spherical_radius", o.spherical_radius, 1.0);
    c.at_most("spherical_radius", o.spherical_radius, "its maximum", kMaxSphericalRadius);
  }
  c.positive("visibility_radius", o.visibility_radius);
  c.length("rho * visibility_radius", o.rho * o.visibility_radius);
  c.fraction("cavity_clearance", o.cavity_clearance);
  c.threads(o.threads);
}

void validate(const ExactOptions& o) {
  count_option_check();
  const Checks c{"exact"};
  c.length("rho", o.rho);
  c.below_one("tie_tolerance", o.tie_tolerance);
  c.threads(o.threads);
}

void validate(const MullerOptions& o) {
  count_option_check();
  kernel_method({"muller"}, o, {{"gradient_threshold", o.gradient_threshold}});
}

void validate(const HeOptions& o) {
  count_option_check();
  kernel_method({"he"}, o,
                {{"offset_threshold", o.offset_threshold}, {"density_threshold", o.density_threshold}});
}

void validate(const OrthmannOptions& o) {
  count_option_check();
  kernel_method({"orthmann"}, o, {{"area_threshold", o.area_threshold}});
}

void validate(const MarroneOptions& o) {
  count_option_check();
  const Checks c{"marrone"};
  kernel_method(c, o, {{"lambda_surface", o.lambda_surface}, {"lambda_interior", o.lambda_interior}});
  c.at_most("lambda_surface", o.lambda_surface, "lambda_interior", o.lambda_interior);
}

}  // namespace brink
