// The curve pipeline: defaults, the chosen field on the band grid, marching squares.
#include <fmt/format.h>
#include <omp.h>

#include <chrono>
#include <cmath>
#include <type_traits>

#include "band/band_frame.hpp"
#include "brink/curve.hpp"
#include "brink/error.hpp"
#include "curve/band_grid.hpp"
#include "curve/disc_union.hpp"
#include "curve/empty_loops.hpp"
#include "curve/marching_squares.hpp"
#include "curve/oriented_points.hpp"
#include "curve/rbf_field.hpp"
#include "implicit/local_points.hpp"
#include "implicit/point_set_field.hpp"
#include "validation/checks.hpp"
#include "validation/team.hpp"

namespace brink {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

double or_default(double value, double fallback) {
  return std::isnan(value) ? fallback : value;
}

// The options with every NaN replaced by its default; checks the ranges.
struct Resolved {
  double rho, offset, spacing, h, epsilon, cell, band;
};

Resolved resolve(const CurveOptions& o, const ValidatedPoints& particles,
                 std::span<const std::uint8_t> flags) {
  const Checks check{"curves"};
  check.length("rho", o.rho);
  check.threads(o.threads);
  if (o.field != CurveField::apss && o.field != CurveField::imls && o.field != CurveField::rbf)
    throw InputError(fmt::format("curves: unknown curve field ({})", static_cast<int>(o.field)));
  Resolved r{};
  r.rho = o.rho;
  r.h = or_default(o.kernel_radius, o.rho);
  r.epsilon = or_default(o.rbf_epsilon, 0.5 * o.rho);
  r.cell = or_default(o.cell_size, o.rho / 4.0);
  r.band = or_default(o.band_radius, 2.0 * o.rho);
  check.positive("kernel_radius", r.h);
  check.positive("rbf_epsilon", r.epsilon);
  check.positive("cell_size", r.cell);
  check.positive("band_radius", r.band);
  if (r.cell > o.rho)
    throw InputError(fmt::format("curves: cell_size must not exceed rho = {} (got {})", o.rho, r.cell));
  // Millions of nodes per rho of curve would only cost time.
  if (r.cell < 1e-3 * o.rho)
    throw InputError(
        fmt::format("curves: cell_size must be at least rho / 1000 = {} (got {})", 1e-3 * o.rho, r.cell));
  r.spacing = std::numeric_limits<double>::quiet_NaN();
  if (std::isnan(o.offset)) {
    r.spacing = std::isnan(o.spacing) ? estimate_spacing(particles, flags, o.rho) : o.spacing;
    check.positive("spacing", r.spacing);
    r.offset = 0.5 * r.spacing;
  } else {
    r.offset = o.offset;
  }
  if (!std::isfinite(r.offset) || std::abs(r.offset) >= o.rho)
    throw InputError(fmt::format("curves: |offset| must be below rho = {} (got {})", o.rho, r.offset));
  if (std::abs(r.offset) >= r.band)
    throw InputError(fmt::format("curves: band_radius ({}) must exceed |offset| ({})", r.band, r.offset));
  return r;
}

double shoelace(const std::vector<Vec<2>>& loop) {
  double twice = 0.0;
  for (std::size_t k = 0, n = loop.size(); k < n; ++k) {
    const Vec<2>& a = loop[k];
    const Vec<2>& b = loop[(k + 1) % n];
    twice += a[0] * b[1] - a[1] * b[0];
  }
  return 0.5 * twice;
}

// The field on the band grid, with the particles it leaves outside added back as disks. Nodes where
// it is undefined (beyond the band or 3h) count as fluid when an interior particle lies within rho, as
// empty space otherwise: the interior deeper than the band is fluid, and a region of negative values that
// reaches the band's outer edge (beside a filament, where normals mean little) is closed there
// instead of being lost.
// The distance-like fields (apss, imls, and the disks' distance) change by about their own argument's
// change; 1.5 leaves room for the fitted circles turning from node to node. The RBF grows faster than
// the distance away from the curve, so it is computed at every node.
constexpr double kLipschitz = 1.5;
constexpr double kSkipReach = kLipschitz * 2.0 * 1.4142135623730951;  // in cells: BandGrid's 2-cell blocks

template <class Field>
curve::BandGrid evaluate(const Field& field, curve::OrientedPoints& input,
                         const std::vector<Vec<2>>& particles, std::span<const std::uint8_t> flags,
                         const Resolved& r, int team, double lipschitz, CurveSet& out) {
  std::vector<Vec<2>> centres;
  if (r.offset > 0.0) centres = curve::outside_particles(particles, input.unoriented, field, team);
  out.disks = centres.size();
  std::vector<Vec<2>> reach = input.points;
  reach.insert(reach.end(), centres.begin(), centres.end());
  curve::BandGrid grid = curve::band_grid(reach, r.band, r.cell);
  out.nodes_evaluated = grid.block_count() * curve::BandGrid::per_block;
  // At least a cell wide, so that the grid sees every disk: a smaller one could fall between nodes. The
  // distance is exact out to beyond the blocks that the grid may skip (kSkipReach cells from zero).
  const double radius = std::max(r.offset, r.cell);
  const curve::DiscUnion disks(centres, radius, radius + (kSkipReach + 2.0) * r.cell, team);
  std::vector<Vec<2>> interior;
  for (std::size_t i = 0; i < particles.size(); ++i)
    if (!flags[i]) interior.push_back(particles[i]);
  SparseGrid<2> deep;
  deep.build(interior, Vec<2>{0.0, 0.0}, r.rho, team);
  const double rho2 = r.rho * r.rho;
  grid.fill_blocks(
      team,
      [&](const Vec<2>& lo, const Vec<2>& hi) {
        implicit::LocalPoints<2> inside;
        inside.gather(deep, {}, lo, hi, r.rho);
        return [f = field.local(lo, hi), d = disks.local(lo, hi), inside = std::move(inside), &disks, &r,
                rho2](const Vec<2>& x) {
          double value = f(x);
          if (!disks.empty()) {
            const double to_disk = d(x);
            value = std::isnan(value) ? to_disk : std::min(value, to_disk);
          }
          if (!std::isnan(value) && !std::isinf(value)) return value;
          for (const Vec<2>& p : inside.points)
            if (squared_distance<2>(p, x) <= rho2) return -2.0 * r.band;
          return 2.0 * r.band;  // beyond the band: far from zero either way
        };
      },
      lipschitz);
  return grid;
}

}  // namespace

