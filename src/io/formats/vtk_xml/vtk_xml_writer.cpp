#include "io/formats/vtk_xml/vtk_xml_writer.hpp"

#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <functional>

#include "io/core/atomic_file.hpp"
#include "io/core/byte_order.hpp"
#include "io/core/huge_pages.hpp"
#include "io/core/io_error.hpp"
#include "io/formats.hpp"
#include "io/formats/vtk/vtk_types.hpp"
#include "io/formats/vtk_xml/vtk_xml_head.hpp"
#include "validation/team.hpp"

namespace brink::io {

namespace {

// Uncompressed bytes per zlib block: large enough that the header stays short, small enough that
// the blocks of one array compress in parallel.
constexpr std::size_t zlib_block = std::size_t{1} << 18;
// Level 1: several times faster than zlib's default for under 10 % more bytes on particle data.
constexpr int zlib_level = 1;

// One DataArray of the appended section: its XML attributes and how to fill its rows.
struct Block {
  std::string attributes;  // type="..." Name="..." NumberOfComponents="..."
  std::size_t row_bytes = 0;
  std::size_t rows = 0;
  std::function<void(std::size_t first, std::size_t count, std::byte* out)> fill;  // host byte order
  std::vector<std::byte> encoded;  // zlib: header + compressed blocks
  std::size_t size() const {
    return encoded.empty() ? sizeof(std::uint64_t) + rows * row_bytes : encoded.size();
  }
};

std::string array_attributes(AttributeType type, std::string_view name, int components) {
  std::string s = fmt::format("type=\"{}\" Name=\"{}\"", vtk_xml_type_name(type), xml_escape(name));
  if (components != 1) s += fmt::format(" NumberOfComponents=\"{}\"", components);
  return s;
}

// Compresses the whole array in blocks of zlib_block bytes, in parallel, into VTK's block layout:
// [blocks, block size, last block size, compressed size of each block], then the blocks.
void compress(Block& block, const std::filesystem::path& target) {
  const std::size_t total = block.rows * block.row_bytes;
  std::vector<std::byte> raw;
  resize_huge(raw, total);
  const std::size_t rows = chunk_rows(block.row_bytes, block.rows);
  for (std::size_t first = 0; first < block.rows; first += rows)
    block.fill(first, std::min(rows, block.rows - first), raw.data() + first * block.row_bytes);

  const std::size_t blocks = (total + zlib_block - 1) / zlib_block;
  std::vector<std::vector<std::byte>> packed(blocks);
  bool failed = false;
#pragma omp parallel for num_threads(team_size(0)) schedule(dynamic, 1) if (blocks >= 4)
  for (long long b = 0; b < static_cast<long long>(blocks); ++b) {
    const std::size_t begin = static_cast<std::size_t>(b) * zlib_block;
    const std::size_t size = std::min(zlib_block, total - begin);
    uLongf length = compressBound(static_cast<uLong>(size));
    packed[b].resize(length);
    if (compress2(reinterpret_cast<Bytef*>(packed[b].data()), &length,
                  reinterpret_cast<const Bytef*>(raw.data() + begin), static_cast<uLong>(size),
                  zlib_level) != Z_OK)
      failed = true;
    packed[b].resize(length);
  }
  if (failed) throw_internal(target, "zlib could not compress an array (out of memory?)");

  std::vector<std::uint64_t> header = {blocks, zlib_block, total % zlib_block};
  for (const auto& p : packed) header.push_back(p.size());
  std::size_t bytes = header.size() * sizeof(std::uint64_t);
  for (const auto& p : packed) bytes += p.size();
  block.encoded.reserve(bytes);
  const auto* h = reinterpret_cast<const std::byte*>(header.data());
  block.encoded.insert(block.encoded.end(), h, h + header.size() * sizeof(std::uint64_t));
  for (const auto& p : packed) block.encoded.insert(block.encoded.end(), p.begin(), p.end());
}

void append_raw(AtomicFile& out, const Block& block, std::vector<std::byte>& buffer) {
  const std::uint64_t size = block.rows * block.row_bytes;
  out.append(&size, sizeof size);
  const std::size_t rows = chunk_rows(block.row_bytes, block.rows);
  for (std::size_t first = 0; first < block.rows; first += rows) {
    const std::size_t count = std::min(rows, block.rows - first);
    buffer.resize(count * block.row_bytes);
    block.fill(first, count, buffer.data());
    out.append(buffer.data(), buffer.size());
  }
}

std::string data_array_tags(std::vector<Block>& blocks, std::size_t from, std::size_t to, std::size_t& offset,
                            std::string_view indent) {
  std::string s;
  for (std::size_t b = from; b < to; ++b) {
    s += fmt::format("{}<DataArray {} format=\"appended\" offset=\"{}\"/>\n", indent, blocks[b].attributes,
                     offset);
    offset += blocks[b].size();
  }
  return s;
}

}  // namespace

std::string xml_escape(std::string_view text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        // Control characters are not allowed in XML 1.0 at all.
        if (static_cast<unsigned char>(c) < 0x20)
          out += fmt::format("%{:02X}", static_cast<unsigned char>(c));
        else
          out.push_back(c);
    }
  }
  return out;
}

