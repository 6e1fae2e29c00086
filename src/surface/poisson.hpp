// Screened Poisson reconstruction (Kazhdan & Hoppe 2013) behind brink's own interface, so the
// library that solves it can be swapped. poisson_loader.cpp implements it by loading the module
// built from poisson_open3d.cpp (the only file that sees Open3D) on first use.
#pragma once

#include <vector>

#include "brink/surface.hpp"

namespace brink::surface {

struct PoissonSettings {
  int depth = 8;       // octree depth
  double scale = 1.1;  // the octree's cube over the points' bounding cube
  bool linear_fit = false;
  int threads = 0;  // passed to the module, which solves on one thread for the same bytes at any load
};

// The zero set of the screened Poisson indicator of the oriented points (3 values per point each),
// untrimmed. Throws InternalError naming the stage and the library's message when the library fails
// or its module cannot be loaded.
SurfaceMesh screened_poisson(const std::vector<double>& points, const std::vector<double>& normals,
                             const PoissonSettings& settings);

// The library and its version, for reports ("Open3D 0.16.1").
const char* poisson_library();

}  // namespace brink::surface
