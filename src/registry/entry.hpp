// What the registry knows of one method: its name, its defaults at a given rho, its named parameters
// and how to run it. Each method has one entry file (hpr_entry.cpp ...); registry.cpp lists them.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "brink/method.hpp"
#include "brink/points.hpp"
#include "hpr/detector_core.hpp"
#include "registry/parameters.hpp"

namespace brink::registry {

// Buffers kept between the frames of a run (BoundaryFinder's state).
struct RunState {
  hpr::DetectorCore hpr;
};

struct MethodEntry {
  Method method;
  std::string_view name;
  std::string_view summary;
  MethodOptions (*defaults)(double rho, int threads);
  std::vector<Parameter> parameters;
  // Fills is_boundary, the viewpoint fields and stages of `result`. The positions are checked and the
  // options validated before (once for the frame), so the method checks neither again.
  void (*run)(const ValidatedPoints& points, const MethodOptions& options, RunState& state,
              MethodResult& result);
};

const MethodEntry& hpr_entry();
const MethodEntry& exact_entry();
const MethodEntry& muller_entry();
const MethodEntry& he_entry();
const MethodEntry& orthmann_entry();
const MethodEntry& marrone_entry();

// The entry of a method (every Method has one).
const MethodEntry& entry(Method method);

// One method's run on positions checked and options validated by the caller (BoundaryFinder,
// compare): the entry's run, timed, with the counts.
MethodResult run_method(RunState& state, const ValidatedPoints& points, const MethodOptions& options);

// The parameter every method has: its worker thread count.
template <class Options>
Parameter threads_parameter() {
  return integer<Options>("threads", &Options::threads,
                          "worker threads, 0 = all cores; never changes the result");
}

// run() of a method whose call returns the flags only, e.g. exact::boundary_flags.
template <class Options, std::vector<std::uint8_t> (*boundary)(const ValidatedPoints&, const Options&)>
void run_flags(const ValidatedPoints& points, const MethodOptions& options, RunState&, MethodResult& result) {
  result.is_boundary = boundary(points, std::get<Options>(options));
}

// The parameters the kernel methods share around their own: h first, then the rest density (for
// the methods that use one), the kernel and the thread count.
template <class Options>
std::vector<Parameter> kernel_method_parameters(std::vector<Parameter> own) {
  std::vector<Parameter> all{
      number<Options>("h", &Options::h, "smoothing length, data length unit (default rho)")};
  all.insert(all.end(), own.begin(), own.end());
  if constexpr (requires { &Options::reference_density; }) {
    all.push_back(number<Options>("reference_percentile", &Options::reference_percentile,
                                  "rest density = this percentile of the number densities, in (0, 1]"));
    all.push_back(
        number<Options>("reference_density", &Options::reference_density,
                        "rest density in particles per unit volume (area in 2D); 0 = from the data"));
  }
  all.push_back(kernel_choice<Options>("SPH kernel"));
  all.push_back(threads_parameter<Options>());
  return all;
}

}  // namespace brink::registry
