// VTK output: legacy BINARY (big-endian) UNSTRUCTURED_GRID, POINTS double, one VERTEX cell per point so
// ParaView draws them, and POINT_DATA with every attribute and each label column. UNSTRUCTURED_GRID
// rather than POLYDATA because meshio reads no other legacy data set; VTK and ParaView read both.
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "io/core/atomic_file.hpp"
#include "io/core/byte_order.hpp"
#include "io/core/io_error.hpp"
#include "io/core/write_plan.hpp"
#include "io/formats.hpp"
#include "io/formats/vtk/vtk_types.hpp"

namespace brink::io {

namespace {

// Legacy names are single words; the VTK writer encodes other characters as %XX, and so do we.
std::string vtk_name(std::string_view name) {
  std::string out;
  for (const char c : name) {
    const auto u = static_cast<unsigned char>(c);
    if (u <= ' ' || u == '%' || u >= 127) {
      out += fmt::format("%{:02X}", u);
    } else {
      out.push_back(c);
    }
  }
  return out.empty() ? "attribute" : out;
}

// Streams one data block in big-endian order, a chunk of rows at a time, and ends it with a newline.
class BlockWriter {
 public:
  explicit BlockWriter(AtomicFile& out) : out_(out) {}

  void attribute(const Attribute& attribute, const std::vector<std::size_t>& rows) {
    const std::size_t width = scalar_size(attribute.type);
    const std::size_t scalars = static_cast<std::size_t>(attribute.components);
    for (std::size_t first = 0; first < rows.size(); first += rows_per_chunk) {
      const std::size_t count = std::min(rows_per_chunk, rows.size() - first);
      buffer_.resize(count * attribute.value_bytes());
      gather_rows(attribute, {rows.data() + first, count}, buffer_.data());
      to_from_host(buffer_.data(), count * scalars, width, ByteOrder::big);
      out_.append(buffer_.data(), buffer_.size());
    }
    out_.append("\n");
  }

  void label(const LabelColumn& label, const std::vector<std::size_t>& rows) {
    for (std::size_t first = 0; first < rows.size(); first += rows_per_chunk) {
      const std::size_t count = std::min(rows_per_chunk, rows.size() - first);
      buffer_.resize(count);
      for (std::size_t r = 0; r < count; ++r)
        buffer_[r] = static_cast<std::byte>(label.values[rows[first + r]]);
      out_.append(buffer_.data(), buffer_.size());
    }
    out_.append("\n");
  }

  void points(const ParticleData& data, const std::vector<std::size_t>& rows) {
    const std::size_t dim = static_cast<std::size_t>(data.dim);
    for (std::size_t first = 0; first < rows.size(); first += rows_per_chunk) {
      const std::size_t count = std::min(rows_per_chunk, rows.size() - first);
      buffer_.assign(count * 3 * sizeof(double), std::byte{0});  // z stays 0 for 2-D data
      for (std::size_t r = 0; r < count; ++r)
        std::memcpy(buffer_.data() + r * 3 * sizeof(double), data.coordinates.data() + rows[first + r] * dim,
                    dim * sizeof(double));
      to_from_host(buffer_.data(), count * 3, sizeof(double), ByteOrder::big);
      out_.append(buffer_.data(), buffer_.size());
    }
    out_.append("\n");
  }

  // n copies of one big-endian int32 (CELL_TYPES: VTK_VERTEX = 1).
  void repeated(std::size_t n, std::int32_t value) {
    for (std::size_t first = 0; first < n; first += rows_per_chunk) {
      const std::size_t count = std::min(rows_per_chunk, n - first);
      buffer_.resize(count * sizeof value);
      for (std::size_t r = 0; r < count; ++r)
        std::memcpy(buffer_.data() + r * sizeof value, &value, sizeof value);
      to_from_host(buffer_.data(), count, sizeof value, ByteOrder::big);
      out_.append(buffer_.data(), buffer_.size());
    }
    out_.append("\n");
  }

