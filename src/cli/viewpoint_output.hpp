// Writes the viewpoints of a detection, for inspection beside the particles.
#pragma once

#include <filesystem>
#include <vector>

#include "brink/io.hpp"
#include "brink/result.hpp"

namespace brink::cli {

// .txt/.xyz: "x y [z] kind" per line; .ply/.vtk: points with an 8-bit 'kind' (0 empty cell, 1 cavity).
// Written into `outputs`, so that it appears together with the particles' output or not at all.
void write_viewpoints(io::OutputSet& outputs, const std::filesystem::path& path,
                      const std::vector<Viewpoint>& viewpoints, int dim);

}  // namespace brink::cli
