// Surface meshes as Wavefront OBJ text: vertices, vertex normals, faces.
#include <fmt/format.h>

#include <cstdint>
#include <string>

#include "brink/surface.hpp"
#include "io/core/atomic_file.hpp"
#include "io/formats.hpp"

namespace brink::io {

// Normals as "vn" lines, one per vertex, and faces "f a//a b//b c//c"; OBJ has no place for other
// per-vertex arrays.
void write_mesh_obj(AtomicFile& out, const SurfaceMesh& mesh) {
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

}  // namespace brink::io
