// The tube between two loops of mesh vertices: what joins two holes, one in each of two surfaces
// facing each other (component_bridge.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "spatial/vec.hpp"

namespace brink::surface {

// Loops a and b each run the way the triangles removed from their hole ran along them (a star's ring
// in its triangles' order). Gives k + m triangles (3 indices each) that take each loop edge the same
// way, so that they face as the two surfaces do, and join in a strip in which every rung (a vertex of
// a to one of b) lies on exactly two triangles: b is walked backwards from its vertex nearest a[0],
// the shorter rung going next, except where a rung would come round a second time (one loop finished
// while the other still stands where it began). position(v) gives vertex v as a Vec<3>.
template <class Position>
std::vector<std::uint32_t> loop_tube(std::span<const std::uint32_t> a, std::span<const std::uint32_t> b,
                                     const Position& position) {
  const std::size_t k = a.size(), m = b.size();
  std::size_t start = 0;
  for (std::size_t j = 1; j < m; ++j)
    if (squared_distance<3>(position(b[j]), position(a[0])) <
        squared_distance<3>(position(b[start]), position(a[0])))
      start = j;
  std::vector<std::uint32_t> c(m);
  for (std::size_t j = 0; j < m; ++j) c[j] = b[(start + m - j) % m];
  std::vector<std::uint32_t> tube;
  tube.reserve(3 * (k + m));
  std::size_t first_a = 0, first_c = 0;  // the steps along each loop before the first along the other
  for (std::size_t i = 0, j = 0; i < k || j < m;) {
    const std::uint32_t ai = a[i % k], an = a[(i + 1) % k], cj = c[j % m], cn = c[(j + 1) % m];
    const bool a_allowed = i < k && !(i + 1 == k && j <= first_c && j < m);
    const bool c_allowed = j < m && !(j + 1 == m && i <= first_a && i < k);
    const bool advance_a = !c_allowed || (a_allowed && squared_distance<3>(position(an), position(cj)) <=
                                                           squared_distance<3>(position(ai), position(cn)));
    if (j == 0 && advance_a) first_a = i + 1;
    if (i == 0 && !advance_a) first_c = j + 1;
    if (advance_a)
      tube.insert(tube.end(), {ai, an, cj}), ++i;
    else
      tube.insert(tube.end(), {cn, cj, ai}), ++j;
  }
  return tube;
}

}  // namespace brink::surface
