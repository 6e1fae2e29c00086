// The mesh that sliver removal edits in place (sliver_removal.cpp): triangles that die or change their
// vertices, and per vertex an exact list of its live triangles, kept in one arena per block so that
// blocks edited in parallel never write the same array.
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <vector>

#include "brink/surface.hpp"

namespace brink::surface {

// Room for the vertices and triangles that the handle search's cuts add (a few hundred on the 1.9M
// Enright frame's 1.5M vertices), kept in every array held per vertex or per triangle: one sized
// exactly moved at the first cut, copied into fresh memory that the kernel then zeroes (150 MB of that
// frame's peak, and its time). Untouched room costs address space only.
inline std::size_t with_room(std::size_t n) {
  return n + n / 32 + 1024;
}
template <class T>
void resize_with_room(std::vector<T>& v, std::size_t n, const T& value = T()) {
  if (n > v.capacity()) v.reserve(with_room(n));
  v.resize(n, value);
}
template <class T>
std::vector<T> sized_with_room(std::size_t n, const T& value) {
  std::vector<T> v;
  resize_with_room(v, n, value);
  return v;
}

// A triangle mesh being edited: triangles die or change their vertices, and each vertex's list of
// live triangles is exact up to dead ones (filtered when read). The lists are at first the mesh's,
// one after another in arena 0; a list that outgrows its room moves to the end of the arena of the
// block that edits it (arena 0 in the sequential pass), so that blocks never write the same array.
class EditMesh {
 public:
  using P3 = std::array<double, 3>;

  EditMesh(SurfaceMesh& mesh, std::size_t blocks)
      : m_(mesh), alive_(sized_with_room<std::uint8_t>(mesh.triangle_count(), 1)), arenas_(blocks + 1) {
    const std::size_t nv = mesh.vertex_count();
    m_.vertices.reserve(3 * with_room(nv));
    m_.triangles.reserve(3 * with_room(mesh.triangle_count()));
    resize_with_room<std::uint32_t>(start_, nv + 1, 0);
    for (const std::uint32_t v : mesh.triangles) ++start_[v + 1];
    std::partial_sum(start_.begin(), start_.end(), start_.begin());
    resize_with_room<std::uint32_t>(size_, nv);
    resize_with_room<std::uint32_t>(room_, nv);
    resize_with_room<std::uint32_t>(arena_, nv, 0);
    for (std::size_t v = 0; v < nv; ++v) size_[v] = room_[v] = start_[v + 1] - start_[v];
    start_.pop_back();
    std::vector<std::uint32_t>& slots = arenas_[0];
    // Room for the lists that outgrow theirs in the sequential pass (a quarter more on the 1.9M Enright
    // frame), left untouched until used: growing past the end copied the arena into a fresh one.
    slots.reserve(mesh.triangles.size() + mesh.triangles.size() / 3);
    slots.resize(mesh.triangles.size());
    std::vector<std::uint32_t> next(start_);
    for (std::uint32_t c = 0; c < mesh.triangles.size(); ++c) slots[next[mesh.triangles[c]]++] = c / 3;
  }

