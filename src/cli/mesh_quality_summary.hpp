// The triangle quality part of `brink reconstruct`'s summary line.
#pragma once

#include <string>

#include "brink/surface.hpp"

namespace brink::cli {

// "min angle 14.4 deg, shortest / median edge 0.12, 0 zero-area, 0 self-intersecting": what Open3D's
// and CGAL's checks would flag, so that a user sees it before another tool refuses the mesh.
std::string triangle_quality(const MeshTopology& t);

}  // namespace brink::cli