  void vertices(std::size_t n) {
    for (std::size_t first = 0; first < n; first += rows_per_chunk) {
      const std::size_t count = std::min(rows_per_chunk, n - first);
      buffer_.resize(count * 2 * sizeof(std::int32_t));
      for (std::size_t r = 0; r < count; ++r) {
        const std::int32_t cell[2] = {1, static_cast<std::int32_t>(first + r)};
        std::memcpy(buffer_.data() + r * sizeof cell, cell, sizeof cell);
      }
      to_from_host(buffer_.data(), count * 2, sizeof(std::int32_t), ByteOrder::big);
      out_.append(buffer_.data(), buffer_.size());
    }
    out_.append("\n");
  }

 private:
  AtomicFile& out_;
  std::vector<std::byte> buffer_;
};

// The keyword line an attribute gets, or "" for one that belongs in a FIELD block.
std::string array_line(const Attribute& attribute, const std::string& name) {
  const std::string type(vtk_type_name(attribute.type));
  if (attribute.components == 1) return "SCALARS " + name + " " + type + " 1\nLOOKUP_TABLE default\n";
  // Normals as VECTORS too: meshio reads no NORMALS section (it refuses the whole file), and
  // ParaView's Glyph orients by the active vectors, so they are what a user wants there anyway.
  if (attribute.components == 3 &&
      (attribute.role == AttributeRole::vectors || attribute.role == AttributeRole::normals))
    return "VECTORS " + name + " " + type + "\n";
  if (attribute.components == 9 && attribute.role == AttributeRole::tensors)
    return "TENSORS " + name + " " + type + "\n";
  return "";
}

std::string title(const ParticleData& data) {
  std::string line = "brink particles";
  if (!data.source.empty()) line += " from " + data.source.filename().string();
  for (char& c : line)
    if (c == '\n' || c == '\r') c = ' ';
  return line.substr(0, 250);
}

}  // namespace

void write_vtk(AtomicFile& out, const WritePlan& plan) {
  const ParticleData& data = *plan.data;
  const std::size_t n = plan.rows.size();
  if (n > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max() / 2))
    throw_input(out.target(), "{} particles are too many for legacy VTK's 32-bit cell arrays", n);

  BlockWriter block(out);
  out.append("# vtk DataFile Version 3.0\n" + title(data) + "\nBINARY\nDATASET UNSTRUCTURED_GRID\n");
  if (data.time) {  // where VTK's own writer puts it; ParaView reads it as the frame's time
    std::byte value[sizeof(double)];
    std::memcpy(value, &*data.time, sizeof value);
    to_from_host(value, 1, sizeof value, ByteOrder::big);
    out.append("FIELD FieldData 1\nTimeValue 1 1 double\n");
    out.append(value, sizeof value);
    out.append("\n");
  }
  out.append(fmt::format("POINTS {} double\n", n));
  block.points(data, plan.rows);
  if (n == 0) return;
  out.append(fmt::format("CELLS {} {}\n", n, 2 * n));
  block.vertices(n);
  out.append(fmt::format("CELL_TYPES {}\n", n));
  block.repeated(n, 1);
  out.append(fmt::format("POINT_DATA {}\n", n));

  const std::vector<PlannedAttribute>& attributes = plan.attributes;
  for (std::size_t a = 0; a < attributes.size();) {
    const std::string line = array_line(*attributes[a].attribute, vtk_name(attributes[a].name));
    if (!line.empty()) {
      out.append(line);
      block.attribute(*attributes[a].attribute, plan.rows);
      ++a;
      continue;
    }
    // A run of multi-component arrays shares one FIELD block, keeping the attribute order.
    std::size_t end = a;
    while (end < attributes.size() && array_line(*attributes[end].attribute, "").empty()) ++end;
    out.append(fmt::format("FIELD FieldData {}\n", end - a));
    for (; a < end; ++a) {
      const Attribute& attribute = *attributes[a].attribute;
      out.append(fmt::format("{} {} {} {}\n", vtk_name(attributes[a].name), attribute.components, n,
                             vtk_type_name(attribute.type)));
      block.attribute(attribute, plan.rows);
    }
  }
  for (const LabelColumn& label : plan.labels) {
    out.append("SCALARS " + vtk_name(label.name) + " unsigned_char 1\nLOOKUP_TABLE default\n");
    block.label(label, plan.rows);
  }
}

}  // namespace brink::io
