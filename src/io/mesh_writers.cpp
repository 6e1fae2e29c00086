// write_mesh(): PLY, legacy VTK, VTK XML PolyData, OBJ and STL through an AtomicFile, with the
// vertex normals and attributes where the format holds them.
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "brink/error.hpp"
#include "brink/formats.hpp"
#include "brink/mesh_io.hpp"
#include "io/atomic_file.hpp"
#include "io/byte_order.hpp"
#include "io/mesh_arrays.hpp"

namespace brink::io {
namespace {

// PLY and legacy VTK names are single words.
std::string word(std::string_view name) {
  std::string out(name);
  for (char& c : out)
    if (static_cast<unsigned char>(c) <= ' ' || c == 127) c = '_';
  return out;
}

// One property per component: "a" for one, "a_0" ... "a_{k-1}" for k (brink's reader joins them).
std::string ply_properties(const SurfaceMesh& mesh) {
  std::string s;
  if (!mesh.normals.empty()) s += "property double nx\nproperty double ny\nproperty double nz\n";
  for (const MeshAttribute& a : mesh.attributes)
    for (int k = 0; k < a.components; ++k)
      s += fmt::format("property {} {}\n", a.float32 ? "float" : "double",
                       a.components == 1 ? word(a.name) : fmt::format("{}_{}", word(a.name), k));
  return s;
}

void write_ply(AtomicFile& out, const SurfaceMesh& mesh) {
  out.append(
      fmt::format("ply\nformat binary_little_endian 1.0\ncomment written by brink\nelement vertex {}\n"
                  "property double x\nproperty double y\nproperty double z\n{}element face {}\n"
                  "property list uchar int vertex_indices\nend_header\n",
                  mesh.vertex_count(), ply_properties(mesh), mesh.triangle_count()));
  // Vertex records, interleaved: position, normal, each attribute's components.
  std::size_t record_bytes = 24 + (mesh.normals.empty() ? 0 : 24);
  for (const MeshAttribute& a : mesh.attributes)
    record_bytes += (a.float32 ? 4 : 8) * std::size_t(a.components);
  std::vector<std::byte> records;
  const auto put = [&](std::byte*& at, auto value) {
    std::memcpy(at, &value, sizeof value);
    to_from_host(at, 1, sizeof value, ByteOrder::little);
    at += sizeof value;
  };
  constexpr std::size_t chunk = 4096;
  for (std::size_t first = 0; first < mesh.vertex_count(); first += chunk) {
    const std::size_t count = std::min(chunk, mesh.vertex_count() - first);
    records.resize(count * record_bytes);
    std::byte* at = records.data();
    for (std::size_t v = first; v < first + count; ++v) {
      for (int k = 0; k < 3; ++k) put(at, mesh.vertices[3 * v + k]);
      if (!mesh.normals.empty())
        for (int k = 0; k < 3; ++k) put(at, mesh.normals[3 * v + k]);
      for (const MeshAttribute& a : mesh.attributes)
        for (std::size_t k = 0; k < std::size_t(a.components); ++k) {
          const double value = a.values[v * std::size_t(a.components) + k];
          if (a.float32)
            put(at, static_cast<float>(value));
          else
            put(at, value);
        }
    }
    out.append(records.data(), records.size());
  }
  std::vector<std::byte> record(13);
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    record[0] = std::byte{3};
    std::int32_t v[3];
    for (int k = 0; k < 3; ++k) v[k] = static_cast<std::int32_t>(mesh.triangles[3 * t + k]);
    std::memcpy(record.data() + 1, v, 12);
    to_from_host(record.data() + 1, 3, 4, ByteOrder::little);
    out.append(record.data(), record.size());
  }
}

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
    out.append(fmt::format("SCALARS {} {} 1\nLOOKUP_TABLE default\n", word(scalars->name), type(*scalars)));
    append_attribute(out, *scalars, ByteOrder::big);
    out.append("\n");
  }
  if (vectors) {
    out.append(fmt::format("VECTORS {} {}\n", word(vectors->name), type(*vectors)));
    append_attribute(out, *vectors, ByteOrder::big);
    out.append("\n");
  }
  if (field.empty()) return;
  out.append(fmt::format("FIELD FieldData {}\n", field.size()));
  for (const MeshAttribute* a : field) {
    out.append(fmt::format("{} {} {} {}\n", word(a->name), a->components, mesh.vertex_count(), type(*a)));
    append_attribute(out, *a, ByteOrder::big);
    out.append("\n");
  }
}

