// Normals as per-particle attributes of a particle output: nx, ny [, nz] (float64), the names PLY
// readers take for normals.
#pragma once

#include <filesystem>
#include <vector>

#include "brink/io.hpp"

namespace brink::cli {

// A copy of `data` whose attributes also hold the normals (dim values per particle); an attribute
// already named nx, ny or nz is replaced.
io::ParticleData with_normals(const io::ParticleData& data, const std::vector<double>& normals);

// Throws InputError unless `output` is a format that keeps attributes (.ply or .vtk).
void check_normals_output(const std::filesystem::path& output);

}  // namespace brink::cli
