// The cleanup between a reconstruction library and the user: removing degenerate and doubled
// triangles, cutting non-manifold edges and vertices apart, dropping components.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "brink/surface.hpp"

namespace brink::surface {

// Removes triangles with a repeated vertex, and triangles over the same three vertices: two facing
// opposite ways cancel (a fin of zero thickness), copies facing the same way count once. Then two
// quads (triangle pairs) over the same four vertices facing opposite ways cancel too, whatever their
// diagonals. Returns the number removed.
std::size_t remove_degenerate_and_doubled(SurfaceMesh& mesh);

struct SplitResult {
  std::size_t copies = 0;  // vertex copies made
  std::vector<std::uint32_t>
      component;  // per triangle, as triangle_components() numbers them after the split
  std::size_t components = 0;
};

// Makes every edge and vertex manifold without opening the surface. At an edge on 2k triangles the
// triangles are sorted by angle around it and paired across the solid wedges between them (each
// wedge bounded by one triangle running along the edge each way); then every vertex gets one copy per
// fan of triangles joined through paired or two-triangle edges. Sheets that touched share positions
// but no longer vertices. Also gives the components of the result (found on the same edges).
SplitResult split_non_manifold(SurfaceMesh& mesh);

// The component of each triangle (connected through shared edges), numbered from 0 in the order of
// their first triangles; `count` receives the number of components.
std::vector<std::uint32_t> triangle_components(const SurfaceMesh& mesh, std::size_t& count);

// The same for a mesh without non-manifold edges or vertices (marching tetrahedra's), found through
// shared vertices without an edge table.
std::vector<std::uint32_t> manifold_components(const SurfaceMesh& mesh, std::size_t& count);

// Keeps the triangles whose component is marked in `keep`; returns the number removed.
std::size_t keep_components(SurfaceMesh& mesh, const std::vector<std::uint32_t>& component,
                            const std::vector<std::uint8_t>& keep);

// Whether the mesh is what inspect_mesh() calls manifold (MeshTopology::manifold(): every edge on two
// triangles running along it in opposite directions, no repeated vertex in a triangle, each vertex's
// triangles one fan), from its half-edges alone: a sort, without the measures inspect_mesh() takes.
bool closed_manifold(const SurfaceMesh& mesh);

// Drops vertices no triangle uses, keeping the others' order.
void remove_unused_vertices(SurfaceMesh& mesh);

}  // namespace brink::surface
