#include "surface/marching_tetrahedra.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <memory>
#include <numeric>
#include <utility>

#include "brink/error.hpp"
#include "spatial/huge_pages.hpp"
#include "surface/sliver_removal.hpp"
#include "validation/interrupt.hpp"

namespace brink::surface {
namespace {

constexpr int E = BlockField::edge;
// The mesh's vertex and triangle arrays are made with room for 1 in this many more, left untouched
// (no memory of its own until used): the sliver removal's cuts append to them, and an append past the
// end copied the whole array into a fresh one of twice the size, touched anew (with the arena's room in
// EditMesh, the 20M block's peak 3,916 -> 3,746 MiB).
constexpr std::size_t kEditRoom = 64;

// The six tetrahedra of a cube, corners as bit sets (bit k: +1 along axis k), each listed with a
// positive orientation: corner 0, then the path along axes a, b, c to corner 7 (odd permutations of
// the axes with their middle corners swapped).
constexpr std::array<std::array<int, 4>, 6> tetrahedra() {
  std::array<std::array<int, 4>, 6> t{};
  const int perms[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}};
  for (int i = 0; i < 6; ++i) {
    const int a = 1 << perms[i][0], ab = a | (1 << perms[i][1]);
    t[i] = i < 3 ? std::array<int, 4>{0, a, ab, 7} : std::array<int, 4>{0, ab, a, 7};
  }
  return t;
}
constexpr auto kTetrahedra = tetrahedra();

// Whether (p0 p1 p2 p3), a permutation of 0..3, is even.
bool even(const std::array<int, 4>& p) {
  int inversions = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) inversions += p[i] > p[j];
  return inversions % 2 == 0;
}

// Packs grid vertices into 64-bit keys with 3 bits to spare for an edge direction.
class VertexKeys {
 public:
  explicit VertexKeys(const BlockBounds& b) {
    int bits = 0;
    for (int k = 0; k < 3; ++k) {
      base_[k] = E * b.lo[k];
      shift_[k] = bits + 3;
      bits += std::bit_width(static_cast<std::uint64_t>(E * (b.hi[k] - b.lo[k] + 1) + 1));
    }
    layers_ = static_cast<std::size_t>(E * (b.hi[2] - b.lo[2] + 1) + 1);
    bits_ = bits + 3;
    if (bits > 61)
      throw InputError(
          fmt::format("surface: the contouring grid spans 2^{} vertices; use a larger cell size", bits));
  }
  // The z coordinate of a key's vertex, from 0 (the keys' highest field: the keys of one z are one
  // range), the number of them, and the bits below it.
  std::size_t layer(std::uint64_t key) const { return static_cast<std::size_t>(key >> shift_[2]); }
  std::size_t layers() const { return layers_; }
  int layer_shift() const { return shift_[2]; }
  std::uint64_t operator()(const CellCoord<3>& v, int direction) const {
    std::uint64_t key = static_cast<std::uint64_t>(direction);
    for (int k = 0; k < 3; ++k) key |= static_cast<std::uint64_t>(v[k] - base_[k]) << shift_[k];
    return key;
  }
  // The edge's lower vertex and its direction (bit k: +1 along axis k) back from a key.
  CellCoord<3> vertex(std::uint64_t key) const {
    CellCoord<3> v;
    for (int k = 0; k < 3; ++k) {
      const int width = (k < 2 ? shift_[k + 1] : bits_) - shift_[k];
      v[k] = base_[k] + static_cast<std::int64_t>((key >> shift_[k]) & ((std::uint64_t{1} << width) - 1));
    }
    return v;
  }
  static int direction(std::uint64_t key) { return static_cast<int>(key & 7); }
  // What a key gains when its vertex moves one step along `direction` (the same bits as an edge's):
  // no field overflows, as an edge's upper vertex is a grid vertex too.
  std::uint64_t step(int direction) const {
    std::uint64_t s = 0;
    for (int k = 0; k < 3; ++k) s += static_cast<std::uint64_t>((direction >> k) & 1) << shift_[k];
    return s;
  }

