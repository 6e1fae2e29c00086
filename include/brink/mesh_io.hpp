// Writing surface meshes for ParaView, Blender and mesh tools (implemented in src/io/mesh_writers.cpp).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "brink/surface.hpp"

namespace brink::io {

// Writes a triangle mesh. `format` "" chooses by extension:
//  - ply: binary little endian, vertex x y z as double, face vertex_indices as uchar count + int32;
//  - vtk: legacy BINARY (big-endian) POLYDATA, POINTS double, POLYGONS;
//  - obj: text, "v x y z" in shortest round-trip decimals, "f a b c" (1-based);
//  - stl: binary, float32 corners and facet normals (what STL holds; positions lose precision beyond
//    7 digits).
// The file is written to a temporary name beside the target and renamed, so a failure never leaves a
// partial file. Throws InputError for an unknown format or a missing directory, InternalError when
// writing fails.
void write_mesh(const std::filesystem::path& path, const SurfaceMesh& mesh, std::string_view format = "");

// The format write_mesh() would choose for a path: "ply", "vtk", "obj", "stl", or "" when none fits.
std::string mesh_format_of(const std::filesystem::path& path);

}  // namespace brink::io