CurveSet reconstruct_curves(std::span<const double> coordinates, std::span<const std::uint8_t> is_boundary,
                            std::span<const double> normals, const CurveOptions& options) {
  return reconstruct_curves(check_points(coordinates, 2, "curves"), is_boundary, normals, options);
}

CurveSet reconstruct_curves(const ValidatedPoints& points, std::span<const std::uint8_t> is_boundary,
                            std::span<const double> normals, const CurveOptions& options) {
  const auto start = Clock::now();
  curve::check_two_dimensional("curves", points);
  const std::span<const double> coordinates = points.coordinates();
  curve::OrientedPoints input = curve::gather_oriented_points(points, is_boundary, normals);
  const Resolved r = resolve(options, points, is_boundary);
  const int team = team_size(options.threads);

  // The band's frame (band_frame.hpp), as for the surfaces.
  const Vec<2> origin = band::band_origin<2>(points.lower<2>(), r.cell, r.band);
  std::vector<Vec<2>> particles(coordinates.size() / 2);
  for (std::size_t i = 0; i < particles.size(); ++i)
    particles[i] = {coordinates[2 * i], coordinates[2 * i + 1]};
  for (auto* set : {&particles, &input.points, &input.unoriented})
    for (auto& p : *set) p = p - origin;

  CurveSet out;
  out.offset = r.offset;
  out.spacing = r.spacing;
  out.cell_size = r.cell;
  out.boundary_used = input.points.size();
  out.normals_missing = input.unoriented.size();

  auto field_stage = [&](const auto& field) {
    out.seconds_fit = since(start);
    const auto t = Clock::now();
    const double lipschitz =
        std::is_same_v<std::decay_t<decltype(field)>, curve::RbfField> ? 0.0 : kLipschitz;
    curve::BandGrid grid = evaluate(field, input, particles, is_boundary, r, team, lipschitz, out);
    out.seconds_field = since(t);
    return grid;
  };
  const curve::BandGrid grid = [&] {
    switch (options.field) {
      case CurveField::rbf:
        return field_stage(curve::RbfField(input.points, input.normals, r.epsilon, r.offset, r.band,
                                           options.rbf_max_particles, team));
      case CurveField::imls:
        return field_stage(implicit::ImlsField<2>(input.points, input.normals, r.h, r.offset, r.band, team));
      case CurveField::apss:
        break;
    }
    return field_stage(implicit::ApssField<2>(input.points, input.normals, r.h, r.offset, r.band, team));
  }();

  const auto t = Clock::now();
  curve::Loops loops = curve::contour(grid, team);
  out.open_dropped = loops.open;
  std::vector<double> areas(loops.loops.size());
  for (std::size_t l = 0; l < areas.size(); ++l)
    areas[l] = shoelace(loops.loops[l]);  // local frame: less rounding
  const std::vector<char> empty = curve::empty_outer_loops(loops.loops, areas, particles, r.rho, team);
  for (std::size_t l = 0; l < areas.size(); ++l) {
    if (empty[l]) {
      ++out.empty_dropped;
      continue;
    }
    Curve c;
    c.signed_area = areas[l];
    c.points.reserve(loops.loops[l].size());
    for (const auto& p : loops.loops[l]) c.points.push_back({p[0] + origin[0], p[1] + origin[1]});
    out.curves.push_back(std::move(c));
  }
  out.seconds_contour = since(t);
  return out;
}

double CurveSet::area() const {
  double a = 0.0;
  for (const Curve& c : curves) a += c.signed_area;
  return a;
}

}  // namespace brink