 private:
  std::int64_t base_[3];
  int shift_[3];
  int bits_ = 0;  // of a key, the direction's 3 included
  std::size_t layers_ = 0;
};

// The values of a block's vertices and of the next layer on each upper side, (E+1)^3, axis 0 fastest.
void gather(const BlockField& f, std::size_t b, std::vector<double>& out) {
  constexpr int W = E + 1;
  out.assign(W * W * W, f.outside());
  const CellCoord<3>& c = f.block(b);
  for (int n = 0; n < 8; ++n) {
    const CellCoord<3> nb = {c[0] + (n & 1), c[1] + ((n >> 1) & 1), c[2] + ((n >> 2) & 1)};
    const std::int32_t id = n == 0 ? static_cast<std::int32_t>(b) : f.find(nb);
    if (id < 0) continue;
    const double* v = f.values(static_cast<std::size_t>(id));
    // The part of block nb inside the window: all of it for the block itself, one layer otherwise.
    const int x0 = (n & 1) ? E : 0, y0 = (n & 2) ? E : 0, z0 = (n & 4) ? E : 0;
    const int x1 = (n & 1) ? W : E, y1 = (n & 2) ? W : E, z1 = (n & 4) ? W : E;
    for (int z = z0; z < z1; ++z)
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) out[(z * W + y) * W + x] = v[((z - z0) * E + (y - y0)) * E + (x - x0)];
  }
}

// The triangles of block b's cubes, three corners each, every corner the key of the triangulation's
// edge it lies on (its position comes later, once per edge).
// `openings` counts the cubes the level crosses that have an unsampled corner (left out, so the mesh
// is open there).
void contour_block(const BlockField& f, std::size_t b, double level, const VertexKeys& keys,
                   std::vector<double>& window, std::vector<std::uint64_t>& out, std::size_t& openings) {
  constexpr int W = E + 1;
  gather(f, b, window);
  const CellCoord<3>& c = f.block(b);
  // Each row of the window (fixed y, z) as two bit sets over x: vertices above the level and NaN
  // ones. A cube's corners lie in four rows at bits x and x + 1, so the rows say at once which cubes
  // the level crosses (corners on both sides, none unknown), and only those are read: most cubes of
  // a block are on one side.
  static_assert(W <= 32, "a row's vertices are the bits of a word");
  std::uint32_t above_row[W * W], nan_row[W * W], below_row[W * W];
  for (int r = 0; r < W * W; ++r) {
    std::uint32_t a = 0, n = 0;
    for (int x = 0; x < W; ++x) {
      const double v = window[r * W + x];
      a |= static_cast<std::uint32_t>(v > level) << x;
      n |= static_cast<std::uint32_t>(std::isnan(v)) << x;
    }
    above_row[r] = a, nan_row[r] = n, below_row[r] = ~(a | n) & ((std::uint32_t{1} << W) - 1);
  }
  for (int z = 0; z < E; ++z)
    for (int y = 0; y < E; ++y) {
      const int r[4] = {z * W + y, z * W + y + 1, (z + 1) * W + y, (z + 1) * W + y + 1};
      const std::uint32_t all = above_row[r[0]] & above_row[r[1]] & above_row[r[2]] & above_row[r[3]];
      const std::uint32_t any = above_row[r[0]] | above_row[r[1]] | above_row[r[2]] | above_row[r[3]];
      const std::uint32_t unknown = nan_row[r[0]] | nan_row[r[1]] | nan_row[r[2]] | nan_row[r[3]];
      // Bit x: cube x has a corner above, has all above, has a NaN corner.
      std::uint32_t crossed =
          (any | any >> 1) & ~(all & all >> 1) & ~(unknown | unknown >> 1) & ((std::uint32_t{1} << E) - 1);
      // The cubes with corners known on both sides and an unknown one: the level runs out of the
      // sampled blocks there (never where the blocks hold the band).
      const std::uint32_t below = below_row[r[0]] | below_row[r[1]] | below_row[r[2]] | below_row[r[3]];
      openings +=
          static_cast<std::size_t>(std::popcount((any | any >> 1) & (below | below >> 1) &
                                                 (unknown | unknown >> 1) & ((std::uint32_t{1} << E) - 1)));
      for (; crossed != 0; crossed &= crossed - 1) {
        const int x = std::countr_zero(crossed);
        double v[8];
        for (int n = 0; n < 8; ++n)
          v[n] = window[((z + ((n >> 2) & 1)) * W + y + ((n >> 1) & 1)) * W + x + (n & 1)];
        const CellCoord<3> base = {E * c[0] + x, E * c[1] + y, E * c[2] + z};
        auto corner_vertex = [&](int n) {
          return CellCoord<3>{base[0] + (n & 1), base[1] + ((n >> 1) & 1), base[2] + ((n >> 2) & 1)};
        };
        // The edge from cube corner p (above) to q (below).
        auto crossing = [&](int p, int q) {
          const int lo = p & q;  // corners of a tetrahedron nest as bit sets: the edge runs lo -> lo | dir
          return keys(corner_vertex(lo), (p | q) ^ lo);
        };
        for (const auto& tet : kTetrahedra) {
          // Order the corners above the level first, then make the order an even permutation of the
          // tetrahedron's (positive) one by swapping the last two when needed.
          std::array<int, 4> order;
          int m = 0;
          for (int i = 0; i < 4; ++i)
            if (v[tet[i]] > level) order[m++] = i;
          if (m == 0 || m == 4) continue;
          for (int i = 0, k = m; i < 4; ++i)
            if (!(v[tet[i]] > level)) order[k++] = i;
          if (m == 3) std::rotate(order.begin(), order.begin() + 3, order.end());  // the one below first
          if (!even(order)) std::swap(order[2], order[3]);
          const int a = tet[order[0]], b2 = tet[order[1]], c2 = tet[order[2]], d = tet[order[3]];
          if (m == 1) {  // a above: (ab, ac, ad) faces away from a
            out.push_back(crossing(a, b2)), out.push_back(crossing(a, c2)), out.push_back(crossing(a, d));
          } else if (m == 3) {  // a below: the same triangle turned to face a
            out.push_back(crossing(b2, a)), out.push_back(crossing(d, a)), out.push_back(crossing(c2, a));
          } else {  // a, b above, c, d below: the quad (ac, ad, bd, bc)
            const std::uint64_t ac = crossing(a, c2), ad = crossing(a, d), bd = crossing(b2, d),
                                bc = crossing(b2, c2);
            out.push_back(ac), out.push_back(ad), out.push_back(bd);
            out.push_back(ac), out.push_back(bd), out.push_back(bc);
          }
        }
      }
    }
}

