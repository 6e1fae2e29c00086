#include "surface/implicit_surface.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "brink/error.hpp"
#include "implicit/point_set_field.hpp"
#include "spatial/grid.hpp"
#include "spatial/radix_sort.hpp"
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

// The blocks holding a grid vertex within `margin` of the box [lo, hi] (vertex i at i * cell): from
// `first` to `last` on each axis.
void box_block_range(const Vec<3>& lo, const Vec<3>& hi, double margin, double cell, CellCoord<3>& first,
                     CellCoord<3>& last) {
  for (int k = 0; k < 3; ++k) {
    first[k] = floor_div(static_cast<std::int64_t>(std::ceil((lo[k] - margin) / cell)), E);
    last[k] = floor_div(static_cast<std::int64_t>(std::floor((hi[k] + margin) / cell)), E);
  }
}

// A list of boxes, each grown by its margin: the band's points (band + 2 cells) and the droplets' hulls.
struct Boxes {
  std::vector<Vec<3>> lo, hi;
  std::vector<double> margin;
  void add(const Vec<3>& l, const Vec<3>& h, double m) {
    lo.push_back(l), hi.push_back(h), margin.push_back(m);
  }
};

// The blocks holding a grid vertex within a box's margin of it, sorted (cell_before) and unique: each
// block packed into one 64-bit key and radix sorted (std::sort of the coordinates was 2 % of the 113K
// bunny's reconstruct), the keys made by `threads` threads. The same list for any thread count.
std::vector<CellCoord<3>> box_blocks(const Boxes& boxes, double cell, int threads) {
  const auto n = static_cast<std::int64_t>(boxes.lo.size());
  if (n == 0) return {};
  std::vector<std::uint64_t> offset(boxes.lo.size() + 1, 0);
  CellCoord<3> lo, hi;
  lo.fill(std::numeric_limits<std::int64_t>::max());
  hi.fill(std::numeric_limits<std::int64_t>::min());
  for (std::int64_t i = 0; i < n; ++i) {
    CellCoord<3> first, last;
    box_block_range(boxes.lo[i], boxes.hi[i], boxes.margin[i], cell, first, last);
    std::uint64_t count = 1;
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], first[k]), hi[k] = std::max(hi[k], last[k]);
      count *= static_cast<std::uint64_t>(std::max<std::int64_t>(0, last[k] - first[k] + 1));
    }
    offset[i + 1] = offset[i] + count;
  }
  const CellKeys<3> keys(lo, hi, 0);
  if (!keys.fits())
    throw InputError("surface: the band's blocks span more than 2^64 blocks; use a larger cell size");
  std::vector<std::uint64_t> packed(offset.back());
  InterruptCheck stop;  // Ctrl-C from Python: on a fine grid this takes seconds
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1024)
  for (std::int64_t i = 0; i < n; ++i) {
    if ((i & 255) == 0 && stop.requested()) continue;
    CellCoord<3> first, last;
    box_block_range(boxes.lo[i], boxes.hi[i], boxes.margin[i], cell, first, last);
    std::uint64_t at = offset[i];
    for (std::int64_t z = first[2]; z <= last[2]; ++z)
      for (std::int64_t y = first[1]; y <= last[1]; ++y)
        for (std::int64_t x = first[0]; x <= last[0]; ++x) packed[at++] = keys.pack({x, y, z});
  }
  stop.throw_if_requested("surface");
  radix_sort_keys(packed, keys.bits());
  packed.erase(std::unique(packed.begin(), packed.end()), packed.end());
  std::vector<CellCoord<3>> blocks(packed.size());
  for (std::size_t b = 0; b < packed.size(); ++b) blocks[b] = keys.unpack(packed[b]);
  return blocks;
}

// Whether a particle of `grid` (cells of edge >= radius) lies within `radius` of a vertex, for the
// vertices of one block's box: the ids of the grid's cells around the box are looked up on the first
// question only (most blocks never ask), then each answer reads them from an array. The 27 lookups per
// vertex were 5 % of the 1.9M Enright frame's reconstruct, its hashed cell table's probes most of it.
class ParticlesNear {
 public:
  ParticlesNear(const SparseGrid<3>& grid, const Vec<3>& lo, const Vec<3>& hi, double radius)
      : grid_(grid), r2_(radius * radius) {
    first_ = grid.cell_of_local(lo);
    const CellCoord<3> last = grid.cell_of_local(hi);
    for (int k = 0; k < 3; ++k) {
      first_[k] -= 1;
      extent_[k] = last[k] + 1 - first_[k] + 1;
    }
  }

