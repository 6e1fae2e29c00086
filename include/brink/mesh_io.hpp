// Writing surface meshes for ParaView, Blender and mesh tools (implemented in src/io/mesh_writers.cpp;
// particle attributes onto a mesh in src/surface/mesh_attribute_input.cpp).
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include "brink/io.hpp"
#include "brink/mesh_attributes.hpp"
#include "brink/surface.hpp"

namespace brink::io {

// Writes a triangle mesh with its vertex normals and attributes (SurfaceMesh::normals, ::attributes)
// where the format holds them. `format` "" chooses by extension:
//  - ply: binary little endian, vertex x y z as double, then nx ny nz (double) and each attribute as
//    float or double properties ("a", or a_0 ... a_{k-1} for k components, which brink's reader joins
//    again), face vertex_indices as uchar count + int32;
//  - vtk: legacy BINARY (big-endian) POLYDATA, POINTS double, POLYGONS; POINT_DATA with NORMALS
//    "Normals", the first one-component attribute as SCALARS, the first three-component one as
//    VECTORS and the others in a FIELD (float or double);
//  - vtp: VTK XML PolyData, Points Float64, Polys (Int64 connectivity and offsets), PointData with
//    "Normals" (Float64, the active normals) and each attribute (Float32 or Float64, its components),
//    raw appended, little endian: what ParaView opens with every array;
//  - obj: text, "v x y z" in shortest round-trip decimals, "vn" lines for the normals, "f a b c" (or
//    "f a//a b//b c//c" with normals; 1-based); no attributes (OBJ has no place for them);
//  - stl: binary, float32 corners and facet normals (what STL holds; positions lose precision beyond
//    7 digits); neither vertex normals nor attributes.
// The file is written to a temporary name beside the target and renamed, so a failure never leaves a
// partial file. Throws InputError for an unknown format, a missing directory, normals or attributes
// of the wrong size, two arrays of one name, attributes for obj or stl; InternalError when writing
// fails.
void write_mesh(const std::filesystem::path& path, const SurfaceMesh& mesh, std::string_view format = "");

// The format write_mesh() would choose for a path: "ply", "vtk", "vtp", "obj", "stl", or "" when none
// fits.
std::string mesh_format_of(const std::filesystem::path& path);

// Whether a mesh format ("ply" ...) holds vertex normals or attributes (the format table's
// mesh_normals and mesh_attributes columns, brink/formats.hpp).
enum class MeshData { normals, attributes };
bool mesh_format_holds(std::string_view format, MeshData data);

// The particle attributes `names` of `data` as brink::interpolate_attributes() takes them: each
// converted to double (float32 ones marked to stay float32 on output), `attributes` viewing `values`.
// Throws InputError for a name the data does not have (the message lists those it has).
struct NamedAttributes {
  std::vector<std::vector<double>> values;
  std::vector<ParticleAttribute> attributes;
};
NamedAttributes particle_attributes(const ParticleData& data, std::span<const std::string> names);

// Interpolates the particle attributes `names` of `data` (any type and component count, converted to
// double; float32 ones stay float32 on output) onto the mesh's vertices, as
// brink::interpolate_attributes() (brink/mesh_attributes.hpp) does. Throws InputError for a
// name the data does not have (the message lists those it has), and as
// interpolate_attributes() does.
InterpolationStats interpolate_attributes(SurfaceMesh& mesh, const ParticleData& data,
                                          std::span<const std::string> names,
                                          const AttributeInterpolation& options);

}  // namespace brink::io