// The field's value at grid vertex v (outside() where no block is sampled).
double value_at(const BlockField& f, const CellCoord<3>& v) {
  CellCoord<3> block, in;
  for (int k = 0; k < 3; ++k) {
    block[k] = v[k] >= 0 ? v[k] / E : -((-v[k] + E - 1) / E);
    in[k] = v[k] - E * block[k];
  }
  const std::int32_t id = f.find(block);
  return id < 0 ? f.outside() : f.values(static_cast<std::size_t>(id))[(in[2] * E + in[1]) * E + in[0]];
}

// Where the level crosses the edge of `key`: linear between its two vertices, from the one above.
Vec<3> crossing_point(const BlockField& f, const VertexKeys& keys, std::uint64_t key, double level) {
  const CellCoord<3> a = keys.vertex(key);
  const int dir = VertexKeys::direction(key);
  const CellCoord<3> b = {a[0] + (dir & 1), a[1] + ((dir >> 1) & 1), a[2] + ((dir >> 2) & 1)};
  const double va = value_at(f, a), vb = value_at(f, b);
  const bool a_above = va > level;
  const CellCoord<3>& gp = a_above ? a : b;
  const CellCoord<3>& gq = a_above ? b : a;
  const double vp = a_above ? va : vb, vq = a_above ? vb : va;
  const double t = (level - vp) / (vq - vp);
  const Vec<3> pp = f.position(gp[0], gp[1], gp[2]), pq = f.position(gq[0], gq[1], gq[2]);
  return {pp[0] + t * (pq[0] - pp[0]), pp[1] + t * (pq[1] - pp[1]), pp[2] + t * (pq[2] - pp[2])};
}

