// Surface meshes as binary little-endian PLY: vertices with their normals and attributes, then
// triangles.
#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include "brink/surface.hpp"
#include "io/core/atomic_file.hpp"
#include "io/core/byte_order.hpp"
#include "io/core/mesh_arrays.hpp"
#include "io/formats.hpp"

namespace brink::io {
namespace {

// One property per component: "a" for one, "a_0" ... "a_{k-1}" for k (brink's reader joins them).
std::string ply_properties(const SurfaceMesh& mesh) {
  std::string s;
  if (!mesh.normals.empty()) s += "property double nx\nproperty double ny\nproperty double nz\n";
  for (const MeshAttribute& a : mesh.attributes)
    for (int k = 0; k < a.components; ++k)
      s +=
          fmt::format("property {} {}\n", a.float32 ? "float" : "double",
                      a.components == 1 ? single_word(a.name) : fmt::format("{}_{}", single_word(a.name), k));
  return s;
}

}  // namespace

void write_mesh_ply(AtomicFile& out, const SurfaceMesh& mesh) {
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

}  // namespace brink::io
