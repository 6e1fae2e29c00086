// A share of a binary PLY read by byte offsets: the share's vertices are fixed-size records at a
// known place in the file, so the share is itself a PLY (the header's vertex properties over the
// share's records) that the serial reader reads as it reads the whole file.
#include <cstring>
#include <string>

#include "io/core/file_range.hpp"
#include "io/core/io_error.hpp"
#include "io/formats.hpp"
#include "io/formats/ply/ply_header.hpp"
#include "io/partial_read.hpp"

namespace brink::io {
namespace {

// The header's bytes, up to and including the end_header line (or the whole file when it has none,
// for the header parser to report).
std::string header_bytes(const std::filesystem::path& path, const RangeFile& file) {
  if (file.size() == 0) throw_input(path, "empty file");
  std::string bytes;
  for (std::size_t want = 4096;; want *= 4) {
    const std::size_t have = bytes.size();
    const std::size_t take = std::min(want, file.size()) - have;
    bytes.resize(have + take);
    bytes.resize(have + file.read(have, take, bytes.data() + have));
    const std::size_t end = bytes.find("end_header", have > 16 ? have - 16 : 0);
    if (end != std::string::npos) {
      const std::size_t eol = bytes.find('\n', end);
      if (eol != std::string::npos) return bytes.substr(0, eol + 1);
    }
    if (bytes.size() == file.size()) return bytes;
  }
}

struct VertexLayout {
  PlyHeader header;
  std::size_t vertex = 0;  // the vertex element's index
  std::size_t offset = 0;  // its first byte in the file
};

std::optional<VertexLayout> vertex_layout(const std::filesystem::path& path, const RangeFile& file) {
  VertexLayout layout;
  layout.header = parse_ply_header(path, header_bytes(path, file));
  const PlyHeader& header = layout.header;
  if (header.ascii) return std::nullopt;
  std::size_t offset = header.body_offset;
  layout.vertex = header.elements.size();
  for (std::size_t e = 0; e < header.elements.size(); ++e) {
    const PlyElement& element = header.elements[e];
    if (element.name == "vertex") {
      layout.vertex = e;
      break;
    }
    if (element.has_lists()) return std::nullopt;
    offset += element.count * element.record_bytes();
  }
  if (layout.vertex == header.elements.size()) throw_input(path, "header: no 'vertex' element");
  const PlyElement& vertices = header.elements[layout.vertex];
  if (vertices.has_lists() || vertices.record_bytes() == 0) return std::nullopt;
  if (vertices.count == 0) throw_input(path, "no particles (element 'vertex' has 0 entries)");
  const std::size_t record = vertices.record_bytes();
  if (offset > file.size() || (file.size() - offset) / record < vertices.count)
    throw_input(path, "vertex {}: unexpected end of file (truncated binary data)",
                offset > file.size() ? 0 : (file.size() - offset) / record);
  layout.offset = offset;
  return layout;
}

// The header of a PLY holding only `count` of the file's vertices.
std::string share_header(const PlyHeader& header, const PlyElement& vertices, std::size_t count) {
  std::string s = "ply\nformat ";
  s += header.byte_order == ByteOrder::little ? "binary_little_endian 1.0\n" : "binary_big_endian 1.0\n";
  if (header.brink_2d) s += "comment " + std::string(kPly2dComment) + "\n";
  s += "element vertex " + std::to_string(count) + "\n";
  for (const PlyProperty& property : vertices.properties)
    s += "property " + std::string(ply_type_name(property.type)) + " " + property.name + "\n";
  return s + "end_header\n";
}

}  // namespace

std::optional<std::size_t> ply_vertex_range_count(const std::filesystem::path& path) {
  const RangeFile file(path);
  const auto layout = vertex_layout(path, file);
  if (!layout) return std::nullopt;
  return layout->header.elements[layout->vertex].count;
}

ParticleData read_ply_vertex_range(const std::filesystem::path& path, std::size_t begin, std::size_t end,
                                   const ReadOptions& options) {
  const RangeFile file(path);
  const auto layout = vertex_layout(path, file);
  if (!layout) throw_internal(path, "not a PLY that can be read by vertex ranges");
  const PlyElement& vertices = layout->header.elements[layout->vertex];
  if (begin >= end || end > vertices.count)
    throw_internal(path, "vertex range {}..{} outside the file's {} vertices", begin, end, vertices.count);
  const std::size_t record = vertices.record_bytes(), count = end - begin;
  const std::string header = share_header(layout->header, vertices, count);
  const std::size_t size = header.size() + count * record;
  const PageBuffer bytes(size);
  std::memcpy(bytes.data(), header.data(), header.size());
  if (file.read(layout->offset + begin * record, count * record, bytes.data() + header.size()) !=
      count * record)
    throw_input(path, "vertex {}: unexpected end of file (the file shrank while being read)", begin);
  return read_ply(path, std::string_view(bytes.data(), size), options, begin);
}

}  // namespace brink::io
