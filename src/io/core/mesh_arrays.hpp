// The per-vertex arrays a mesh carries (normals, interpolated attributes), as every mesh writer sees
// them: checked once, packed into little- or big-endian records a chunk of vertices at a time.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "brink/surface.hpp"
#include "io/core/byte_order.hpp"

namespace brink::io {

class AtomicFile;

// Throws InputError naming `path` when the normals or an attribute have the wrong size, an attribute
// has no name, no component or the name of another (or "Normals").
void check_mesh_arrays(const std::filesystem::path& path, const SurfaceMesh& mesh);

// Appends `count` values of type T in the given byte order.
void append_doubles(AtomicFile& out, const double* values, std::size_t count, ByteOrder order);
void append_int32(AtomicFile& out, const std::int32_t* values, std::size_t count, ByteOrder order);
void append_int64(AtomicFile& out, const std::int64_t* values, std::size_t count, ByteOrder order);

// An attribute's values as it is written: float32 or float64 in `order`.
void append_attribute(AtomicFile& out, const MeshAttribute& attribute, ByteOrder order);

// `name` as one word, as PLY and legacy VTK names must be: spaces and control characters become '_'.
std::string single_word(std::string_view name);

}  // namespace brink::io
