#include "surface/component_bridge.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <tuple>
#include <vector>

#include "spatial/grid.hpp"
#include "spatial/grid_build.hpp"
#include "spatial/triangle_nearest.hpp"
#include "spatial/vec.hpp"
#include "surface/loop_tube.hpp"
#include "surface/mesh_measures.hpp"
#include "surface/mesh_repair.hpp"
#include "surface/triangle_crossing.hpp"
#include "surface/union_find.hpp"

namespace brink::surface {
namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
// Near pairs tried per pair of components before it is left apart.
constexpr int kTries = 8;

struct Box {
  Vec<3> lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
  void add(const Vec<3>& p) {
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  }
  bool overlaps(const Box& o) const {
    for (int k = 0; k < 3; ++k)
      if (o.hi[k] < lo[k] || hi[k] < o.lo[k]) return false;
    return true;
  }
};

// A uniform grid over the mesh's box, at least `side` per cell and at most 128 cells per axis.
struct CoarseGrid {
  Vec<3> lo{};
  double side = 0.0;
  std::array<std::int64_t, 3> cells{};
  CoarseGrid(const Box& box, double least) : lo(box.lo), side(least) {
    for (int k = 0; k < 3; ++k) side = std::max(side, (box.hi[k] - box.lo[k]) / 128.0);
    for (int k = 0; k < 3; ++k) cells[k] = static_cast<std::int64_t>((box.hi[k] - box.lo[k]) / side) + 1;
  }
  std::size_t size() const { return static_cast<std::size_t>(cells[0] * cells[1] * cells[2]); }
  std::int64_t cell(double x, int k) const {
    return std::clamp(static_cast<std::int64_t>(std::floor((x - lo[k]) / side)), std::int64_t{0},
                      cells[k] - 1);
  }
  std::size_t index(const std::array<std::int64_t, 3>& c) const {
    return static_cast<std::size_t>((c[2] * cells[1] + c[1]) * cells[0] + c[0]);
  }
  std::size_t index_of(const Vec<3>& p) const { return index({cell(p[0], 0), cell(p[1], 1), cell(p[2], 2)}); }
};

class Bridger {
 public:
  // `grid`: the cells the triangles are listed in by their centres, for the crossing test; `longest`:
  // the longest edge (a triangle with a point in a box has its centre within that of the box).
  Bridger(SurfaceMesh& mesh, double min_angle_degrees, const CoarseGrid& grid, double longest)
      : m_(mesh), min_sine_(std::sin(min_angle_degrees * M_PI / 180.0)), grid_(grid), longest_(longest) {
    const std::size_t nv = m_.vertex_count(), nt = m_.triangle_count();
    first_.assign(nv + 1, 0);
    for (const std::uint32_t v : m_.triangles) ++first_[v + 1];
    std::partial_sum(first_.begin(), first_.end(), first_.begin());
    star_.resize(m_.triangles.size());
    std::vector<std::uint32_t> at(first_.begin(), first_.end() - 1);
    for (std::size_t t = 0; t < nt; ++t)
      for (int k = 0; k < 3; ++k) star_[at[m_.triangles[3 * t + k]]++] = static_cast<std::uint32_t>(t);
    dead_.assign(nt, 0);
    touched_.assign(nv, 0);
    cell_first_.assign(grid_.size() + 1, 0);
    std::vector<std::uint32_t> cell(nt);
    for (std::size_t t = 0; t < nt; ++t) {
      cell[t] = static_cast<std::uint32_t>(grid_.index_of(centre(static_cast<std::uint32_t>(t))));
      ++cell_first_[cell[t] + 1];
    }
    std::partial_sum(cell_first_.begin(), cell_first_.end(), cell_first_.begin());
    in_cell_.resize(nt);
    std::vector<std::uint32_t> next(cell_first_.begin(), cell_first_.end() - 1);
    for (std::size_t t = 0; t < nt; ++t) in_cell_[next[cell[t]]++] = static_cast<std::uint32_t>(t);
  }

  Vec<3> position(std::uint32_t v) const {
    return {m_.vertices[3 * v], m_.vertices[3 * v + 1], m_.vertices[3 * v + 2]};
  }
  Vec<3> centre(std::uint32_t t) const {
    const std::uint32_t* c = &m_.triangles[3 * std::size_t(t)];
    return (1.0 / 3.0) * (position(c[0]) + position(c[1]) + position(c[2]));
  }
  bool touched(std::uint32_t v) const { return touched_[v] != 0; }
  // The squared distance from p to the nearest triangle round v.
  double squared_distance_to_star(const Vec<3>& p, std::uint32_t v) const {
    double least = INFINITY;
    for (std::uint32_t s = first_[v]; s < first_[v + 1]; ++s) {
      const std::uint32_t* t = &m_.triangles[3 * std::size_t(star_[s])];
      least =
          std::min(least, squared_distance_to_triangle(p, position(t[0]), position(t[1]), position(t[2])));
    }
    return least;
  }