  std::uint32_t* triangle(std::uint32_t t) { return &m_.triangles[3 * std::size_t(t)]; }
  const std::uint32_t* triangle(std::uint32_t t) const { return &m_.triangles[3 * std::size_t(t)]; }
  bool alive(std::uint32_t t) const { return alive_[t] != 0; }
  void kill(std::uint32_t t) { alive_[t] = 0; }
  void revive(std::uint32_t t) { alive_[t] = 1; }  // undoing a kill (the lists are the caller's)
  P3 position(std::uint32_t v) const {
    const double* p = &m_.vertices[3 * std::size_t(v)];
    return {p[0], p[1], p[2]};
  }
  void move(std::uint32_t v, const P3& p) {
    for (int k = 0; k < 3; ++k) m_.vertices[3 * std::size_t(v) + k] = p[k];
  }
  bool has(std::uint32_t t, std::uint32_t v) const {
    const std::uint32_t* x = triangle(t);
    return x[0] == v || x[1] == v || x[2] == v;
  }
  // The live triangles on v.
  void triangles_of(std::uint32_t v, std::vector<std::uint32_t>& out) const {
    const std::uint32_t* slots = arenas_[arena_[v]].data() + start_[v];
    const std::uint32_t n = size_[v];
    out.resize(n);  // room for all, then only the live kept (no check of capacity per triangle)
    std::uint32_t kept = 0;
    for (std::uint32_t i = 0; i < n; ++i) {
      out[kept] = slots[i];
      kept += alive_[slots[i]] != 0;
    }
    out.resize(kept);
  }
  // Calls f(t) for the live triangles on v, in triangles_of's order, without a copy of the list.
  template <class F>
  void for_each_triangle(std::uint32_t v, F&& f) const {
    const std::uint32_t* slots = arenas_[arena_[v]].data() + start_[v];
    for (std::uint32_t i = 0, n = size_[v]; i < n; ++i)
      if (alive_[slots[i]] != 0) f(slots[i]);
  }
  void set_triangles(std::uint32_t v, const std::vector<std::uint32_t>& list, std::uint32_t arena) {
    const auto n = static_cast<std::uint32_t>(list.size());
    if (n > room_[v]) {
      std::vector<std::uint32_t>& slots = arenas_[arena];
      arena_[v] = arena;
      start_[v] = static_cast<std::uint32_t>(slots.size());
      room_[v] = n + 4;
      slots.resize(slots.size() + room_[v]);
    }
    std::copy(list.begin(), list.end(), arenas_[arena_[v]].begin() + start_[v]);
    size_[v] = n;
  }
  void clear_triangles(std::uint32_t v) { size_[v] = 0; }
  void add_triangle(std::uint32_t v, std::uint32_t t, std::uint32_t arena,
                    std::vector<std::uint32_t>& scratch) {
    triangles_of(v, scratch);
    scratch.push_back(t);
    set_triangles(v, scratch, arena);
  }
  void drop_triangle(std::uint32_t v, std::uint32_t t, std::uint32_t arena,
                     std::vector<std::uint32_t>& scratch) {
    triangles_of(v, scratch);
    scratch.erase(std::remove(scratch.begin(), scratch.end(), t), scratch.end());
    set_triangles(v, scratch, arena);
  }
  // The vertices joined to v by an edge, sorted.
  void neighbours(std::uint32_t v, const std::vector<std::uint32_t>& around,
                  std::vector<std::uint32_t>& out) const {
    out.clear();
    for (const std::uint32_t t : around)
      for (int k = 0; k < 3; ++k)
        if (triangle(t)[k] != v) out.push_back(triangle(t)[k]);
    // Insertion sort: about a dozen, each twice on a closed mesh; std::sort's set-up costs more.
    for (std::size_t i = 1; i < out.size(); ++i) {
      const std::uint32_t x = out[i];
      std::size_t j = i;
      for (; j > 0 && out[j - 1] > x; --j) out[j] = out[j - 1];
      out[j] = x;
    }
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }
  // The positions of t's corners with vertices a and b at p.
  std::array<P3, 3> corners_with(std::uint32_t t, std::uint32_t a, std::uint32_t b, const P3& p) const {
    std::array<P3, 3> c;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = triangle(t)[k];
      c[k] = v == a || v == b ? p : position(v);
    }
    return c;
  }
  std::size_t triangle_count() const { return alive_.size(); }
  std::size_t vertex_count() const { return size_.size(); }

  // Only in the sequential pass: a new vertex at p, on no triangle yet, and a new triangle abc.
  std::uint32_t add_vertex(const P3& p) {
    m_.vertices.insert(m_.vertices.end(), p.begin(), p.end());
    start_.push_back(0);
    size_.push_back(0);
    room_.push_back(0);
    arena_.push_back(0);
    return static_cast<std::uint32_t>(size_.size() - 1);
  }
  std::uint32_t new_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c,
                             std::vector<std::uint32_t>& scratch) {
    const auto t = static_cast<std::uint32_t>(alive_.size());
    m_.triangles.insert(m_.triangles.end(), {a, b, c});
    alive_.push_back(1);
    for (const std::uint32_t v : {a, b, c}) add_triangle(v, t, 0, scratch);
    return t;
  }
  // The triangle of `around` (the live triangles on x) with the half-edge x -> y, or UINT32_MAX.
  std::uint32_t with_half_edge(std::uint32_t x, std::uint32_t y,
                               const std::vector<std::uint32_t>& around) const {
    for (const std::uint32_t t : around)
      for (int k = 0; k < 3; ++k)
        if (triangle(t)[k] == x && triangle(t)[(k + 1) % 3] == y) return t;
    return UINT32_MAX;
  }

  // Drops the dead triangles, in place: a fresh array (36 MB at 1.9M particles) was the peak's last rise.
  void compact() {
    std::size_t kept = 0;
    for (std::uint32_t t = 0; t < alive_.size(); ++t) {
      if (!alive_[t]) continue;
      const std::uint32_t* x = triangle(t);  // at or after the place it moves to: never overlapping it
      std::uint32_t* to = &m_.triangles[3 * kept++];
      to[0] = x[0], to[1] = x[1], to[2] = x[2];
    }
    m_.triangles.resize(3 * kept);
  }

 private:
  SurfaceMesh& m_;
  std::vector<std::uint8_t> alive_;
  std::vector<std::uint32_t> start_, size_, room_, arena_;  // per vertex: where its list is
  std::vector<std::vector<std::uint32_t>> arenas_;
};

}  // namespace brink::surface