// The triangles of blocks [first, last) as corner keys, one list per block.
std::vector<std::vector<std::uint64_t>> block_corners(const BlockField& field, std::size_t first,
                                                      std::size_t last, double level, const VertexKeys& keys,
                                                      int threads, std::size_t& openings) {
  std::vector<std::vector<std::uint64_t>> per_block(last - first);
  const auto blocks = static_cast<std::int64_t>(last - first);
  InterruptCheck stop;  // Ctrl-C from Python: the rest of the blocks are skipped
  std::size_t open = 0;
#pragma omp parallel num_threads(threads) reduction(+ : open)
  {
    std::vector<double> window;
    // One run of neighbouring blocks per thread, here and for the layers below: the threads then read
    // and write apart (dynamic chunks of 4 cost the 113K bunny's contour 7 % more CPU at 2 threads).
#pragma omp for schedule(static)
    for (std::int64_t b = 0; b < blocks; ++b)
      if (!stop.requested())
        contour_block(field, first + static_cast<std::size_t>(b), level, keys, window, per_block[b], open);
  }
  stop.throw_if_requested("surface");
  openings = open;
  return per_block;
}

// A corner in its z layer's list: its key and its index. Packed into 64 bits when the key's bits
// below the layer fit in 32 (a sort then moves half the bytes, and the list of every corner, the
// contouring's largest buffer, is half as large), else a pair. sort_key() >> sort_shift() orders by
// key within a layer.
struct PackedCorner {
  std::uint64_t bits;  // key below the layer << 32 | corner index; no initializer: arrays of them are
                       // written before they are read
  static constexpr int sort_shift = 32;
  static PackedCorner make(std::uint64_t key, std::uint32_t index, std::uint64_t below_layer) {
    return {(key & below_layer) << 32 | index};
  }
  std::uint64_t sort_key() const { return bits; }
  std::uint64_t key_in_layer() const { return bits >> 32; }
  std::uint32_t index() const { return static_cast<std::uint32_t>(bits); }
};
struct PairCorner {
  std::uint64_t key;
  std::uint32_t corner;
  static constexpr int sort_shift = 0;
  static PairCorner make(std::uint64_t key, std::uint32_t index, std::uint64_t) { return {key, index}; }
  std::uint64_t sort_key() const { return key; }
  std::uint64_t key_in_layer() const { return key; }  // the layer's bits are the same for all
  std::uint32_t index() const { return corner; }
};

// Sorts corners [begin, end) of one layer by their key (LSD radix over its `bits` bits below the
// layer, 11 a pass, through `scratch`); ties in any order.
template <class Corner>
void sort_layer(Corner* begin, Corner* end, int bits, std::vector<Corner>& scratch,
                std::vector<std::uint32_t>& count) {
  constexpr int digit = 11;
  constexpr std::uint64_t mask = (std::uint64_t{1} << digit) - 1;
  const auto n = static_cast<std::size_t>(end - begin);
  if (n < 64) {  // a few corners: a comparison sort is quicker than the passes' counters
    std::sort(begin, end,
              [](const Corner& a, const Corner& b) { return a.key_in_layer() < b.key_in_layer(); });
    return;
  }
  scratch.resize(n);
  count.resize(mask + 1);
  Corner *from = begin, *to = scratch.data();
  for (int shift = Corner::sort_shift; shift < Corner::sort_shift + bits; shift += digit) {
    std::fill(count.begin(), count.end(), 0);
    for (std::size_t i = 0; i < n; ++i) ++count[(from[i].sort_key() >> shift) & mask];
    std::uint32_t sum = 0;
    for (std::uint32_t& c : count) sum += std::exchange(c, sum);
    for (std::size_t i = 0; i < n; ++i) to[count[(from[i].sort_key() >> shift) & mask]++] = from[i];
    std::swap(from, to);
  }
  if (from != begin) std::copy(from, from + n, begin);
}

