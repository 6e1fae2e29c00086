#include "surface/implicit_surface.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "implicit/point_set_field.hpp"
#include "spatial/grid.hpp"
#include "surface/block_field.hpp"
#include "surface/droplets.hpp"
#include "surface/marching_tetrahedra.hpp"
#include "surface/sheet_field.hpp"

namespace brink::surface {
namespace {

constexpr int E = BlockField::edge;

std::int64_t floor_div(std::int64_t a, std::int64_t b) {
  return a >= 0 ? a / b : -((-a + b - 1) / b);
}

// Adds the blocks holding a grid vertex within `margin` of the box [lo, hi] (vertex i at i * cell).
void add_box_blocks(std::vector<CellCoord<3>>& blocks, const Vec<3>& lo, const Vec<3>& hi, double margin,
                    double cell) {
  CellCoord<3> first, last;
  for (int k = 0; k < 3; ++k) {
    first[k] = floor_div(static_cast<std::int64_t>(std::ceil((lo[k] - margin) / cell)), E);
    last[k] = floor_div(static_cast<std::int64_t>(std::floor((hi[k] + margin) / cell)), E);
  }
  for (std::int64_t z = first[2]; z <= last[2]; ++z)
    for (std::int64_t y = first[1]; y <= last[1]; ++y)
      for (std::int64_t x = first[0]; x <= last[0]; ++x) blocks.push_back({x, y, z});
}

void sort_unique(std::vector<CellCoord<3>>& blocks) {
  // Ctrl-C from Python is asked every 2^16 comparisons: millions of blocks take most of a second.
  InterruptCheck stop;
  std::size_t compared = 0;
  std::sort(blocks.begin(), blocks.end(), [&](const CellCoord<3>& a, const CellCoord<3>& b) {
    if ((++compared & 0xFFFF) == 0 && stop.requested()) stop.throw_if_requested("surface");
    return cell_before<3>(a, b);
  });
  blocks.erase(std::unique(blocks.begin(), blocks.end()), blocks.end());
}

// Adds the blocks holding a grid vertex within `band` of a point; keeps `blocks` sorted and unique.
void add_band_blocks(std::vector<CellCoord<3>>& blocks, const std::vector<Vec<3>>& points, double band,
                     double cell) {
  InterruptCheck stop;  // Ctrl-C from Python: on a fine grid this takes seconds
  for (std::size_t i = 0; i < points.size() && !((i & 255) == 0 && stop.requested()); ++i) {
    add_box_blocks(blocks, points[i], points[i], band, cell);
    if (blocks.size() > (std::size_t{1} << 22)) sort_unique(blocks);  // keep the list short while it grows
  }
  stop.throw_if_requested("surface");
  sort_unique(blocks);
}

// Whether a particle of `grid` (cells of edge >= radius) lies within `radius` of x.
bool any_within(const SparseGrid<3>& grid, const Vec<3>& x, double radius) {
  const CellCoord<3> c = grid.cell_of_local(x);
  const double r2 = radius * radius;
  for (int n = 0; n < 27; ++n) {
    const std::int32_t id = grid.find({c[0] + n % 3 - 1, c[1] + (n / 3) % 3 - 1, c[2] + n / 9 - 1});
    if (id < 0) continue;
    for (std::uint32_t s = grid.cell_begin(id); s < grid.cell_end(id); ++s)
      if (squared_distance<3>(grid.local_point(s), x) <= r2) return true;
  }
  return false;
}

// Sheets' and droplets' fields as implicit_surface makes them.
// The sheets' envelopes at least two cells thick: a slab thinner than about a cell's diagonal
// (1.73 cells for a slab across it) can pass between the grid's vertices and come out with holes.
// Measured on 40 jittered lattice sheets at random angles and a curved one: half thicknesses of
// 0.8 and 0.9 cells still left holes in some, 0.95 and 1 cells none, at cells of 0.65 and 0.75
// spacings.
SheetField sheet_envelope(const std::vector<Vec<3>>& sheets, const ImplicitSettings& s) {
  return SheetField(sheets, s.h, s.band, s.cell, s.threads);
}
// A droplet's hull grown by half a rho (at least a cell, as the sheets): a one-particle droplet is a
// ball of about its own volume at the usual spacings (rho = 1.3 to 1.5 spacings).
DropletField droplet_field(const std::vector<std::vector<Vec<3>>>& droplets, const ImplicitSettings& s) {
  return DropletField(droplets, std::max(0.5 * s.rho, s.cell), s.band);
}

template <class Field>
BlockField fill_field(const Field& field, const std::vector<Vec<3>>& sheets,
                      const std::vector<std::vector<Vec<3>>>& droplets, const SparseGrid<3>& all,
                      const ImplicitSettings& s, std::vector<CellCoord<3>> blocks, std::size_t* evaluated) {
  const SheetField envelope = sheet_envelope(sheets, s);
  const DropletField drops = droplet_field(droplets, s);
  BlockField grid({0.0, 0.0, 0.0}, s.cell, std::move(blocks), std::numeric_limits<double>::quiet_NaN());
  const double far = 2.0 * s.band;
  // Negated, so that the fluid lies above the level and the triangles face out of it.
  const std::size_t count = grid.fill_blocks(
      s.threads,
      [&](const Vec<3>& lo, const Vec<3>& hi) {
        return [f = field.local(lo, hi), g = envelope.local(lo, hi), d = drops.local(lo, hi), &all, &s,
                far](const Vec<3>& x) {
          // The union of the fitted surface's inside, the sheets' envelopes and the droplets.
          auto unite = [](double a, double b) {
            return std::isnan(a) ? b : std::isnan(b) ? a : std::min(a, b);
          };
          const double v = unite(unite(f(x), g(x)), d(x));
          if (!std::isnan(v)) return -v;
          return any_within(all, x, s.rho) ? far : -far;
        };
      },
      s.lipschitz);
  if (evaluated) *evaluated = count;
  return grid;
}

}  // namespace

std::vector<CellCoord<3>> band_blocks(const std::vector<Vec<3>>& points, const std::vector<Vec<3>>& sheets,
                                      const std::vector<std::vector<Vec<3>>>& droplets,
                                      const ImplicitSettings& s) {
  // The blocks reach two cells beyond the band, so that every cube with a corner in the band has all
  // its corners sampled (the outer ones by their sign): the level set cannot run into a cube that is
  // left out, and the mesh is closed.
  std::vector<CellCoord<3>> blocks;
  add_band_blocks(blocks, points, s.band + 2.0 * s.cell, s.cell);
  add_band_blocks(blocks, sheets, s.band + 2.0 * s.cell, s.cell);
  std::vector<Vec<3>> lo, hi;  // a hull's inside may lie farther than the band from its particles
  droplet_field(droplets, s).boxes(lo, hi);
  for (std::size_t d = 0; d < lo.size(); ++d) add_box_blocks(blocks, lo[d], hi[d], 2.0 * s.cell, s.cell);
  sort_unique(blocks);
  return blocks;
}

BlockField band_field(const std::vector<Vec<3>>& points, const std::vector<Vec<3>>& normals,
                      const std::vector<Vec<3>>& sheets, const std::vector<std::vector<Vec<3>>>& droplets,
                      const SparseGrid<3>& particles, const ImplicitSettings& s,
                      std::vector<CellCoord<3>> blocks, std::size_t* evaluated) {
  if (s.method == SurfaceMethod::imls)
    return fill_field(implicit::ImlsField<3>(points, normals, s.h, s.offset, s.band, s.threads), sheets,
                      droplets, particles, s, std::move(blocks), evaluated);
  return fill_field(implicit::ApssField<3>(points, normals, s.h, s.offset, s.band, s.threads), sheets,
                    droplets, particles, s, std::move(blocks), evaluated);
}

SurfaceMesh implicit_surface(const std::vector<Vec<3>>& points, const std::vector<Vec<3>>& normals,
                             const std::vector<Vec<3>>& sheets,
                             const std::vector<std::vector<Vec<3>>>& droplets, const SparseGrid<3>& particles,
                             const ImplicitSettings& s, std::size_t* evaluated) {
  const BlockField grid = band_field(points, normals, sheets, droplets, particles, s,
                                     band_blocks(points, sheets, droplets, s), evaluated);
  return contour(grid, 0.0, s.threads);
}

SurfaceMesh implicit_surface(const std::vector<Vec<3>>& points, const std::vector<Vec<3>>& normals,
                             const std::vector<Vec<3>>& sheets,
                             const std::vector<std::vector<Vec<3>>>& droplets,
                             const std::vector<Vec<3>>& particles, const ImplicitSettings& s,
                             std::size_t* evaluated) {
  SparseGrid<3> all;
  all.build(particles, Vec<3>{}, s.rho, s.threads);
  return implicit_surface(points, normals, sheets, droplets, all, s, evaluated);
}

}  // namespace brink::surface
