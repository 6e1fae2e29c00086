#include "cli/mesh_quality_summary.hpp"

#include <fmt/format.h>

namespace brink::cli {

std::string triangle_quality(const MeshTopology& t) {
  std::string s = fmt::format("min angle {:.3g} deg, shortest / median edge {:.3g}, {} zero-area",
                              t.min_angle_degrees, t.shortest_edge_ratio, t.zero_area_triangles);
  if (t.near_degenerate_triangles > 0) s += fmt::format(", {} under 1 deg", t.near_degenerate_triangles);
  if (t.self_intersecting_pairs >= 0)
    s += fmt::format(", {} self-intersecting", t.self_intersecting_pairs);
  else
    s += ", self-intersections not checked";
  return s;
}

}  // namespace brink::cli
