// Whether an edit of sliver removal makes triangles cross others nearby (exact predicates): a cut's
// caps and moved fans in a thin part must not pass through the sheet beside them.
#pragma once

#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include "surface/edit_mesh.hpp"

namespace brink::surface {

// A hash of the triangles by the cubes of side `cube` their bounding boxes meet, built on first use
// from the live triangles and kept up to date by insert(); entries of triangles that died or moved
// since are filtered (dead) or found through the margin of the query (moved by less than a cube).
class CrossingGuard {
 public:
  CrossingGuard(const EditMesh& mesh, double cube) : e_(mesh), cube_(cube) {}

  // Whether any triangle of `edited` (live, at its corners' current positions) crosses another live
  // triangle, other than in the corners and the edge they share (CGAL's exact predicates).
  bool crosses(std::span<const std::uint32_t> edited);
  // Registers the triangles at their current positions (after an edit that moved or made them).
  void insert(std::span<const std::uint32_t> triangles);

 private:
  void build();
  template <class Visit>
  void cubes_of(std::uint32_t t, double margin, Visit&& visit) const;
  bool crossing(std::uint32_t t, std::uint32_t u) const;

  const EditMesh& e_;
  double cube_;
  bool built_ = false;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cubes_;
  std::vector<std::uint32_t> seen_, candidates_;
  std::uint32_t stamp_ = 0;
};

}  // namespace brink::surface
