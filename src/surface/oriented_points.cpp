#include "surface/oriented_points.hpp"

#include <algorithm>
#include <chrono>

#include "surface/normals_at.hpp"
#include "surface/plane_normals.hpp"
#include "surface/sheets.hpp"

namespace brink::surface {
namespace {

// The envelope of a thin part is the sheets' (at least a grid cell beyond its points, which a part
// as sparse as a splash's front needs to come out without holes) around its particles moved half a
// cell inward along their normals: half a cell beyond them. On the PySPH dam break (rho = 2 cells)
// moves of 0.1 to 0.6 cells left no hole through the front, 0.7 and 0.8 did; each 0.1 cell more
// brings the front's surface about 0.01 rho closer at the 95th percentile.
constexpr double kThinInward = 0.5;

// The band's fits take the normals of the planes through the boundary particles within rho
// (plane_normals.hpp): on the 113K bunny the mean distance to the reference fell from 0.020 to 0.011 rho
// (1.5 rho: 0.013; the reference mesh's own normals: 0.0086), and the 14K bunny's two
// handles went (Euler characteristic -2 -> 2).
constexpr double kPlaneRadius = 1.0;

bool is_zero(const double* n) {
  return n[0] == 0.0 && n[1] == 0.0 && n[2] == 0.0;
}

std::vector<std::uint8_t> droplet_marks(std::size_t n,
                                        const std::vector<std::vector<std::uint32_t>>& droplets) {
  std::vector<std::uint8_t> in(n, 0);
  for (const std::vector<std::uint32_t>& d : droplets)
    for (const std::uint32_t i : d) in[i] = 1;
  return in;
}

// The lists by role, in the particles' order: `normal(i)` is particle i's normal (zero: none) and
// `inward(i)` the one a thin part's particle moves inward along.
template <class Normal, class Inward>
OrientedPoints assemble(std::span<const double> coordinates, const ParticleRoles& roles,
                        const std::vector<std::uint8_t>& in_droplet, double cell, Normal&& normal,
                        Inward&& inward) {
  OrientedPoints o;
  for (const std::vector<std::uint32_t>& d : roles.droplets) {
    std::vector<double>& xyz = o.droplets.emplace_back();
    for (const std::uint32_t i : d) xyz.insert(xyz.end(), &coordinates[3 * i], &coordinates[3 * i + 3]);
  }
  const std::span<const std::uint8_t> sheet = roles.sheet;
  for (std::size_t i = 0; i < roles.is_boundary.size(); ++i) {
    if (in_droplet[i]) continue;
    const double* p = &coordinates[3 * i];
    if (!sheet.empty() && sheet[i] == kSheet) {
      o.sheets.insert(o.sheets.end(), p, p + 3);
      continue;
    }
    if (!sheet.empty() && sheet[i] == kSheetRim) o.rims.insert(o.rims.end(), p, p + 3);
    if (!sheet.empty() && sheet[i] == kThin) {
      const double* n = inward(i);
      for (int k = 0; k < 3; ++k) o.rims.push_back(p[k] - kThinInward * cell * n[k]);
    }
    if (!roles.is_boundary[i]) continue;
    const double* n = normal(i);
    if (is_zero(n)) {
      if (!sheet.empty()) o.lone.insert(o.lone.end(), p, p + 3);
      continue;
    }
    o.points.insert(o.points.end(), p, p + 3);
    o.normals.insert(o.normals.end(), n, n + 3);
  }
  return o;
}

}  // namespace

OrientedPoints oriented_points(std::span<const double> coordinates, const ParticleRoles& roles,
                               std::span<const double> normals, double cell) {
  const auto of = [&](std::size_t i) { return &normals[3 * i]; };
  return assemble(coordinates, roles, droplet_marks(roles.is_boundary.size(), roles.droplets), cell, of, of);
}

OrientedPoints planes_oriented_points(std::span<const double> coordinates, const ParticleRoles& roles,
                                      std::span<const double> normals, double cell, double rho, int threads,
                                      const SparseGrid<3>& particles, const Vec<3>& origin) {
  OrientedPoints o = oriented_points(coordinates, roles, normals, cell);
  std::vector<Vec<3>> points(o.size()), given(o.size());
  for (std::size_t i = 0; i < o.size(); ++i)
    for (int k = 0; k < 3; ++k) points[i][k] = o.points[3 * i + k], given[i][k] = o.normals[3 * i + k];
  const std::vector<Vec<3>> planes =
      plane_normals(points, given, kPlaneRadius * rho, threads, &particles, roles.is_boundary, origin);
  for (std::size_t i = 0; i < o.size(); ++i)
    for (int k = 0; k < 3; ++k) o.normals[3 * i + k] = planes[i][k];
  return o;
}

OrientedPoints planes_oriented_points(const ValidatedPoints& points, const ParticleRoles& roles,
                                      const NormalOptions& colour_field, double cell, double rho, int threads,
                                      const SparseGrid<3>& particles, const Vec<3>& origin,
                                      std::size_t& computed, double& seconds) {
  const std::span<const double> coordinates = points.coordinates();
  const std::size_t n = roles.is_boundary.size();
  const std::span<const std::uint8_t> sheet = roles.sheet;
  // The particles that would take a plane: boundary ones outside droplets and sheets.
  const std::vector<std::uint8_t> in_droplet = droplet_marks(n, roles.droplets);
  std::vector<std::uint32_t> candidates;
  for (std::uint32_t i = 0; i < n; ++i)
    if (roles.is_boundary[i] && !in_droplet[i] && (sheet.empty() || sheet[i] != kSheet))
      candidates.push_back(i);
  // The colour field's normals computed so far, by particle (kNone: not computed).
  constexpr std::uint32_t kNone = UINT32_MAX;
  std::vector<std::uint32_t> computed_at(n, kNone);
  std::vector<double> field;
  const double zero[3] = {0.0, 0.0, 0.0};
  auto field_of = [&](std::uint32_t i) {
    return computed_at[i] == kNone ? zero : &field[3 * computed_at[i]];
  };
  auto is_lone = [&](std::uint32_t i) { return computed_at[i] != kNone && is_zero(field_of(i)); };
  std::vector<std::uint8_t> wanted(n, 0);
  seconds = 0.0;
  auto compute_wanted = [&] {
    std::vector<std::uint32_t> fresh;
    for (const std::uint32_t i : candidates)
      if (wanted[i] && computed_at[i] == kNone) fresh.push_back(i);
    if (fresh.empty()) return;
    const auto start = std::chrono::steady_clock::now();
    const std::vector<double> got = boundary_normals_at(points, fresh, colour_field, particles, origin);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (std::size_t k = 0; k < fresh.size(); ++k)
      computed_at[fresh[k]] = static_cast<std::uint32_t>(field.size() / 3 + k);
    field.insert(field.end(), got.begin(), got.end());
  };
  for (const std::uint32_t i : candidates) wanted[i] = !sheet.empty() && sheet[i] == kThin;
  compute_wanted();
  // A particle whose colour-field normal is zero takes no plane and is in no other's (as when every
  // normal is given); finding one among those the planes needed changes the planes' points, so they
  // are fitted again without it (rare: a particle with no other within 3 h has too few for a plane).
  std::vector<Vec<3>> fitted, finished;
  std::vector<std::uint32_t> index;  // fitted's particle indices
  for (bool again = true; again;) {
    fitted.clear(), index.clear();
    for (const std::uint32_t i : candidates)
      if (!is_lone(i))
        fitted.push_back({coordinates[3 * i], coordinates[3 * i + 1], coordinates[3 * i + 2]}),
            index.push_back(i);
    const PlaneNormals planes(fitted, kPlaneRadius * rho, threads, &particles, roles.is_boundary, origin);
    for (std::size_t j = 0; j < fitted.size(); ++j)
      if (planes.need_given()[j]) wanted[index[j]] = 1;
    compute_wanted();
    again = false;
    std::vector<Vec<3>> given(fitted.size(), Vec<3>{});
    for (std::size_t j = 0; j < fitted.size(); ++j) {
      const double* f = field_of(index[j]);
      given[j] = {f[0], f[1], f[2]};
      again |= is_lone(index[j]);
    }
    if (!again) finished = planes.finish(given);
  }
  computed = field.size() / 3;
  // Each particle's plane normal (kNone: none), then the lists as oriented_points makes them.
  std::vector<std::uint32_t> fitted_at(n, kNone);
  for (std::size_t j = 0; j < fitted.size(); ++j) fitted_at[index[j]] = static_cast<std::uint32_t>(j);
  return assemble(
      coordinates, roles, in_droplet, cell,
      [&](std::size_t i) { return fitted_at[i] == kNone ? zero : finished[fitted_at[i]].data(); },
      [&](std::size_t i) { return field_of(static_cast<std::uint32_t>(i)); });
}

}  // namespace brink::surface
