// Surface meshes as binary legacy VTK: an unstructured grid of triangles with the normals and
// attributes as point data.
#include <fmt/format.h>

#include <cstdint>
#include <limits>
#include <vector>

#include "brink/error.hpp"
#include "brink/surface.hpp"
#include "io/core/atomic_file.hpp"
#include "io/core/byte_order.hpp"
#include "io/core/mesh_arrays.hpp"
#include "io/formats.hpp"

namespace brink::io {
namespace {

// POINT_DATA: the normals as VECTORS "Normals" (meshio 5 refuses a NORMALS section and the whole file
// with it; ParaView's Glyph orients by the active vectors), the first one-component attribute as
// SCALARS and, without normals, the first three-component one as VECTORS (a reader keeps only the
// first of each kind unless told to read all), every other attribute in one FIELD.
void write_vtk_point_data(AtomicFile& out, const SurfaceMesh& mesh) {
  if (mesh.normals.empty() && mesh.attributes.empty()) return;
  out.append(fmt::format("POINT_DATA {}\n", mesh.vertex_count()));
  if (!mesh.normals.empty()) {
    out.append("VECTORS Normals double\n");
    append_doubles(out, mesh.normals.data(), mesh.normals.size(), ByteOrder::big);
    out.append("\n");
  }
  const MeshAttribute *scalars = nullptr, *vectors = nullptr;
  std::vector<const MeshAttribute*> field;
  for (const MeshAttribute& a : mesh.attributes) {
    if (a.components == 1 && !scalars)
      scalars = &a;
    else if (a.components == 3 && !vectors && mesh.normals.empty())
      vectors = &a;
    else
      field.push_back(&a);
  }
  const auto type = [](const MeshAttribute& a) { return a.float32 ? "float" : "double"; };
  if (scalars) {
    out.append(
        fmt::format("SCALARS {} {} 1\nLOOKUP_TABLE default\n", single_word(scalars->name), type(*scalars)));
    append_attribute(out, *scalars, ByteOrder::big);
    out.append("\n");
  }
  if (vectors) {
    out.append(fmt::format("VECTORS {} {}\n", single_word(vectors->name), type(*vectors)));
    append_attribute(out, *vectors, ByteOrder::big);
    out.append("\n");
  }
  if (field.empty()) return;
  out.append(fmt::format("FIELD FieldData {}\n", field.size()));
  for (const MeshAttribute* a : field) {
    out.append(
        fmt::format("{} {} {} {}\n", single_word(a->name), a->components, mesh.vertex_count(), type(*a)));
    append_attribute(out, *a, ByteOrder::big);
    out.append("\n");
  }
}

}  // namespace

// UNSTRUCTURED_GRID of triangle cells (VTK_TRIANGLE = 5), not POLYDATA: meshio reads no other legacy
// data set (POLYDATA is refused as a whole), while VTK and ParaView read both.
void write_mesh_vtk(AtomicFile& out, const SurfaceMesh& mesh) {
  const std::size_t t = mesh.triangle_count();
  if (t > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max() / 4))
    throw InputError(fmt::format("{}: {} triangles are too many for legacy VTK's 32-bit cell arrays",
                                 out.target().string(), t));
  out.append(
      fmt::format("# vtk DataFile Version 3.0\nsurface written by brink\nBINARY\nDATASET UNSTRUCTURED_GRID\n"
                  "POINTS {} double\n",
                  mesh.vertex_count()));
  append_doubles(out, mesh.vertices.data(), mesh.vertices.size(), ByteOrder::big);
  out.append(fmt::format("\nCELLS {} {}\n", t, 4 * t));
  std::vector<std::int32_t> cells;
  cells.reserve(4 * t);
  for (std::size_t i = 0; i < t; ++i) {
    cells.push_back(3);
    for (int k = 0; k < 3; ++k) cells.push_back(static_cast<std::int32_t>(mesh.triangles[3 * i + k]));
  }
  append_int32(out, cells.data(), cells.size(), ByteOrder::big);
  out.append(fmt::format("\nCELL_TYPES {}\n", t));
  const std::vector<std::int32_t> types(t, 5);
  append_int32(out, types.data(), types.size(), ByteOrder::big);
  out.append("\n");
  write_vtk_point_data(out, mesh);
}

}  // namespace brink::io
