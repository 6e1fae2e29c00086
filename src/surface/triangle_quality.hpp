// The triangle quality that inspect_mesh() reports: angles, edge lengths, zero-area triangles (CGAL's
// exact collinearity test) and self-intersections (CGAL's exact test).
#pragma once

#include "brink/surface.hpp"

namespace brink::surface {

// Fills min_angle_degrees, shortest_edge_ratio, zero_area_triangles and near_degenerate_triangles,
// over the triangles without a repeated vertex. Reads boundary_edges, non_manifold_edges and
// misoriented_edges, which inspect_mesh() fills first (a closed, oriented mesh has each edge twice).
void measure_triangles(const SurfaceMesh& mesh, MeshTopology& top);

// The pairs of triangles that intersect other than in their shared vertices or edge, by CGAL's exact
// predicates, zero-area triangles left out; -1 when the triangles do not form a polygon mesh (CGAL's
// test needs one).
long long self_intersecting_pairs(const SurfaceMesh& mesh);

}  // namespace brink::surface
