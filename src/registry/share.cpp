// find_boundary_share() and the ghost layers: which methods have a share version, how many cells of
// ghosts each needs, and the grid a decomposition picks them by (brink/share.hpp).
#include "brink/share.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "brink/error.hpp"
#include "exact/boundary_flags.hpp"
#include "hpr/detector_core.hpp"
#include "spatial/grid_frame.hpp"

namespace brink {
namespace {

// floor(x) that rounds a value a few ulps below an integer up to it, so a layer count derived from a
// ratio never comes out one short by rounding (it may come out one more, which is safe).
int robust_floor(double x) {
  return static_cast<int>(std::floor(x * (1.0 + 1e-12)));
}

GhostLayer hpr_ghosts(const DetectOptions& o) {
  const double v = o.visibility_radius;
  // A viewpoint sees the cells floor((V -+ v rho) / 2 rho): a range that holds the seen particle's
  // cell and spans at most floor(v) + 1 cells.
  const int seen = robust_floor(v) + 1;
  // Cavity viewpoints lie rho from their particle, so the particle's cell is within
  // floor((v + 1) / 2) + 1 cells of a particle the viewpoint sees; its 3^D block one more.
  const int cavity = robust_floor((v + 1.0) / 2.0) + 2;
  // Empty-cell viewpoints are cell centres within floor(v / 2 + 1/2) cells; their neighbours one more.
  const int empty = robust_floor(v / 2.0 + 0.5) + 1;
  GhostLayer g;
  g.cells = std::max({seen, o.cavity_viewpoints ? cavity : 0, empty});
  g.cell_edge = 2.0 * o.rho;
  g.width = (g.cells + 1) * g.cell_edge;
  return g;
}

GhostLayer exact_ghosts(const ExactOptions& o) {
  GhostLayer g;
  g.cells = 1;  // the 3^D block around the particle's cell
  g.cell_edge = 2.0 * o.rho;
  g.width = (g.cells + 1) * g.cell_edge;
  return g;
}

[[noreturn]] void no_share(Method method) {
  throw InputError(fmt::format(
      "{}: no share version yet (a rank's share with ghosts works for hpr and exact)", method_name(method)));
}

}  // namespace

std::array<double, 3> lower_corner(std::span<const double> coordinates, int dim) {
  std::array<double, 3> lo{};
  const std::size_t d = static_cast<std::size_t>(dim);
  if (dim < 1 || dim > 3 || coordinates.size() < d) return lo;
  for (std::size_t k = 0; k < d; ++k) lo[k] = coordinates[k];
  for (std::size_t i = d; i + d <= coordinates.size(); i += d)
    for (std::size_t k = 0; k < d; ++k) lo[k] = std::min(lo[k], coordinates[i + k]);
  return lo;
}

GhostLayer ghost_layer(const MethodOptions& options) {
  validate(options);
  if (const auto* hpr = std::get_if<DetectOptions>(&options)) return hpr_ghosts(*hpr);
  if (const auto* exact = std::get_if<ExactOptions>(&options)) return exact_ghosts(*exact);
  no_share(method_of(options));
}

ShareGrid::ShareGrid(const MethodOptions& options, int dim, const std::array<double, 3>& frame_lower)
    : dim_(dim), ghost_(ghost_layer(options)) {
  if (dim != 2 && dim != 3) throw InputError(fmt::format("share: dimension must be 2 or 3 (got {})", dim));
  Vec<3> lower{};
  for (int k = 0; k < dim; ++k) {
    if (!std::isfinite(frame_lower[k]))
      throw InputError(
          fmt::format("share: the frame's lower corner must be finite (got {})", frame_lower[k]));
    lower[k] = frame_lower[k];
  }
  // The same frames the methods build (hpr/detector.cpp, exact/exact_boundary.cpp).
  const GridFrame<3> frame = std::holds_alternative<DetectOptions>(options)
                                 ? hpr_grid_frame<3>(lower, std::get<DetectOptions>(options).rho)
                                 : exact_grid_frame<3>(lower, std::get<ExactOptions>(options).rho);
  origin_ = frame.origin;
  exponent_ = frame.exponent;
  cell_ = frame.cell;
}

std::array<std::int64_t, 3> ShareGrid::cell_of(const double* position) const {
  std::array<std::int64_t, 3> cell{};
  for (int k = 0; k < dim_; ++k)
    cell[k] = static_cast<std::int64_t>(std::floor(std::ldexp(position[k] - origin_[k], -exponent_) / cell_));
  return cell;
}

struct ShareFinder::State {
  hpr::DetectorCore hpr;
};

ShareFinder::ShareFinder() : state_(std::make_unique<State>()) {}
ShareFinder::~ShareFinder() = default;
ShareFinder::ShareFinder(ShareFinder&&) noexcept = default;
ShareFinder& ShareFinder::operator=(ShareFinder&&) noexcept = default;

MethodResult ShareFinder::run(std::span<const double> coordinates, std::size_t owned_count, int dim,
                              const std::array<double, 3>& frame_lower, const MethodOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  ghost_layer(options);  // validates, and refuses the methods without a share version
  const Method method = method_of(options);
  const std::size_t total = dim == 2 || dim == 3 ? coordinates.size() / static_cast<std::size_t>(dim) : 0;
  if (owned_count > total)
    throw InputError(fmt::format("{}: {} owned particles but only {} particles in the share",
                                 method_name(method), owned_count, total));
  const ValidatedPoints points = check_points(coordinates, dim, method_name(method));
  MethodResult result;
  result.method = method;
  if (method == Method::hpr) {
    const DetectResult& r = state_->hpr.detect(points, std::get<DetectOptions>(options), &frame_lower);
    result.is_boundary.assign(r.is_boundary.begin(),
                              r.is_boundary.begin() + static_cast<std::ptrdiff_t>(owned_count));
    result.viewpoints = r.viewpoints;
    result.viewpoint_count = r.viewpoint_count();
    result.cavity_viewpoint_count = r.cavity_viewpoint_count;
    result.stages = {
        {"grid", r.seconds.grid}, {"viewpoints", r.seconds.viewpoints}, {"visibility", r.seconds.visibility}};
  } else {
    result.is_boundary = exact::boundary_flags(points, std::get<ExactOptions>(options), frame_lower);
    result.is_boundary.resize(owned_count);
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (result.stages.empty()) result.stages = {{"total", result.seconds}};
  result.particle_count = owned_count;
  result.boundary_count =
      static_cast<std::size_t>(std::count(result.is_boundary.begin(), result.is_boundary.end(), 1));
  return result;
}

MethodResult find_boundary_share(std::span<const double> coordinates, std::size_t owned_count, int dim,
                                 const std::array<double, 3>& frame_lower, const MethodOptions& options) {
  return ShareFinder().run(coordinates, owned_count, dim, frame_lower, options);
}

}  // namespace brink