// UNSTRUCTURED_GRID of triangle cells (VTK_TRIANGLE = 5), not POLYDATA: meshio reads no other legacy
// data set (POLYDATA is refused as a whole), while VTK and ParaView read both.
void write_vtk(AtomicFile& out, const SurfaceMesh& mesh) {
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

// Normals as "vn" lines, one per vertex, and faces "f a//a b//b c//c"; OBJ has no place for other
// per-vertex arrays.
void write_obj(AtomicFile& out, const SurfaceMesh& mesh) {
  out.append("# written by brink\n");
  const bool normals = !mesh.normals.empty();
  std::string text;
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    text +=
        fmt::format("v {} {} {}\n", mesh.vertices[3 * v], mesh.vertices[3 * v + 1], mesh.vertices[3 * v + 2]);
    if (text.size() > (1 << 16)) out.append(text), text.clear();
  }
  for (std::size_t v = 0; normals && v < mesh.vertex_count(); ++v) {
    text +=
        fmt::format("vn {} {} {}\n", mesh.normals[3 * v], mesh.normals[3 * v + 1], mesh.normals[3 * v + 2]);
    if (text.size() > (1 << 16)) out.append(text), text.clear();
  }
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const std::uint32_t a = mesh.triangles[3 * t] + 1, b = mesh.triangles[3 * t + 1] + 1,
                        c = mesh.triangles[3 * t + 2] + 1;
    text += normals ? fmt::format("f {0}//{0} {1}//{1} {2}//{2}\n", a, b, c)
                    : fmt::format("f {} {} {}\n", a, b, c);
    if (text.size() > (1 << 16)) out.append(text), text.clear();
  }
  out.append(text);
}

void write_stl(AtomicFile& out, const SurfaceMesh& mesh) {
  char header[80] = {};
  std::snprintf(header, sizeof header, "binary STL written by brink");
  out.append(header, sizeof header);
  std::uint32_t count = static_cast<std::uint32_t>(mesh.triangle_count());
  to_from_host(reinterpret_cast<std::byte*>(&count), 1, 4, ByteOrder::little);
  out.append(&count, sizeof count);
  std::vector<std::byte> record(50);
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const double* p[3];
    for (int k = 0; k < 3; ++k) p[k] = &mesh.vertices[3 * std::size_t(mesh.triangles[3 * t + k])];
    double u[3], w[3];
    for (int k = 0; k < 3; ++k) u[k] = p[1][k] - p[0][k], w[k] = p[2][k] - p[0][k];
    double n[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    float f[12];
    for (int k = 0; k < 3; ++k) f[k] = len > 0 ? static_cast<float>(n[k] / len) : 0.0f;
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) f[3 + 3 * c + k] = static_cast<float>(p[c][k]);
    std::memcpy(record.data(), f, 48);
    to_from_host(record.data(), 12, 4, ByteOrder::little);
    out.append(record.data(), record.size());  // the last two bytes: attribute count 0
  }
}

}  // namespace

std::string mesh_format_of(const std::filesystem::path& path) {
  const FileFormat* f = format_of(path);
  return f ? std::string(f->mesh_as) : std::string();
}

bool mesh_format_holds(std::string_view format, MeshData data) {
  for (const FileFormat& f : file_formats())
    if (f.mesh_as == format) return data == MeshData::normals ? f.mesh_normals : f.mesh_attributes;
  return false;
}

void write_mesh(const std::filesystem::path& path, const SurfaceMesh& mesh, std::string_view format) {
  const std::string chosen = format.empty() ? mesh_format_of(path) : std::string(format);
  const std::vector<std::string> known = format_names(&FileFormat::mesh_as);
  if (std::find(known.begin(), known.end(), chosen) == known.end())
    throw InputError(fmt::format("{}: unknown mesh format '{}' (expected {})", path.string(),
                                 format.empty() ? lower_extension(path) : std::string(format),
                                 extensions_for(&FileFormat::mesh_as, ", ")));
  for (const std::uint32_t v : mesh.triangles)
    if (v >= mesh.vertex_count())
      throw InputError(
          fmt::format("{}: a triangle names vertex {} of {}", path.string(), v, mesh.vertex_count()));
  check_mesh_arrays(path, mesh);
  if (!mesh.attributes.empty() && !mesh_format_holds(chosen, MeshData::attributes))
    throw InputError(fmt::format("{}: {} cannot hold vertex attributes ('{}'): write {}", path.string(),
                                 chosen == "obj" ? "OBJ" : "STL", mesh.attributes.front().name,
                                 alternatives(extensions_holding(&FileFormat::mesh_attributes))));
  AtomicFile out(path);
  if (chosen == "ply") write_ply(out, mesh);
  if (chosen == "vtk") write_vtk(out, mesh);
  if (chosen == "vtp") write_mesh_vtp(out, mesh);
  if (chosen == "obj") write_obj(out, mesh);
  if (chosen == "stl") write_stl(out, mesh);
  out.commit();
}

}  // namespace brink::io
