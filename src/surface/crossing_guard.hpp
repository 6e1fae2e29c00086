// Whether an edit of sliver removal makes triangles cross others nearby (exact predicates): a cut's
// caps, a neck's widening and a needle's collapse at a crease must not pass through the sheet beside
// them. Built on first use, so that a mesh without such edits pays nothing.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include "surface/edit_mesh.hpp"

namespace brink::surface {

// A triangle moved since it was filed is found through the margin of the query: the largest triangle
// seen, plus kDrift cubes (the collapses made in the blocks since, a quarter of a grid cell each, are
// not filed again).
constexpr double kDrift = 0.5;

// The live triangles by the cube of side `cube` their centroid lies in (a counting sort over the
// mesh's box, on first use; larger cubes where there would be more cubes than triangles), the
// triangles edited since in a hash beside it.
class CrossingGuard {
 public:
  CrossingGuard(const EditMesh& mesh, double cube) : e_(mesh), cube_(cube) {}

  // Whether any triangle of `edited` (live, at its corners' current positions) crosses another live
  // triangle, other than in the corners and the edge they share (CGAL's exact predicates).
  bool crosses(std::span<const std::uint32_t> edited);
  // Files the triangles at their current positions (after an edit that moved or made them).
  void insert(std::span<const std::uint32_t> triangles);

 private:
  using P3 = EditMesh::P3;
  void build();
  P3 centroid(std::uint32_t t) const;
  std::int64_t cube_of(double x, int d) const;
  std::uint64_t key(const P3& p) const;
  double reach2(std::uint32_t t, const P3& c) const;
  bool crossing(std::uint32_t t, std::uint32_t u) const;

  const EditMesh& e_;
  double cube_;
  bool built_ = false;
  P3 lo_ = {0, 0, 0};
  std::int64_t n_[3] = {0, 0, 0};
  double reach_ = 0.0;                        // the largest distance of a corner from its triangle's centroid
  std::vector<std::uint32_t> start_, filed_;  // per cube (x fastest): where its triangles begin
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> extra_;  // filed since, by key
  std::vector<std::uint32_t> seen_, candidates_;
  std::vector<std::array<P3, 2>> boxes_;  // of the edited triangles in a query
  std::uint32_t stamp_ = 0;
};

}  // namespace brink::surface
