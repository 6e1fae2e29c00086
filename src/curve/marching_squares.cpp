#include "curve/marching_squares.hpp"

#include <algorithm>
#include <array>
#include <tuple>

#include "validation/interrupt.hpp"

namespace brink::curve {
namespace {

// A cell edge: the one from node (i, j) to (i + 1, j) (vertical = 0) or to (i, j + 1) (vertical = 1).
struct EdgeKey {
  std::int64_t i, j;
  int vertical;
  auto operator<=>(const EdgeKey&) const = default;
};

// Part of the level set in one cell, from the edge where the walk round the cell leaves the negative
// region to the edge where it re-enters it, so the negative side is on the left.
struct Segment {
  EdgeKey from, to;
  Vec<2> start;  // the crossing on `from`
};

// Where the linear interpolant of the edge's end values crosses zero; kept off the nodes, so that no
// two crossings coincide and every loop is a simple polygon.
Vec<2> crossing(const BandGrid& grid, const EdgeKey& e, double v0, double v1) {
  const double t = std::clamp(v0 / (v0 - v1), 1e-6, 1.0 - 1e-6);
  Vec<2> p = grid.position(e.i, e.j);
  p[e.vertical] += t * grid.spacing();
  return p;
}

void cell_segments(const BandGrid& grid, std::int64_t i, std::int64_t j, const std::array<double, 4>& v,
                   std::vector<Segment>& out) {
  for (double x : v)
    if (std::isnan(x)) return;
  // Corners and edges counter-clockwise: c0 (i, j), c1 (i+1, j), c2 (i+1, j+1), c3 (i, j+1); edge k runs
  // from corner k to corner k+1.
  const std::array<EdgeKey, 4> edge{EdgeKey{i, j, 0}, EdgeKey{i + 1, j, 1}, EdgeKey{i, j + 1, 0},
                                    EdgeKey{i, j, 1}};
  // The edge's end values in the edge's own direction (increasing i or j), so that both cells sharing
  // it compute the same crossing.
  const std::array<std::array<double, 2>, 4> ends{{{v[0], v[1]}, {v[1], v[2]}, {v[3], v[2]}, {v[0], v[3]}}};
  int crossings[4];
  bool exits[4];
  int count = 0;
  for (int k = 0; k < 4; ++k) {
    const bool a = v[k] < 0.0, b = v[(k + 1) % 4] < 0.0;
    if (a == b) continue;
    crossings[count] = k;
    exits[count] = a;
    ++count;
  }
  if (count == 0) return;
  auto emit = [&](int from, int to) {
    const int e = crossings[from], f = crossings[to];
    out.push_back({edge[e], edge[f], crossing(grid, edge[e], ends[e][0], ends[e][1])});
  };
  if (count == 2) {
    if (exits[0])
      emit(0, 1);
    else
      emit(1, 0);
    return;
  }
  // Saddle: negative centre joins the negative corners, each positive corner cut off by the exit
  // before it and the entry after it; positive centre cuts off the negative corners instead.
  const bool centre_negative = (v[0] + v[1] + v[2] + v[3]) < 0.0;
  for (int c = 0; c < 4; ++c) {
    if (!exits[c]) continue;
    emit(c, centre_negative ? (c + 1) % 4 : (c + 3) % 4);
  }
}

}  // namespace

Loops contour(const BandGrid& grid, int threads) {
  const auto tiles = static_cast<std::int64_t>(grid.block_count());
  std::vector<std::vector<Segment>> per_tile(grid.block_count());
  InterruptCheck stop;  // Ctrl-C from Python
#pragma omp parallel for num_threads(threads) schedule(dynamic, 4)
  for (std::int64_t t = 0; t < tiles; ++t) {
    if (stop.requested()) continue;
    const CellCoord<2>& key = grid.block(static_cast<std::size_t>(t));
    const double* values = grid.values(static_cast<std::size_t>(t));
    auto node = [&](int a, int b) {
      if (a < kTile && b < kTile) return values[b * kTile + a];
      return grid.value_at({key[0] * kTile + a, key[1] * kTile + b});
    };
    for (int b = 0; b < kTile; ++b)
      for (int a = 0; a < kTile; ++a)
        cell_segments(grid, key[0] * kTile + a, key[1] * kTile + b,
                      {node(a, b), node(a + 1, b), node(a + 1, b + 1), node(a, b + 1)}, per_tile[t]);
  }
  stop.throw_if_requested("curves");
  std::vector<Segment> segments;
  for (auto& s : per_tile) segments.insert(segments.end(), s.begin(), s.end());
  // Every crossing is the start of one segment (the cell where the walk leaves the negative region)
  // and the end of one other (its neighbour across the edge) unless that neighbour has no values.
  std::sort(segments.begin(), segments.end(),
            [](const Segment& a, const Segment& b) { return a.from < b.from; });
  std::vector<EdgeKey> ends(segments.size());
  std::transform(segments.begin(), segments.end(), ends.begin(), [](const Segment& s) { return s.to; });
  std::sort(ends.begin(), ends.end());
  auto next = [&](const EdgeKey& e) -> std::int64_t {
    const auto it = std::lower_bound(segments.begin(), segments.end(), e,
                                     [](const Segment& s, const EdgeKey& k) { return s.from < k; });
    return it != segments.end() && it->from == e ? it - segments.begin() : -1;
  };

  Loops out;
  std::vector<char> used(segments.size(), 0);
  // Open chains first, from their first segment (one whose start no segment ends at), so that each
  // counts once.
  for (std::size_t s = 0; s < segments.size(); ++s) {
    if (std::binary_search(ends.begin(), ends.end(), segments[s].from)) continue;
    ++out.open;
    for (std::int64_t c = static_cast<std::int64_t>(s); c >= 0 && !used[c]; c = next(segments[c].to))
      used[c] = 1;
  }
  for (std::size_t s = 0; s < segments.size(); ++s) {
    if (used[s]) continue;
    std::vector<Vec<2>> loop;
    std::int64_t c = static_cast<std::int64_t>(s);
    bool closed = false;
    while (c >= 0 && !used[c]) {
      used[c] = 1;
      loop.push_back(segments[c].start);
      c = next(segments[c].to);
      closed = c == static_cast<std::int64_t>(s);
    }
    if (closed)
      out.loops.push_back(std::move(loop));
    else
      ++out.open;  // joined an open chain's tail: cannot happen with one exit per crossing, counted if so
  }
  return out;
}

}  // namespace brink::curve