// Shares the vertices of each edge: numbers the distinct keys of the lists (freed on the way) in key
// order. The numbers depend only on the set of keys, so the mesh is the same for any thread count.
// In parallel: the corners are first spread over the grid's z layers (the keys' highest field, so
// each layer is one range of keys), then each layer is sorted on its own, in cache.
// `unique`: the keys in that order.
template <class Corner>
void number_corners_as(std::vector<std::vector<std::uint64_t>>& lists, const VertexKeys& keys, int threads,
                       std::vector<std::uint32_t>& triangles, std::vector<std::uint64_t>& unique) {
  std::vector<std::size_t> first(lists.size() + 1, 0);
  for (std::size_t b = 0; b < lists.size(); ++b) first[b + 1] = first[b] + lists[b].size();
  const std::size_t corners = first.back();
  const std::size_t layers = keys.layers();
  const int shift = keys.layer_shift();
  const std::uint64_t below_layer = (std::uint64_t{1} << shift) - 1;
  const int team = std::max(1, std::min<int>(threads, static_cast<int>(lists.size())));
  // Thread t's share of the lists: [chunk[t], chunk[t + 1]), by corners; counts[t][z] of its corners
  // in layer z.
  std::vector<std::size_t> chunk(team + 1, lists.size());
  for (int t = 0; t < team; ++t)
    chunk[t] = static_cast<std::size_t>(std::lower_bound(first.begin(), first.end(), corners / team * t) -
                                        first.begin());
  chunk[0] = 0;
  std::vector<std::vector<std::size_t>> counts(team, std::vector<std::size_t>(layers + 1, 0));
  const std::unique_ptr<Corner[]> order(new Corner[corners]);  // not zeroed: the spread writes each
  advise_huge_pages(order.get(), corners * sizeof(Corner));
  std::vector<std::size_t> layer_first(layers + 1, 0);
#pragma omp parallel num_threads(team)
  {
    const int t = omp_get_thread_num();
    std::vector<std::size_t>& count = counts[t];
    for (std::size_t b = chunk[t]; b < chunk[t + 1]; ++b)
      for (const std::uint64_t key : lists[b]) ++count[keys.layer(key)];
#pragma omp barrier
#pragma omp single
    {
      std::size_t at = 0;
      for (std::size_t z = 0; z < layers; ++z) {
        layer_first[z] = at;
        for (int u = 0; u < team; ++u) at += std::exchange(counts[u][z], at);
      }
      layer_first[layers] = at;
    }
    for (std::size_t b = chunk[t]; b < chunk[t + 1]; ++b) {
      for (std::size_t i = 0; i < lists[b].size(); ++i)
        order[count[keys.layer(lists[b][i])]++] =
            Corner::make(lists[b][i], static_cast<std::uint32_t>(first[b] + i), below_layer);
      std::vector<std::uint64_t>().swap(lists[b]);
    }
  }
  // Each layer sorted, and its distinct keys counted; then numbered after the layers below it.
  std::vector<std::size_t> distinct(layers + 1, 0);
  const auto layer_count = static_cast<std::int64_t>(layers);
#pragma omp parallel num_threads(team)
  {
    std::vector<Corner> scratch;
    std::vector<std::uint32_t> count;
#pragma omp for schedule(static)
    for (std::int64_t z = 0; z < layer_count; ++z) {
      Corner* begin = order.get() + layer_first[z];
      Corner* end = order.get() + layer_first[z + 1];
      sort_layer(begin, end, shift, scratch, count);
      std::size_t d = 0;
      for (const Corner* c = begin; c != end; ++c)
        d += c == begin || c->key_in_layer() != c[-1].key_in_layer();
      distinct[z + 1] = d;
    }
  }
  for (std::size_t z = 0; z < layers; ++z) distinct[z + 1] += distinct[z];
  triangles.reserve(corners + corners / kEditRoom);  // untouched until the sliver removal's cuts
  triangles.resize(corners);
  unique.resize(distinct[layers]);
#pragma omp parallel for num_threads(team) schedule(static)
  for (std::int64_t z = 0; z < layer_count; ++z) {
    std::size_t v = distinct[z];
    const std::uint64_t layer_bits = static_cast<std::uint64_t>(z) << shift;
    for (std::size_t i = layer_first[z]; i < layer_first[z + 1]; ++i) {
      if (i != layer_first[z] && order[i].key_in_layer() != order[i - 1].key_in_layer()) ++v;
      unique[v] = layer_bits | (order[i].key_in_layer() & below_layer);
      triangles[order[i].index()] = static_cast<std::uint32_t>(v);
    }
  }
}

