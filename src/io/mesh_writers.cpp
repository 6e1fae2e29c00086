// write_mesh(): PLY, legacy VTK, OBJ and STL through an AtomicFile.
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <vector>

#include "brink/error.hpp"
#include "brink/formats.hpp"
#include "brink/mesh_io.hpp"
#include "io/atomic_file.hpp"
#include "io/byte_order.hpp"

namespace brink::io {
namespace {

// Appends `count` values of type T in the given byte order.
template <class T>
void append_values(AtomicFile& out, const T* values, std::size_t count, ByteOrder order) {
  constexpr std::size_t chunk = 1 << 14;
  std::vector<std::byte> buffer;
  for (std::size_t i = 0; i < count; i += chunk) {
    const std::size_t n = std::min(chunk, count - i);
    buffer.resize(n * sizeof(T));
    std::memcpy(buffer.data(), values + i, n * sizeof(T));
    to_from_host(buffer.data(), n, sizeof(T), order);
    out.append(buffer.data(), buffer.size());
  }
}

void write_ply(AtomicFile& out, const SurfaceMesh& mesh) {
  out.append(
      fmt::format("ply\nformat binary_little_endian 1.0\ncomment written by brink\nelement vertex {}\n"
                  "property double x\nproperty double y\nproperty double z\nelement face {}\n"
                  "property list uchar int vertex_indices\nend_header\n",
                  mesh.vertex_count(), mesh.triangle_count()));
  append_values(out, mesh.vertices.data(), mesh.vertices.size(), ByteOrder::little);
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

void write_vtk(AtomicFile& out, const SurfaceMesh& mesh) {
  out.append(
      fmt::format("# vtk DataFile Version 3.0\nsurface written by brink\nBINARY\nDATASET POLYDATA\n"
                  "POINTS {} double\n",
                  mesh.vertex_count()));
  append_values(out, mesh.vertices.data(), mesh.vertices.size(), ByteOrder::big);
  out.append(fmt::format("\nPOLYGONS {} {}\n", mesh.triangle_count(), 4 * mesh.triangle_count()));
  std::vector<std::int32_t> cells;
  cells.reserve(4 * mesh.triangle_count());
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    cells.push_back(3);
    for (int k = 0; k < 3; ++k) cells.push_back(static_cast<std::int32_t>(mesh.triangles[3 * t + k]));
  }
  append_values(out, cells.data(), cells.size(), ByteOrder::big);
  out.append("\n");
}

void write_obj(AtomicFile& out, const SurfaceMesh& mesh) {
  out.append("# written by brink\n");
  std::string text;
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    text +=
        fmt::format("v {} {} {}\n", mesh.vertices[3 * v], mesh.vertices[3 * v + 1], mesh.vertices[3 * v + 2]);
    if (text.size() > (1 << 16)) out.append(text), text.clear();
  }
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    text += fmt::format("f {} {} {}\n", mesh.triangles[3 * t] + 1, mesh.triangles[3 * t + 1] + 1,
                        mesh.triangles[3 * t + 2] + 1);
    if (text.size() > (1 << 16)) out.append(text), text.clear();
  }
  out.append(text);
}

void write_stl(AtomicFile& out, const SurfaceMesh& mesh) {
  char header[80] = {};
  std::snprintf(header, sizeof header, "binary STL written by brink");
  out.append(header, sizeof header);
  const auto count = static_cast<std::uint32_t>(mesh.triangle_count());
  append_values(out, &count, 1, ByteOrder::little);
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
  AtomicFile out(path);
  if (chosen == "ply") write_ply(out, mesh);
  if (chosen == "vtk") write_vtk(out, mesh);
  if (chosen == "obj") write_obj(out, mesh);
  if (chosen == "stl") write_stl(out, mesh);
  out.commit();
}

}  // namespace brink::io