  bool operator()(const Vec<3>& x) const {
    if (ids_.empty()) look_up_cells();
    const CellCoord<3> c = grid_.cell_of_local(x);
    // The box holds x's cell and its neighbours (x lies in the block's box, as it should): each row of
    // three cells on axis 0 is three entries of the array, and its particles the slots from its first
    // full cell to its last (the full cells of a row are consecutive in the grid's order). Whether
    // one lies within reach does not depend on the order they are read in.
    std::int64_t at[3];
    bool inside = true;
    for (int k = 0; k < 3; ++k) {
      at[k] = c[k] - first_[k];
      inside = inside && at[k] >= 1 && at[k] + 1 < extent_[k];
    }
    if (inside) {
      const std::int64_t row_step = extent_[0], layer_step = extent_[0] * extent_[1];
      const std::int64_t centre = (at[2] * extent_[1] + at[1]) * extent_[0] + at[0];
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy) {
          const std::int32_t* row =
              &ids_[static_cast<std::size_t>(centre + dz * layer_step + dy * row_step - 1)];
          const std::int32_t first = row[0] >= 0 ? row[0] : row[1] >= 0 ? row[1] : row[2];
          if (first < 0) continue;
          const std::int32_t last = row[2] >= 0 ? row[2] : row[1] >= 0 ? row[1] : row[0];
          for (std::uint32_t s = grid_.cell_begin(first); s < grid_.cell_end(last); ++s)
            if (squared_distance<3>(grid_.local_point(s), x) <= r2_) return true;
        }
      return false;
    }
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const CellCoord<3> n = {c[0] + dx, c[1] + dy, c[2] + dz};
          const std::int32_t id = cell_id(n);
          if (id < 0) continue;
          for (std::uint32_t s = grid_.cell_begin(id); s < grid_.cell_end(id); ++s)
            if (squared_distance<3>(grid_.local_point(s), x) <= r2_) return true;
        }
    return false;
  }

 private:
  void look_up_cells() const {
    ids_.resize(static_cast<std::size_t>(extent_[0] * extent_[1] * extent_[2]));
    std::size_t i = 0;
    for (std::int64_t z = 0; z < extent_[2]; ++z)
      for (std::int64_t y = 0; y < extent_[1]; ++y)
        for (std::int64_t x = 0; x < extent_[0]; ++x)
          ids_[i++] = grid_.find({first_[0] + x, first_[1] + y, first_[2] + z});
  }
  // A cell's id, from the array inside the box's cells (every vertex of the box asks only those).
  std::int32_t cell_id(const CellCoord<3>& c) const {
    std::int64_t i = 0;
    for (int k = 2; k >= 0; --k) {
      const std::int64_t r = c[k] - first_[k];
      if (r < 0 || r >= extent_[k]) return grid_.find(c);
      i = i * extent_[k] + r;
    }
    return ids_[static_cast<std::size_t>(i)];
  }

  const SparseGrid<3>& grid_;
  double r2_;
  CellCoord<3> first_;
  std::int64_t extent_[3];
  mutable std::vector<std::int32_t> ids_;  // filled on the first question (one block, one thread)
};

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
  BlockField grid({0.0, 0.0, 0.0}, s.cell, std::move(blocks), std::numeric_limits<double>::quiet_NaN(),
                  BlockField::Unfilled{});
  const double far = 2.0 * s.band;
  // Negated, so that the fluid lies above the level and the triangles face out of it.
  const std::size_t count = grid.fill_blocks(
      s.threads,
      [&](const Vec<3>& lo, const Vec<3>& hi) {
        return [f = field.local(lo, hi), g = envelope.local(lo, hi), d = drops.local(lo, hi),
                near = ParticlesNear(all, lo, hi, s.rho), far](const Vec<3>& x) {
          // The union of the fitted surface's inside, the sheets' envelopes and the droplets.
          auto unite = [](double a, double b) {
            return std::isnan(a) ? b : std::isnan(b) ? a : std::min(a, b);
          };
          const double v = unite(unite(f(x), g(x)), d(x));
          if (!std::isnan(v)) return -v;
          return near(x) ? far : -far;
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
  Boxes boxes;
  for (const std::vector<Vec<3>>* set : {&points, &sheets})
    for (const Vec<3>& p : *set) boxes.add(p, p, s.band + 2.0 * s.cell);
  std::vector<Vec<3>> lo, hi;  // a hull's inside may lie farther than the band from its particles
  droplet_field(droplets, s).boxes(lo, hi);
  for (std::size_t d = 0; d < lo.size(); ++d) boxes.add(lo[d], hi[d], 2.0 * s.cell);
  return box_blocks(boxes, s.cell, s.threads);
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

namespace {

// contour() in its two steps, so that the field's values are freed before the sliver removal builds
// its own copy of the mesh, which can then reuse them (1.9M Enright frame: peak 795 -> 779 MB).
SurfaceMesh contour_band(BlockField&& field, const ImplicitSettings& s) {
  std::vector<std::uint8_t> close;
  SurfaceMesh mesh;
  {
    const BlockField values = std::move(field);
    std::size_t openings = 0;
    mesh = contour_unrefined(values, 0.0, s.threads, &close, s.recheck_triangles, &openings);
    check_closed_contour(openings, s.rho);
  }
  remove_contour_slivers(mesh, s.cell, s.threads, close, s.recheck_triangles);
  return mesh;
}

}  // namespace

void check_closed_contour(std::size_t openings, double rho) {
  if (openings == 0) return;
  throw InputError(
      fmt::format("surface: the mesh would be open: {} grid cubes where the level meets the grid no boundary "
                  "particle's band reaches, as unflagged particles lie more than rho = {:.6g} apart (is rho "
                  "smaller than the particle spacing? --rho auto estimates it)",
                  openings, rho));
}

SurfaceMesh implicit_surface(const std::vector<Vec<3>>& points, const std::vector<Vec<3>>& normals,
                             const std::vector<Vec<3>>& sheets,
                             const std::vector<std::vector<Vec<3>>>& droplets, const SparseGrid<3>& particles,
                             const ImplicitSettings& s, std::size_t* evaluated) {
  return contour_band(band_field(points, normals, sheets, droplets, particles, s,
                                 band_blocks(points, sheets, droplets, s), evaluated),
                      s);
}

SurfaceMesh implicit_surface(const std::vector<Vec<3>>& points, const std::vector<Vec<3>>& normals,
                             const std::vector<Vec<3>>& sheets,
                             const std::vector<std::vector<Vec<3>>>& droplets, SparseGrid<3>&& particles,
                             const ImplicitSettings& s, std::size_t* evaluated) {
  BlockField field = band_field(points, normals, sheets, droplets, particles, s,
                                band_blocks(points, sheets, droplets, s), evaluated);
  particles = SparseGrid<3>();
  return contour_band(std::move(field), s);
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
