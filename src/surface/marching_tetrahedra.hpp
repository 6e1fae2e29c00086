// Contouring a BlockField by marching tetrahedra: each grid cube is cut into the six tetrahedra around
// its main diagonal (the Freudenthal triangulation, the same in every cube, so neighbouring cubes
// agree on their shared faces), and each tetrahedron crossed by the level gives one or two triangles.
// Unlike marching cubes there is no ambiguous case, so the mesh is closed and manifold wherever the
// level stays inside the sampled blocks.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "brink/surface.hpp"
#include "surface/block_field.hpp"
#include "surface/sliver_removal.hpp"

namespace brink::surface {

// The surface {value = level}, facing from values above the level to values below (a value equal to
// the level counts as below). Cubes with a NaN corner are left out. Vertices are shared between the triangles
// that meet on one edge of the triangulation; then the slivers that crossings close to a grid vertex
// make are collapsed and flipped away (sliver_removal.hpp). Deterministic for any thread count.
SurfaceMesh contour(const BlockField& field, double level, int threads);
// contour() in its two steps (for the sliver benchmark): the mesh as marching tetrahedra makes it (and,
// where `close` is given, per vertex whether another sheet is near: the level crosses the next edge of
// its line too, less than kCloseSheets cells away), and the sliver removal with the lengths for a grid
// of spacing `cell`, which checks the edits near such vertices against crossing.
constexpr double kCloseSheets = 1.0;
// `close` only on meshes of up to `recheck_triangles`, which the removal rechecks. `openings`, where
// given, receives the number of cubes the level crosses that have an unsampled (NaN) corner: the
// mesh is open there (0 wherever the blocks hold the whole band round the level).
SurfaceMesh contour_unrefined(const BlockField& field, double level, int threads,
                              std::vector<std::uint8_t>* close = nullptr,
                              std::size_t recheck_triangles = kMostRecheckedTriangles,
                              std::size_t* openings = nullptr);
void remove_contour_slivers(SurfaceMesh& mesh, double cell, int threads,
                            std::span<const std::uint8_t> close = {},
                            std::size_t recheck_triangles = kMostRecheckedTriangles);

// contour() in two steps, for a grid shared by MPI ranks (mpi/distributed_surface.hpp): the triangles of
// blocks [first, last) of a field as the keys of the triangulation edges they cross, numbered over the
// blocks' bounds (the same for every rank: the whole grid's), with each key's crossing point; then
// the mesh of the pieces joined in block order, equal to contour() over all their blocks. A piece's
// blocks must have their upper neighbours (the blocks at +0/+1 on each axis) in `field`.
struct BlockBounds {
  CellCoord<3> lo{}, hi{};  // the lowest and highest block on each axis
};
BlockBounds block_bounds(const BlockField& field);
struct ContourPiece {
  std::vector<std::uint64_t> corners;  // 3 per triangle, in block order
  std::vector<std::uint64_t> keys;     // the distinct corners, ascending
  std::vector<double> points;          // 3 per key: where the level crosses its edge
  std::size_t openings = 0;            // as contour_unrefined()'s, over the piece's blocks
};
ContourPiece contour_piece(const BlockField& field, std::size_t first, std::size_t last,
                           const BlockBounds& bounds, double level, int threads);
// Consumes the pieces' corners.
SurfaceMesh join_pieces(std::vector<ContourPiece>& pieces, const BlockBounds& bounds, double spacing,
                        int threads, std::size_t recheck_triangles = kMostRecheckedTriangles);

}  // namespace brink::surface