void number_corners(std::vector<std::vector<std::uint64_t>>& lists, const VertexKeys& keys, int threads,
                    std::vector<std::uint32_t>& triangles, std::vector<std::uint64_t>& unique) {
  std::size_t corners = 0;
  for (const std::vector<std::uint64_t>& list : lists) corners += list.size();
  if (corners > UINT32_MAX)
    throw InputError("surface: more than 2^32 triangle corners; use a larger cell size");
  if (keys.layer_shift() <= 32)
    number_corners_as<PackedCorner>(lists, keys, threads, triangles, unique);
  else
    number_corners_as<PairCorner>(lists, keys, threads, triangles, unique);
}

// The crossing point of each key's edge, 3 values each.
std::vector<double> place(const BlockField& field, const VertexKeys& keys,
                          const std::vector<std::uint64_t>& unique, double level, int threads) {
  std::vector<double> points;
  points.reserve(3 * unique.size() + 3 * unique.size() / kEditRoom);
  points.resize(3 * unique.size());
  const auto vertices = static_cast<std::int64_t>(unique.size());
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::int64_t v = 0; v < vertices; ++v) {
    const Vec<3> p = crossing_point(field, keys, unique[v], level);
    for (int k = 0; k < 3; ++k) points[3 * v + k] = p[k];
  }
  return points;
}

// Per key: 1 where the level crosses the next edge along the same line too (the two edges meet at a
// grid vertex), less than kCloseSheets cells away: the two sides of a film or of a gap that near.
// `unique` ascending, so that for each direction the keys one step on come in order too. Empty on a
// mesh of more than `recheck_triangles` triangles: the sliver removal reads them only up to there.
std::vector<std::uint8_t> close_sheets(const VertexKeys& keys, const std::vector<std::uint64_t>& unique,
                                       const SurfaceMesh& mesh, double spacing,
                                       std::size_t recheck_triangles) {
  if (mesh.triangle_count() > recheck_triangles) return {};
  const std::vector<double>& points = mesh.vertices;
  std::vector<std::uint8_t> close(unique.size(), 0);
  const double limit = kCloseSheets * spacing * kCloseSheets * spacing;
  for (int d = 1; d < 8; ++d) {
    const std::uint64_t step = keys.step(d);
    std::size_t j = 0;
    for (std::size_t i = 0; i < unique.size(); ++i) {
      if (VertexKeys::direction(unique[i]) != d) continue;
      const std::uint64_t next = unique[i] + step;
      while (j < unique.size() && unique[j] < next) ++j;
      if (j == unique.size()) break;
      if (unique[j] != next) continue;
      double d2 = 0.0;
      for (int k = 0; k < 3; ++k)
        d2 += (points[3 * i + k] - points[3 * j + k]) * (points[3 * i + k] - points[3 * j + k]);
      if (d2 < limit) close[i] = close[j] = 1;
    }
  }
  return close;
}

}  // namespace

void remove_contour_slivers(SurfaceMesh& mesh, double cell, int threads, std::span<const std::uint8_t> close,
                            std::size_t recheck_triangles) {
  remove_slivers(mesh, {.short_edge = kContourShortEdge * cell,
                        .needle_edge = kContourNeedleEdge * cell,
                        .max_offset = kContourMaxOffset * cell,
                        .tunnel_perimeter = kContourTunnelPerimeter * cell,
                        .block = kContourBlock * cell,
                        .threads = threads,
                        .close_sheets = close,
                        .recheck_triangles = recheck_triangles});
}

