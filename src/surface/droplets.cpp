#include "surface/droplets.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "spatial/triangle_nearest.hpp"

namespace brink::surface {
namespace {

double segment_distance2(const Vec<3>& p, const Vec<3>& a, const Vec<3>& b) {
  const Vec<3> ab = b - a;
  const double l2 = squared_norm<3>(ab);
  const double t = l2 > 0.0 ? std::clamp(dot(p - a, ab) / l2, 0.0, 1.0) : 0.0;
  return squared_distance<3>(p, a + t * ab);
}

}  // namespace

std::vector<std::vector<std::uint32_t>> find_droplets(const SparseGrid<3>& grid,
                                                      std::span<const std::uint8_t> is_boundary, double rho) {
  // By grid slot: 0 not reached, 1 in the cluster being grown, 2 in a cluster too large, 3 in a droplet.
  const std::size_t n = grid.point_count();
  std::vector<std::uint8_t> state(n, 0);
  std::vector<std::vector<std::uint32_t>> droplets;
  std::vector<std::uint32_t> cluster;
  const double link = 2.0 * rho;
  // Any two particles of one cell lie within its diagonal: with cells of at most 2 rho / sqrt 3 (the
  // band's are rho), a seed in a cell where a large cluster was met is in it too, found with no search.
  const bool shortcut = grid.cell_size() * std::sqrt(3.0) <= link;
  std::vector<std::uint8_t> large_cell(grid.cell_count(), 0);
  auto cell_of = [&](std::uint32_t s) { return grid.find(grid.cell_of_local(grid.local_point(s))); };
  for (std::size_t c = 0; c < grid.cell_count(); ++c)
    for (std::uint32_t seed = grid.cell_begin(c); seed < grid.cell_end(c); ++seed) {
      if (state[seed] != 0 || !is_boundary[grid.input_index(seed)]) continue;
      if (shortcut && large_cell[c]) {
        state[seed] = 2;
        continue;
      }
      // Breadth first from the seed, given up as soon as it grows past a droplet or meets a large
      // cluster.
      cluster.assign(1, seed);
      state[seed] = 1;
      bool large = false;
      for (std::size_t next = 0; next < cluster.size() && !large; ++next)
        grid.for_each_within(grid.local_point(cluster[next]), link, [&](std::uint32_t t, double) {
          // Once the cluster is large, the rest within the link of it are in it too: marked so that no
          // later seed searches them again.
          if (large && state[t] == 0) state[t] = 2;
          if (large || state[t] == 1) return;
          if (state[t] == 2 || cluster.size() == kDropletMaxParticles) {
            large = true;
            if (state[t] == 0) state[t] = 2;
            return;
          }
          state[t] = 1;
          cluster.push_back(t);
        });
      for (const std::uint32_t s : cluster) {
        state[s] = large ? 2 : 3;
        if (large && shortcut) large_cell[static_cast<std::size_t>(cell_of(s))] = 1;
      }
      if (large) continue;
      std::vector<std::uint32_t>& d = droplets.emplace_back();
      for (const std::uint32_t s : cluster) d.push_back(grid.input_index(s));
      std::sort(d.begin(), d.end());
    }
  std::sort(droplets.begin(), droplets.end());
  return droplets;
}

DropletField::DropletField(const std::vector<std::vector<Vec<3>>>& droplets, double half, double band)
    : half_(half), band_(band) {
  for (const std::vector<Vec<3>>& points : droplets) {
    Hull& h = hulls_.emplace_back();
    h.points = points;
    h.lo = h.hi = points.front();
    for (const Vec<3>& p : points)
      for (int k = 0; k < 3; ++k) h.lo[k] = std::min(h.lo[k], p[k]), h.hi[k] = std::max(h.hi[k], p[k]);
    // The hull's facets by brute force (at most 20 points): the triangles with every point on one side,
    // oriented outward. Coplanar points make every triangle of them a facet, which together cover their
    // polygon.
    const double scale = std::max(1e-300, squared_distance<3>(h.lo, h.hi));
    const auto m = static_cast<std::uint32_t>(points.size());
    for (std::uint32_t i = 0; i < m; ++i)
      for (std::uint32_t j = i + 1; j < m; ++j)
        for (std::uint32_t k = j + 1; k < m; ++k) {
          Vec<3> normal = cross(points[j] - points[i], points[k] - points[i]);
          const double length2 = squared_norm<3>(normal);
          if (length2 <= 1e-18 * scale * scale) continue;  // three points on a line
          const double tolerance = 1e-9 * std::sqrt(length2 * scale);
          int above = 0, below = 0;
          for (std::uint32_t q = 0; q < m; ++q) {
            const double side = dot(points[q] - points[i], normal);
            above += side > tolerance;
            below += side < -tolerance;
          }
          if (above > 0 && below > 0) continue;
          if (above > 0)
            h.facets.insert(h.facets.end(), {i, k, j});  // the others below the facet
          else
            h.facets.insert(h.facets.end(), {i, j, k});
          h.solid = h.solid || above + below > 0;
        }
  }
  std::vector<Vec<3>> centres;
  for (const Hull& h : hulls_) {
    centres.push_back(0.5 * (h.lo + h.hi));
    reach_ = std::max(reach_, 0.5 * std::sqrt(squared_distance<3>(h.lo, h.hi)));
  }
  centres_.build(centres, Vec<3>{}, std::max(band_, reach_) + 1e-9, 1);
}

double DropletField::distance(const Hull& h, const Vec<3>& x) const {
  const std::vector<Vec<3>>& p = h.points;
  double best = std::numeric_limits<double>::infinity();
  if (h.facets.empty()) {  // one point, or points on a line
    for (std::size_t i = 0; i < p.size(); ++i) {
      best = std::min(best, squared_distance<3>(x, p[i]));
      for (std::size_t j = i + 1; j < p.size(); ++j) best = std::min(best, segment_distance2(x, p[i], p[j]));
    }
    return std::sqrt(best);
  }
  bool inside = h.solid;
  for (std::size_t f = 0; f < h.facets.size(); f += 3) {
    const Vec<3>&a = p[h.facets[f]], &b = p[h.facets[f + 1]], &c = p[h.facets[f + 2]];
    inside = inside && dot(x - a, cross(b - a, c - a)) <= 0.0;
    best = std::min(best, squared_distance_to_triangle(x, a, b, c));
  }
  return inside ? 0.0 : std::sqrt(best);
}

double DropletField::value(const std::uint32_t* first, const std::uint32_t* last, const Vec<3>& x) const {
  double nearest = std::numeric_limits<double>::infinity();
  for (const std::uint32_t* h = first; h != last; ++h) {
    const Hull& hull = hulls_[*h];
    double gap2 = 0.0;  // to the hull's box: a lower bound, to skip far hulls
    for (int k = 0; k < 3; ++k) {
      const double g = std::max({hull.lo[k] - x[k], x[k] - hull.hi[k], 0.0});
      gap2 += g * g;
    }
    if (gap2 > nearest * nearest || gap2 > band_ * band_) continue;
    nearest = std::min(nearest, distance(hull, x));
  }
  return nearest > band_ ? std::numeric_limits<double>::quiet_NaN() : nearest - half_;
}

double DropletField::operator()(const Vec<3>& x) const {
  std::vector<std::uint32_t> all(hulls_.size());
  for (std::uint32_t h = 0; h < all.size(); ++h) all[h] = h;
  return value(all.data(), all.data() + all.size(), x);
}

DropletField::Local DropletField::local(const Vec<3>& lo, const Vec<3>& hi) const {
  Local l;
  l.field_ = this;
  if (hulls_.empty()) return l;
  const Vec<3> centre = 0.5 * (lo + hi);
  const double radius = 0.5 * std::sqrt(squared_distance<3>(lo, hi)) + reach_ + band_;
  centres_.for_each_within(centre, radius, [&](std::uint32_t s, double) {
    const std::uint32_t h = centres_.input_index(s);
    bool near = true;
    for (int k = 0; k < 3; ++k)
      near = near && hulls_[h].lo[k] - band_ <= hi[k] && lo[k] <= hulls_[h].hi[k] + band_;
    if (near) l.hulls_.push_back(h);
  });
  std::sort(l.hulls_.begin(), l.hulls_.end());  // the same order as a scan of every hull
  return l;
}

double DropletField::Local::operator()(const Vec<3>& x) const {
  if (hulls_.empty()) return std::numeric_limits<double>::quiet_NaN();
  return field_->value(hulls_.data(), hulls_.data() + hulls_.size(), x);
}

void DropletField::boxes(std::vector<Vec<3>>& lo, std::vector<Vec<3>>& hi) const {
  for (const Hull& h : hulls_) {
    lo.push_back(h.lo - Vec<3>{band_, band_, band_});
    hi.push_back(h.hi + Vec<3>{band_, band_, band_});
  }
}

}  // namespace brink::surface
