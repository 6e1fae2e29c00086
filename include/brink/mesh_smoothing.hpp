// Implemented in src/surface/ (mesh_smoothing.cpp).
// Volume-preserving smoothing of a closed surface mesh, for the staircase a grid contour leaves on
// flat and gently curved parts (splashsurf offers weighted Laplacian smoothing for the same).
#pragma once

#include "brink/surface.hpp"

namespace brink {

struct SmoothingStats {
  double volume_before = 0.0;  // signed enclosed volume (inspect_mesh's)
  double volume_taubin = 0.0;  // after the Taubin steps, before the volume correction
  double volume_after = 0.0;
  double largest_move = 0.0;  // the farthest any vertex moved (data length unit)
};

// `iterations` Taubin lambda/mu steps (Taubin 1995: lambda = 0.5, mu = -0.53, the umbrella operator over
// each vertex's edge neighbours), which low-pass filter the surface without the shrinking of plain
// Laplacian smoothing, then a volume correction: each connected component moved along its vertex
// normals by the distance that gives it back its own signed volume (three Newton steps: to round-off).
// Vertices only move; triangles stay. Clears mesh.normals (they no longer fit); attributes stay. 0 iterations
// does nothing. Throws InputError for iterations < 0 or above 1000, or a triangle naming a missing
// vertex.
SmoothingStats smooth_mesh(SurfaceMesh& mesh, int iterations);

}  // namespace brink
