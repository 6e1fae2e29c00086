#include "exact/cell_polyhedron.hpp"

#include <algorithm>

#include "exact/plane_side.hpp"

namespace brink::exact {

namespace {

struct Corner {
  std::array<double, 3> sign;
  std::array<std::int32_t, 3> next;
  std::array<std::int8_t, 3> back;
};

// The unit cube's graph, built once. Vertex i has coordinate bits (i & 1, i & 2, i & 4). Its
// neighbours differ in one bit. Listing the axes as (x, y, z) turns one way around a corner of even bit
// parity and the other way around an odd one, so odd corners list (x, z, y) to give every vertex the
// same rotational sense.
std::array<Corner, 8> make_cube() {
  static constexpr std::array<std::array<int, 3>, 2> axes = {{{0, 1, 2}, {0, 2, 1}}};
  std::array<Corner, 8> cube{};
  for (int i = 0; i < 8; ++i) {
    const int parity = ((i & 1) + ((i >> 1) & 1) + ((i >> 2) & 1)) & 1;
    Corner& v = cube[i];
    for (int a = 0; a < 3; ++a) v.sign[a] = (i >> a & 1) ? 1.0 : -1.0;
    for (int k = 0; k < 3; ++k) {
      const int axis = axes[parity][k];
      const int other_parity = 1 - parity;
      v.next[k] = i ^ (1 << axis);
      v.back[k] = static_cast<std::int8_t>(
          std::find(axes[other_parity].begin(), axes[other_parity].end(), axis) - axes[other_parity].begin());
    }
  }
  return cube;
}

}  // namespace

void CellPolyhedron::reset_box(double half_width) {
  static const std::array<Corner, 8> cube = make_cube();
  verts_.resize(8);
  for (int i = 0; i < 8; ++i) {
    Vertex& v = verts_[i];
    for (int a = 0; a < 3; ++a) v.x[a] = cube[i].sign[a] * half_width;
    v.r2 = squared_norm<3>(v.x);
    v.next = cube[i].next;
    v.back = cube[i].back;
  }
  max_r2_ = 3.0 * half_width * half_width;
}

const Vec<3>& CellPolyhedron::farthest_vertex() const {
  std::size_t best = 0;
  for (std::size_t i = 1; i < verts_.size(); ++i)
    if (verts_[i].r2 > verts_[best].r2) best = i;
  return verts_[best].x;
}

void CellPolyhedron::link(std::int32_t a, int ka, std::int32_t b, int kb) {
  verts_[a].next[ka] = b;
  verts_[a].back[ka] = static_cast<std::int8_t>(kb);
  verts_[b].next[kb] = a;
  verts_[b].back[kb] = static_cast<std::int8_t>(ka);
}

bool CellPolyhedron::clip(const Vec<3>& normal, double offset) {
  static constexpr int after[3] = {1, 2, 0};  // the rotation k -> k + 1 mod 3
  const auto n = static_cast<std::int32_t>(verts_.size());
  side_.resize(n);
  out_.resize(n);
  double* side = side_.data();
  std::int32_t* out = out_.data();
  std::int32_t cut_count = 0;
  for (std::int32_t i = 0; i < n; ++i) {
    const Vertex& v = verts_[i];
    const double s = plane_side<3>(normal, v.x, offset);
    side[i] = s;
    out[cut_count] = i;  // branch-free append: the sign pattern is unpredictable
    cut_count += s > 0.0;
  }
  if (cut_count == 0) return false;

  // One new vertex on every edge from a kept vertex u to a cut vertex w. It takes w's place in u's list,
  // so u keeps its rotation; its own list is (u, next new vertex, previous new vertex) around the cap.
  // w's list entry for that edge now names the new vertex (ids >= n are new), which the cap walk below
  // reads; w is dropped at the end, so nothing else sees the change.
  verts_.reserve(static_cast<std::size_t>(n) + 3 * static_cast<std::size_t>(cut_count));
  cuts_.clear();
  for (std::int32_t c = 0; c < cut_count; ++c) {
    const std::int32_t w = out[c];
    for (int k = 0; k < 3; ++k) {
      const std::int32_t u = verts_[w].next[k];
      if (side[u] > 0.0) continue;
      // Interpolate from the kept end: t is in [0, 1) and exact when u lies on the plane.
      const double t = side[u] / (side[u] - side[w]);
      Vertex x;
      for (int a = 0; a < 3; ++a) x.x[a] = verts_[u].x[a] + t * (verts_[w].x[a] - verts_[u].x[a]);
      x.r2 = squared_norm<3>(x.x);
      const auto id = static_cast<std::int32_t>(verts_.size());
      const int ku = verts_[w].back[k];
      verts_.push_back(x);
      link(id, 0, u, ku);
      verts_[w].next[k] = id;
      cuts_.push_back({w, static_cast<std::int8_t>(k)});
    }
  }

  // Close the cap: from the edge (u -> w) of each new vertex, follow the face on its side through cut
  // vertices until the face re-enters the kept part; the new vertex on that edge is the next one around
  // the cap. Only lists of cut vertices are read: their entries are old cut vertices or new vertices.
  for (std::size_t c = 0; c < cuts_.size(); ++c) {
    std::int32_t w = cuts_[c].out;
    int k = cuts_[c].slot;
    while (true) {
      const int s = after[k];
      const std::int32_t nb = verts_[w].next[s];
      if (nb >= n) {
        link(n + static_cast<std::int32_t>(c), 1, nb, 2);
        break;
      }
      k = verts_[w].back[s];
      w = nb;
    }
  }

  // Drop the cut vertices (ascending), filling each hole with the last vertex in use.
  auto end = static_cast<std::int32_t>(verts_.size());  // one past the last vertex in use
  for (std::int32_t c = 0; c < cut_count; ++c) {
    const std::int32_t i = out[c];
    if (i >= end) break;  // the remaining cut vertices were in the dropped tail
    do --end;
    while (end > i && end < n && side[end] > 0.0);
    if (end == i) break;
    Vertex& v = verts_[i];
    v = verts_[end];
    for (int k = 0; k < 3; ++k) {
      if (v.next[k] == end)
        v.next[k] = i;  // a loop cannot arise from a closed polyhedron, but stay consistent anyway
      else
        verts_[v.next[k]].next[v.back[k]] = i;
    }
  }
  verts_.resize(end);
  max_r2_ = 0.0;
  for (const Vertex& v : verts_) max_r2_ = std::max(max_r2_, v.r2);
  return true;
}

}  // namespace brink::exact
