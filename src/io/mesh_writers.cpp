// write_mesh(): the mesh format from the path or the caller (the format table's mesh_as column), the
// mesh's arrays checked once, then that format's writer (src/io/formats/) through an AtomicFile.
#include <fmt/format.h>

#include <algorithm>
#include <string>
#include <vector>

#include "brink/error.hpp"
#include "brink/formats.hpp"
#include "brink/mesh_io.hpp"
#include "io/core/atomic_file.hpp"
#include "io/core/mesh_arrays.hpp"
#include "io/formats.hpp"

namespace brink::io {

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
  if (chosen == "ply") write_mesh_ply(out, mesh);
  if (chosen == "vtk") write_mesh_vtk(out, mesh);
  if (chosen == "vtp") write_mesh_vtp(out, mesh);
  if (chosen == "obj") write_mesh_obj(out, mesh);
  if (chosen == "stl") write_mesh_stl(out, mesh);
  out.commit();
}

}  // namespace brink::io