  // Joins the components of a and b by a tube between two holes, one on each side: the star round
  // the vertex, else the one triangle of it nearest the other vertex (surfaces so close that the
  // rings' tube would cross them; Enright's film needed a star on one side, a triangle on the other).
  // False, with nothing changed, where no pair of holes fits.
  bool bridge(std::uint32_t a, std::uint32_t b) {
    // Each side's hole: the star round its vertex, or the one triangle of it nearest the other side.
    struct Hole {
      std::vector<std::uint32_t> loop, removed;
    };
    auto holes = [&](std::uint32_t v, std::uint32_t other) {
      std::vector<Hole> h(1);
      if (ring(v, h[0].loop))
        h[0].removed.assign(star_.begin() + first_[v], star_.begin() + first_[v + 1]);
      else
        h.clear();
      const std::uint32_t t = nearest_triangle(v, position(other));
      const std::uint32_t* c = &m_.triangles[3 * std::size_t(t)];
      if (!touched(c[0]) && !touched(c[1]) && !touched(c[2])) h.push_back({{c[0], c[1], c[2]}, {t}});
      return h;
    };
    for (const Hole& ha : holes(a, b))
      for (const Hole& hb : holes(b, a))
        if (join(ha.loop, ha.removed, hb.loop, hb.removed)) {
          touched_[a] = touched_[b] = 1;
          return true;
        }
    return false;
  }

  // Drops the removed stars, appends the tubes.
  void finish() {
    std::size_t out = 0;
    for (std::size_t t = 0; t < dead_.size(); ++t)
      if (!dead_[t])
        for (int k = 0; k < 3; ++k) m_.triangles[out++] = m_.triangles[3 * t + k];
    m_.triangles.resize(out);
    m_.triangles.insert(m_.triangles.end(), added_.begin(), added_.end());
  }

 private:
  // The tube between loops ra and rb (loop_tube.hpp), kept where it is sharp nowhere and crosses
  // nothing.
  bool join(const std::vector<std::uint32_t>& ra, const std::vector<std::uint32_t>& removed_a,
            const std::vector<std::uint32_t>& rb, const std::vector<std::uint32_t>& removed_b) {
    const std::vector<std::uint32_t> tube = loop_tube(ra, rb, [&](std::uint32_t v) { return position(v); });
    for (std::size_t t = 0; t < tube.size(); t += 3)
      if (!(smallest_sine(position(tube[t]), position(tube[t + 1]), position(tube[t + 2])) >= min_sine_))
        return false;
    for (const std::uint32_t t : removed_a) dead_[t] = 2;  // 2: removed by this try, for crosses()
    for (const std::uint32_t t : removed_b) dead_[t] = 2;
    const bool cross = crosses(tube);
    for (const std::vector<std::uint32_t>* removed : {&removed_a, &removed_b})
      for (const std::uint32_t t : *removed) dead_[t] = cross ? 0 : 1;
    if (cross) return false;
    for (const std::vector<std::uint32_t>* r : {&ra, &rb})
      for (const std::uint32_t v : *r) touched_[v] = 1;
    added_.insert(added_.end(), tube.begin(), tube.end());
    return true;
  }

  // Of v's triangles, the one nearest p (by its centre).
  std::uint32_t nearest_triangle(std::uint32_t v, const Vec<3>& p) const {
    std::uint32_t best = kNone;
    double best_d2 = INFINITY;
    for (std::uint32_t s = first_[v]; s < first_[v + 1]; ++s) {
      const double d2 = squared_distance<3>(centre(star_[s]), p);
      if (d2 < best_d2) best_d2 = d2, best = star_[s];
    }
    return best;
  }

  // The vertices round v in the order of its triangles (each (v, x, y) runs x -> y).
  bool ring(std::uint32_t v, std::vector<std::uint32_t>& out) const {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> next;
    for (std::uint32_t s = first_[v]; s < first_[v + 1]; ++s) {
      const std::uint32_t* t = &m_.triangles[3 * std::size_t(star_[s])];
      const int i = t[0] == v ? 0 : t[1] == v ? 1 : 2;
      next.emplace_back(t[(i + 1) % 3], t[(i + 2) % 3]);
    }
    if (next.size() < 3) return false;
    std::sort(next.begin(), next.end());
    out.clear();
    std::uint32_t x = next[0].first;
    for (std::size_t step = 0; step < next.size(); ++step) {
      if (touched(x)) return false;
      out.push_back(x);
      const auto it = std::lower_bound(next.begin(), next.end(), std::make_pair(x, std::uint32_t{0}));
      if (it == next.end() || it->first != x) return false;
      x = it->second;
    }
    return x == out[0] && std::adjacent_find(next.begin(), next.end(), [](const auto& p, const auto& q) {
                            return p.first == q.first;
                          }) == next.end();
  }