BlockBounds block_bounds(const BlockField& f) {
  BlockBounds b;
  if (f.block_count() == 0) return b;
  b.lo = b.hi = f.block(0);
  for (std::size_t i = 0; i < f.block_count(); ++i)
    for (int k = 0; k < 3; ++k)
      b.lo[k] = std::min(b.lo[k], f.block(i)[k]), b.hi[k] = std::max(b.hi[k], f.block(i)[k]);
  return b;
}

SurfaceMesh contour(const BlockField& field, double level, int threads) {
  std::vector<std::uint8_t> close;
  SurfaceMesh mesh = contour_unrefined(field, level, threads, &close);
  remove_contour_slivers(mesh, field.spacing(), threads, close);
  return mesh;
}

SurfaceMesh contour_unrefined(const BlockField& field, double level, int threads,
                              std::vector<std::uint8_t>* close, std::size_t recheck_triangles,
                              std::size_t* openings) {
  SurfaceMesh mesh;
  if (close) close->clear();
  if (openings) *openings = 0;
  if (field.block_count() == 0) return mesh;
  const VertexKeys keys(block_bounds(field));
  std::size_t open = 0;
  std::vector<std::vector<std::uint64_t>> per_block =
      block_corners(field, 0, field.block_count(), level, keys, threads, open);
  if (openings) *openings = open;
  std::vector<std::uint64_t> unique;
  number_corners(per_block, keys, threads, mesh.triangles, unique);
  mesh.vertices = place(field, keys, unique, level, threads);
  if (close) *close = close_sheets(keys, unique, mesh, field.spacing(), recheck_triangles);
  return mesh;
}

ContourPiece contour_piece(const BlockField& field, std::size_t first, std::size_t last,
                           const BlockBounds& bounds, double level, int threads) {
  ContourPiece piece;
  const VertexKeys keys(bounds);
  std::vector<std::vector<std::uint64_t>> per_block =
      block_corners(field, first, last, level, keys, threads, piece.openings);
  std::size_t corners = 0;
  for (const auto& b : per_block) corners += b.size();
  piece.corners.reserve(corners);
  for (const auto& b : per_block) piece.corners.insert(piece.corners.end(), b.begin(), b.end());
  std::vector<std::uint32_t> triangles;
  number_corners(per_block, keys, threads, triangles, piece.keys);
  piece.points = place(field, keys, piece.keys, level, threads);
  return piece;
}

SurfaceMesh join_pieces(std::vector<ContourPiece>& pieces, const BlockBounds& bounds, double spacing,
                        int threads, std::size_t recheck_triangles) {
  SurfaceMesh mesh;
  const VertexKeys keys(bounds);
  std::vector<std::vector<std::uint64_t>> lists(pieces.size());
  for (std::size_t p = 0; p < pieces.size(); ++p) lists[p] = std::move(pieces[p].corners);
  std::vector<std::uint64_t> unique;
  number_corners(lists, keys, threads, mesh.triangles, unique);
  // A key on the edge between two pieces has the same crossing in both (from the same two values).
  mesh.vertices.reserve(3 * unique.size() + 3 * unique.size() / kEditRoom);  // as place() leaves it
  mesh.vertices.assign(3 * unique.size(), 0.0);
  for (const ContourPiece& piece : pieces)
    for (std::size_t i = 0; i < piece.keys.size(); ++i) {
      const auto at = std::lower_bound(unique.begin(), unique.end(), piece.keys[i]);
      if (at == unique.end() || *at != piece.keys[i])
        throw InternalError("surface: a piece's crossing is on no triangle of the joined mesh");
      const auto v = static_cast<std::size_t>(at - unique.begin());
      for (int k = 0; k < 3; ++k) mesh.vertices[3 * v + k] = piece.points[3 * i + k];
    }
  const std::vector<std::uint8_t> close = close_sheets(keys, unique, mesh, spacing, recheck_triangles);
  remove_contour_slivers(mesh, spacing, threads, close, recheck_triangles);
  return mesh;
}

}  // namespace brink::surface
