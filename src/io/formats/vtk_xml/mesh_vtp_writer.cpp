// A surface mesh as VTK XML PolyData (.vtp), the format ParaView opens with its arrays and normals.
#include <fmt/format.h>

#include "brink/surface.hpp"
#include "io/core/atomic_file.hpp"
#include "io/core/mesh_arrays.hpp"
#include "io/formats.hpp"
#include "io/formats/vtk_xml/vtk_xml_writer.hpp"

namespace brink::io {

void write_mesh_vtp(AtomicFile& out, const SurfaceMesh& mesh) {
  const std::size_t v = mesh.vertex_count(), t = mesh.triangle_count();
  // Appended arrays in this order, each a UInt64 byte count then the bytes.
  std::uint64_t offset = 0;
  const auto tag = [&](std::string_view type, std::string_view name, int components, std::size_t bytes) {
    std::string s = fmt::format("<DataArray type=\"{}\"", type);
    if (!name.empty()) s += fmt::format(" Name=\"{}\"", xml_escape(name));
    if (components != 1) s += fmt::format(" NumberOfComponents=\"{}\"", components);
    s += fmt::format(" format=\"appended\" offset=\"{}\"/>\n", offset);
    offset += sizeof(std::uint64_t) + bytes;
    return s;
  };
  std::string head = fmt::format(
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n<PolyData>\n<Piece NumberOfPoints=\"{}\" NumberOfVerts=\"0\" "
      "NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"{}\">\n",
      v, t);
  head += mesh.normals.empty() ? "<PointData>\n" : "<PointData Normals=\"Normals\">\n";
  if (!mesh.normals.empty()) head += tag("Float64", "Normals", 3, 8 * 3 * v);
  for (const MeshAttribute& a : mesh.attributes)
    head +=
        tag(a.float32 ? "Float32" : "Float64", a.name, a.components, (a.float32 ? 4 : 8) * a.values.size());
  head += "</PointData>\n<Points>\n" + tag("Float64", "Points", 3, 8 * 3 * v) + "</Points>\n<Polys>\n";
  head += tag("Int64", "connectivity", 1, 8 * 3 * t);
  head += tag("Int64", "offsets", 1, 8 * t);
  head += "</Polys>\n</Piece>\n</PolyData>\n<AppendedData encoding=\"raw\">\n_";
  out.append(head);

  const auto size = [&](std::size_t bytes) {
    std::uint64_t n = bytes;
    auto* b = reinterpret_cast<std::byte*>(&n);
    to_from_host(b, 1, 8, ByteOrder::little);
    out.append(b, 8);
  };
  if (!mesh.normals.empty()) {
    size(8 * mesh.normals.size());
    append_doubles(out, mesh.normals.data(), mesh.normals.size(), ByteOrder::little);
  }
  for (const MeshAttribute& a : mesh.attributes) {
    size((a.float32 ? 4 : 8) * a.values.size());
    append_attribute(out, a, ByteOrder::little);
  }
  size(8 * mesh.vertices.size());
  append_doubles(out, mesh.vertices.data(), mesh.vertices.size(), ByteOrder::little);
  std::vector<std::int64_t> numbers(mesh.triangles.begin(), mesh.triangles.end());
  size(8 * numbers.size());
  append_int64(out, numbers.data(), numbers.size(), ByteOrder::little);
  numbers.resize(t);
  for (std::size_t i = 0; i < t; ++i) numbers[i] = static_cast<std::int64_t>(3 * (i + 1));
  size(8 * numbers.size());
  append_int64(out, numbers.data(), numbers.size(), ByteOrder::little);
  out.append("\n</AppendedData>\n</VTKFile>\n");
}

}  // namespace brink::io