  // Whether a tube triangle crosses another tube triangle or a live triangle of the mesh near it.
  bool crosses(const std::vector<std::uint32_t>& tube) const {
    const auto at = [&](std::uint32_t v) { return position(v); };
    Box reach;
    for (const std::uint32_t v : tube) reach.add(position(v));
    for (std::size_t t = 0; t < tube.size(); t += 3)
      for (std::size_t u = t + 3; u < tube.size(); u += 3)
        if (triangles_cross(&tube[t], &tube[u], at)) return true;
    std::array<std::int64_t, 3> lo, hi;
    for (int k = 0; k < 3; ++k)
      lo[k] = grid_.cell(reach.lo[k] - longest_, k), hi[k] = grid_.cell(reach.hi[k] + longest_, k);
    for (std::int64_t z = lo[2]; z <= hi[2]; ++z)
      for (std::int64_t y = lo[1]; y <= hi[1]; ++y)
        for (std::int64_t x = lo[0]; x <= hi[0]; ++x) {
          const std::size_t c = grid_.index({x, y, z});
          for (std::uint32_t i = cell_first_[c]; i < cell_first_[c + 1]; ++i) {
            const std::uint32_t s = in_cell_[i];
            if (dead_[s]) continue;
            const std::uint32_t* tri = &m_.triangles[3 * std::size_t(s)];
            Box box;
            for (int k = 0; k < 3; ++k) box.add(position(tri[k]));
            if (!box.overlaps(reach)) continue;
            for (std::size_t t = 0; t < tube.size(); t += 3)
              if (triangles_cross(&tube[t], tri, at)) return true;
          }
        }
    for (std::size_t t = 0; t < added_.size(); t += 3)
      for (std::size_t u = 0; u < tube.size(); u += 3)
        if (triangles_cross(&added_[t], &tube[u], at)) return true;
    return false;
  }

  SurfaceMesh& m_;
  double min_sine_;
  const CoarseGrid& grid_;
  double longest_;
  std::vector<std::uint32_t> cell_first_, in_cell_;  // the triangles by the cell of their centre
  std::vector<std::uint32_t> first_, star_;          // each vertex's triangles
  std::vector<std::uint8_t> dead_, touched_;
  std::vector<std::uint32_t> added_;
};

// A vertex pair of two components whose surfaces come within the gap there.
struct NearPair {
  double d2;
  std::uint32_t a, b;
};

}  // namespace

BridgeStats bridge_touching_components(SurfaceMesh& mesh, double gap, double min_angle_degrees) {
  std::size_t count = 0;
  const std::vector<std::uint32_t> component = manifold_components(mesh, count);
  return bridge_touching_components(mesh, component, count, gap, min_angle_degrees);
}