std::vector<VtkXmlArray> vtk_xml_point_arrays(const WritePlan& plan) {
  std::vector<VtkXmlArray> arrays;
  for (const PlannedAttribute& a : plan.attributes)
    arrays.push_back({a.name, a.attribute->type, a.attribute->components});
  for (const LabelColumn& label : plan.labels) arrays.push_back({label.name, AttributeType::uint8, 1});
  return arrays;
}

void write_vtk_xml(AtomicFile& out, const WritePlan& plan, VtkXmlKind kind, bool zlib) {
  const ParticleData& data = *plan.data;
  const std::vector<std::size_t>& rows = plan.rows;
  const std::size_t n = rows.size();
  std::vector<Block> blocks;

  // PointData: attributes, then labels.
  std::string active;
  for (const PlannedAttribute& planned : plan.attributes) {
    const Attribute& attribute = *planned.attribute;
    if (attribute.role == AttributeRole::vectors && attribute.components == 3)
      active += fmt::format(" Vectors=\"{}\"", xml_escape(planned.name));
    if (attribute.role == AttributeRole::normals && attribute.components == 3)
      active += fmt::format(" Normals=\"{}\"", xml_escape(planned.name));
    blocks.push_back({array_attributes(attribute.type, planned.name, attribute.components),
                      attribute.value_bytes(),
                      n,
                      [&attribute, &rows](std::size_t first, std::size_t count, std::byte* to) {
                        gather_rows(attribute, {rows.data() + first, count}, to);
                      },
                      {}});
  }
  for (const LabelColumn& label : plan.labels)
    blocks.push_back({array_attributes(AttributeType::uint8, label.name, 1),
                      1,
                      n,
                      [&label, &rows](std::size_t first, std::size_t count, std::byte* to) {
                        for (std::size_t r = 0; r < count; ++r)
                          to[r] = static_cast<std::byte>(label.values[rows[first + r]]);
                      },
                      {}});
  if (!plan.labels.empty())
    active = fmt::format(" Scalars=\"{}\"", xml_escape(plan.labels.front().name)) + active;
  const std::size_t point_data_end = blocks.size();

  const auto dim = static_cast<std::size_t>(data.dim);
  blocks.push_back({"type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\"",
                    3 * sizeof(double),
                    n,
                    [&data, &rows, dim](std::size_t first, std::size_t count, std::byte* to) {
                      std::memset(to, 0, count * 3 * sizeof(double));  // z = 0 for 2-D data
                      for (std::size_t r = 0; r < count; ++r)
                        std::memcpy(to + r * 3 * sizeof(double),
                                    data.coordinates.data() + rows[first + r] * dim, dim * sizeof(double));
                    },
                    {}});
  // One cell of one point each: connectivity i, offsets i + 1, and for .vtu the type VTK_VERTEX (1).
  auto counting = [](std::int64_t start) {
    return [start](std::size_t first, std::size_t count, std::byte* to) {
      for (std::size_t r = 0; r < count; ++r) {
        const std::int64_t v = start + static_cast<std::int64_t>(first + r);
        std::memcpy(to + r * sizeof v, &v, sizeof v);
      }
    };
  };
  blocks.push_back({"type=\"Int64\" Name=\"connectivity\"", sizeof(std::int64_t), n, counting(0), {}});
  blocks.push_back({"type=\"Int64\" Name=\"offsets\"", sizeof(std::int64_t), n, counting(1), {}});
  if (kind == VtkXmlKind::unstructured_grid)
    blocks.push_back({"type=\"UInt8\" Name=\"types\"",
                      1,
                      n,
                      [](std::size_t, std::size_t count, std::byte* to) { std::memset(to, 1, count); },
                      {}});

  if (zlib)
    for (Block& block : blocks) compress(block, out.target());

  const bool grid = kind == VtkXmlKind::unstructured_grid;
  const char* type = grid ? "UnstructuredGrid" : "PolyData";
  std::string s = fmt::format(
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"{}\" version=\"1.0\" byte_order=\"{}\" "
      "header_type=\"UInt64\"{}>\n"
      "  <{}>\n",
      type, host_byte_order() == ByteOrder::little ? "LittleEndian" : "BigEndian",
      zlib ? " compressor=\"vtkZLibDataCompressor\"" : "", type);
  if (data.time || data.dim == 2) {
    s += "    <FieldData>\n";
    if (data.time)
      s += fmt::format(
          "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
          "format=\"ascii\">{}</DataArray>\n",
          *data.time);
    if (data.dim == 2)  // read back as 2-D (vtk_xml_head.hpp)
      s += fmt::format(
          "      <DataArray type=\"UInt8\" Name=\"{}\" NumberOfTuples=\"1\" format=\"ascii\">2</DataArray>\n",
          kVtkXmlDimension);
    s += "    </FieldData>\n";
  }
  s += grid ? fmt::format("    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", n, n)
            : fmt::format(
                  "    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\" NumberOfLines=\"0\" "
                  "NumberOfStrips=\"0\" "
                  "NumberOfPolys=\"0\">\n",
                  n, n);
  std::size_t offset = 0;
  s += fmt::format("      <PointData{}>\n", active);
  s += data_array_tags(blocks, 0, point_data_end, offset, "        ");
  s += "      </PointData>\n      <Points>\n";
  s += data_array_tags(blocks, point_data_end, point_data_end + 1, offset, "        ");
  s += fmt::format("      </Points>\n      <{}>\n", grid ? "Cells" : "Verts");
  s += data_array_tags(blocks, point_data_end + 1, blocks.size(), offset, "        ");
  s += fmt::format("      </{}>\n    </Piece>\n  </{}>\n  <AppendedData encoding=\"raw\">\n   _",
                   grid ? "Cells" : "Verts", type);
  out.append(s);

  std::vector<std::byte> buffer;
  for (const Block& block : blocks) {
    if (zlib) {
      out.append(block.encoded.data(), block.encoded.size());
    } else {
      append_raw(out, block, buffer);
    }
  }
  out.append("\n  </AppendedData>\n</VTKFile>\n");
}

void write_vtu(AtomicFile& out, const WritePlan& plan, bool zlib) {
  write_vtk_xml(out, plan, VtkXmlKind::unstructured_grid, zlib);
}
void write_vtp(AtomicFile& out, const WritePlan& plan, bool zlib) {
  write_vtk_xml(out, plan, VtkXmlKind::poly_data, zlib);
}

}  // namespace brink::io
