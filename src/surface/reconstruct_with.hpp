// reconstruct_surface with the band's contouring (implicit_surface) done by another, for a frame
// whose band grid is shared by MPI ranks (mpi/distributed_surface.hpp). An empty `contour`: the
// serial implicit_surface, as reconstruct_surface. With `colour_field` and no `normals`, the band
// methods compute the colour field's normals (boundary_normals) only where their planes need them
// (oriented_points.hpp: planes_oriented_points), which SurfaceStats counts.
#pragma once

#include <cstdint>
#include <span>

#include "brink/normals.hpp"
#include "brink/points.hpp"
#include "brink/surface.hpp"
#include "surface/implicit_surface.hpp"

namespace brink::surface {

SurfaceMesh reconstruct_surface_with(const ValidatedPoints& points, std::span<const std::uint8_t> is_boundary,
                                     std::span<const double> normals, const SurfaceOptions& options,
                                     SurfaceStats* stats, const ImplicitContour& contour,
                                     const NormalOptions* colour_field = nullptr);

}  // namespace brink::surface