BridgeStats bridge_touching_components(SurfaceMesh& mesh, std::span<const std::uint32_t> component,
                                       std::size_t count, double gap, double min_angle_degrees) {
  BridgeStats stats;
  if (count < 2 || !(gap > 0.0)) return stats;
  const std::size_t nv = mesh.vertex_count();
  std::vector<std::uint32_t> of(nv, kNone);
  std::vector<std::size_t> size(count, 0);
  for (std::size_t t = 0; t < component.size(); ++t) {
    ++size[component[t]];
    for (int k = 0; k < 3; ++k) of[mesh.triangles[3 * t + k]] = component[t];
  }
  const auto largest = static_cast<std::uint32_t>(std::max_element(size.begin(), size.end()) - size.begin());
  const auto at = [&](std::size_t v) {
    return Vec<3>{mesh.vertices[3 * v], mesh.vertices[3 * v + 1], mesh.vertices[3 * v + 2]};
  };
  // A vertex within the gap of the other surface lies within gap + an edge of one of its vertices: the
  // vertex pairs are searched to that reach, then measured to the triangles round the other vertex.
  double longest = 0.0;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k)
      longest = std::max(longest, squared_distance<3>(at(mesh.triangles[3 * t + k]),
                                                      at(mesh.triangles[3 * t + (k + 1) % 3])));
  const double reach = gap + std::sqrt(longest);
  // The other components' boxes, grown by the reach: only the largest one's vertices in them can be
  // near another component, so the largest (most of a fluid frame) is mostly skipped.
  std::vector<Box> boxes(count);
  for (std::size_t v = 0; v < nv; ++v)
    if (of[v] != kNone && of[v] != largest) boxes[of[v]].add(at(v));
  Box mesh_box;
  for (std::size_t v = 0; v < nv; ++v)
    if (of[v] != kNone) mesh_box.add(at(v));
  // A coarse occupancy grid of those boxes.
  const CoarseGrid coarse(mesh_box, reach);
  std::vector<std::uint8_t> marked(coarse.size(), 0);
  for (std::size_t c = 0; c < count; ++c) {
    if (c == largest) continue;
    std::array<std::int64_t, 3> lo, hi;
    for (int k = 0; k < 3; ++k)
      lo[k] = coarse.cell(boxes[c].lo[k] - reach, k), hi[k] = coarse.cell(boxes[c].hi[k] + reach, k);
    for (std::int64_t z = lo[2]; z <= hi[2]; ++z)
      for (std::int64_t y = lo[1]; y <= hi[1]; ++y)
        for (std::int64_t x = lo[0]; x <= hi[0]; ++x) marked[coarse.index({x, y, z})] = 1;
  }
  // The candidates, in a grid of cells of one reach, and every pair of two components within the gap
  // of each other's surface.
  std::vector<std::uint32_t> candidates;
  for (std::size_t v = 0; v < nv; ++v)
    if (of[v] != kNone && (of[v] != largest || marked[coarse.index_of(at(v))]))
      candidates.push_back(static_cast<std::uint32_t>(v));
  if (candidates.empty()) return stats;
  SparseGrid<3> grid;
  grid.build_with([&](std::size_t i) { return at(candidates[i]) - mesh_box.lo; }, candidates.size(), Vec<3>{},
                  reach, 1);
  // Each vertex's vertices of other components within the reach, measured to the triangles round
  // them (and the other way): the distance between the two surfaces there.
  Bridger bridger(mesh, min_angle_degrees, coarse, std::sqrt(longest));
  std::vector<NearPair> pairs;
  for (const std::uint32_t v : candidates) {
    const Vec<3> p = at(v);
    // A hair wider than the reach: the grid measures in its own coordinates, the test below in the mesh's.
    grid.for_each_within(p - mesh_box.lo, reach * (1.0 + 1e-9), [&](std::uint32_t slot, double) {
      const std::uint32_t w = candidates[grid.input_index(slot)];
      if (w <= v || of[w] == of[v] || squared_distance<3>(p, at(w)) >= reach * reach) return;
      const double d2 =
          std::min(bridger.squared_distance_to_star(p, w), bridger.squared_distance_to_star(at(w), v));
      if (d2 < gap * gap) pairs.push_back({d2, v, w});
    });
  }
  if (pairs.empty()) return stats;
  std::sort(pairs.begin(), pairs.end(), [](const NearPair& x, const NearPair& y) {
    return std::tie(x.d2, x.a, x.b) < std::tie(y.d2, y.a, y.b);
  });
  // Nearest pairs first; a pair of components joined once, so that the join makes no handle.
  UnionFind joined(count);
  std::vector<std::pair<std::uint64_t, int>> tries;  // per unordered component pair
  const auto pair_key = [&](std::uint32_t x, std::uint32_t y) {
    return (static_cast<std::uint64_t>(std::min(x, y)) << 32) | std::max(x, y);
  };
  for (const NearPair& p : pairs) {
    const std::uint32_t ca = of[p.a], cb = of[p.b];
    if (joined.find(ca) == joined.find(cb) || bridger.touched(p.a) || bridger.touched(p.b)) continue;
    const std::uint64_t k = pair_key(ca, cb);
    auto it = std::lower_bound(tries.begin(), tries.end(), std::make_pair(k, 0));
    if (it == tries.end() || it->first != k) it = tries.insert(it, {k, 0});
    if (it->second >= kTries) continue;
    ++it->second;
    if (bridger.bridge(p.a, p.b)) {
      joined.join(ca, cb);
      ++stats.bridges;
    }
  }
  for (const auto& [k, n] : tries) {
    const auto ca = static_cast<std::uint32_t>(k >> 32), cb = static_cast<std::uint32_t>(k & 0xffffffffu);
    stats.refused += joined.find(ca) != joined.find(cb) && n > 0;
  }
  bridger.finish();
  return stats;
}

}  // namespace brink::surface
