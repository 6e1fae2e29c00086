// brink built without Open3D (BRINK_WITH_OPEN3D=OFF): Screened Poisson, in place of poisson_loader.cpp
// and the module it loads, says so; the band surfaces and the colour field need no Open3D.
#include "not_built.hpp"
#include "surface/poisson.hpp"

namespace brink::surface {

const char* poisson_library() {
  return "none (built without Open3D)";
}

SurfaceMesh screened_poisson(const std::vector<double>&, const std::vector<double>&, const PoissonSettings&) {
  throw_not_built("open3d", "surface: Screened Poisson");
}

}  // namespace brink::surface
