// Normals as per-particle attributes of a particle output, in each format's own form: PLY's nx, ny
// [, nz] (float64), the names PLY readers take for normals; elsewhere one 3-component array "Normals"
// (VTK's name; the active normals of a .vtu/.vtp, VECTORS in legacy .vtk; z = 0 for 2D data).
#pragma once

#include <filesystem>
#include <vector>

#include "brink/io.hpp"

namespace brink::cli {

// A copy of `data` whose attributes also hold the normals (dim values per particle) in the form
// `output`'s format takes; an attribute already of that name is replaced.
io::ParticleData with_normals(const io::ParticleData& data, const std::vector<double>& normals,
                              const std::filesystem::path& output);

// Throws InputError unless `output` is a format that holds normals (brink/formats.hpp).
void check_normals_output(const std::filesystem::path& output);

}  // namespace brink::cli
