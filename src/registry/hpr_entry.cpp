// The registry's entry for HPR, brink's own detector (Sandim et al. 2016).
#include "registry/entry.hpp"

namespace brink::registry {
namespace {

void run(const ValidatedPoints& points, const MethodOptions& options, RunState& state, MethodResult& result) {
  const DetectResult& r = state.hpr.detect(points, std::get<DetectOptions>(options));
  result.is_boundary = r.is_boundary;
  result.viewpoints = r.viewpoints;
  result.viewpoint_count = r.viewpoint_count();
  result.cavity_viewpoint_count = r.cavity_viewpoint_count;
  result.stages = {
      {"grid", r.seconds.grid}, {"viewpoints", r.seconds.viewpoints}, {"visibility", r.seconds.visibility}};
}

}  // namespace

const MethodEntry& hpr_entry() {
  using O = DetectOptions;
  static const MethodEntry entry{
      Method::hpr,
      "hpr",
      "hidden point removal from viewpoints next to the fluid and in cavities (Sandim et al. 2016)",
      [](double rho, int threads) -> MethodOptions { return O{.rho = rho, .threads = threads}; },
      {number<O>("rho", &O::rho, "sampling radius, data length unit; grid cells are 2 rho"),
       number<O>("gamma", &O::gamma, "exponent of the exponential flip, > 1 (paper: 1.3)"),
       choice<O>("flip", &O::flip,
                 {{"exponential", FlipKind::exponential}, {"spherical", FlipKind::spherical}},
                 "inversion before the hull: exponential (the paper's) or spherical (Katz et al. 2007)"),
       number<O>("spherical_radius", &O::spherical_radius,
                 "radius of the spherical flip in units of the visibility radius, > 1"),
       number<O>("visibility_radius", &O::visibility_radius,
                 "neighbourhood of a viewpoint, in units of rho (paper: 4)"),
       number<O>("cavity_clearance", &O::cavity_clearance,
                 "a cavity viewpoint needs this times rho free around it, in (0, 1] (paper: 0.95)"),
       flag<O>("cavity_viewpoints", &O::cavity_viewpoints,
               "place the extra viewpoints inside cavities (Eq. 3)"),
       flag<O>("keep_viewpoints", &O::keep_viewpoints, "return the viewpoints with the result"),
       threads_parameter<O>()},
      run};
  return entry;
}

}  // namespace brink::registry
