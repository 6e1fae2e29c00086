// PLY output: binary little endian, positions as double (2-D data with z = 0: vtkPLYReader, and so
// ParaView, crashes on a vertex without z, and meshio refuses one), every attribute in its own type
// (64-bit integers, which PLY lacks, as double), multi-component attributes as a_0 a_1 ..., labels as
// uint8, and on request the first label as vertex colours.
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <set>
#include <string>
#include <vector>

#include "io/core/atomic_file.hpp"
#include "io/core/byte_order.hpp"
#include "io/core/io_error.hpp"
#include "io/core/write_plan.hpp"
#include "io/formats.hpp"
#include "io/formats/ply/ply_header.hpp"

namespace brink::io {

namespace {

// PLY names are single words.
std::string ply_name(std::string_view name) {
  std::string out(name);
  for (char& c : out)
    if (static_cast<unsigned char>(c) <= ' ' || c == 127) c = '_';
  return out;
}

bool widened(AttributeType type) {
  return type == AttributeType::int64 || type == AttributeType::uint64;
}

std::size_t written_bytes(const Attribute& attribute) {
  return (widened(attribute.type) ? sizeof(double) : scalar_size(attribute.type)) *
         static_cast<std::size_t>(attribute.components);
}

bool is_colour(std::string_view name) {
  return name == "red" || name == "green" || name == "blue";
}

// The colour of a label value: 0 grey, 1 red, 2 blue, anything larger orange.
std::array<std::uint8_t, 3> label_colour(std::uint8_t value) {
  switch (value) {
    case 0:
      return {190, 190, 190};
    case 1:
      return {215, 25, 28};
    case 2:
      return {44, 123, 182};
    default:
      return {253, 174, 97};
  }
}

std::string header(const WritePlan& plan, bool colours) {
  const ParticleData& data = *plan.data;
  std::string text = "ply\nformat binary_little_endian 1.0\ncomment written by brink\n";
  if (data.dim == 2) text += "comment " + std::string(kPly2dComment) + "\n";
  text += "element vertex " + std::to_string(plan.rows.size()) + "\n";
  text += "property double x\nproperty double y\nproperty double z\n";
  // Columns "a b" and "a_b" both became "a_b": two properties of one name, which readers resolve to
  // the first (issue 27). A name already taken gets the first free suffix _1, _2 ...
  std::set<std::string> taken = {"x", "y", "z"};
  if (colours) taken.insert({"red", "green", "blue"});
  const auto property = [&](const std::string& type, const std::string& wanted) {
    std::string name = wanted;
    for (int n = 1; !taken.insert(name).second; ++n) name = wanted + "_" + std::to_string(n);
    text += "property " + type + " " + name + "\n";
  };
  for (const PlannedAttribute& planned : plan.attributes) {
    if (colours && is_colour(planned.name)) continue;
    const Attribute& attribute = *planned.attribute;
    const std::string type(ply_type_name(attribute.type));
    const std::string name = ply_name(planned.name);
    if (attribute.components == 1) {
      property(type, name);
    } else {
      for (int c = 0; c < attribute.components; ++c) property(type, name + "_" + std::to_string(c));
    }
  }
  for (const LabelColumn& label : plan.labels) property("uint8", ply_name(label.name));
  if (colours) text += "property uint8 red\nproperty uint8 green\nproperty uint8 blue\n";
  return text + "end_header\n";
}

// The values of a 64-bit integer column as doubles, in place of the integers.
void widen_to_double(AttributeType type, std::vector<std::byte>& column) {
  const std::size_t n = column.size() / 8;
  for (std::size_t i = 0; i < n; ++i) {
    std::byte* at = column.data() + i * 8;
    double value;
    if (type == AttributeType::int64) {
      std::int64_t v;
      std::memcpy(&v, at, 8);
      value = static_cast<double>(v);
    } else {
      std::uint64_t v;
      std::memcpy(&v, at, 8);
      value = static_cast<double>(v);
    }
    std::memcpy(at, &value, 8);
  }
}

// Copies `count` fields of `width` bytes (each `scalars` values) from a packed column into the records.
void scatter(const std::byte* column, std::size_t count, std::size_t width, std::size_t scalars,
             std::byte* records, std::size_t record) {
  for (std::size_t r = 0; r < count; ++r) {
    std::byte* at = records + r * record;
    std::memcpy(at, column + r * width, width);
    to_from_host(at, scalars, width / scalars, ByteOrder::little);
  }
}

}  // namespace

void write_ply(AtomicFile& out, const WritePlan& plan, bool label_colours) {
  if (label_colours && plan.labels.empty())
    throw_input(out.target(), "label colours asked for, but there is no label column");
  out.append(header(plan, label_colours));
  const ParticleData& data = *plan.data;
  const std::size_t dim = static_cast<std::size_t>(data.dim);
  std::vector<const PlannedAttribute*> attributes;
  for (const PlannedAttribute& planned : plan.attributes)
    if (!label_colours || !is_colour(planned.name)) attributes.push_back(&planned);

  std::size_t record = 3 * sizeof(double) + plan.labels.size() + (label_colours ? 3 : 0);
  for (const PlannedAttribute* planned : attributes) record += written_bytes(*planned->attribute);

  const std::size_t per_chunk = chunk_rows(record, plan.rows.size());
  std::vector<std::byte> chunk(record * per_chunk);
  std::vector<std::byte> column;
  for (std::size_t first = 0; first < plan.rows.size(); first += per_chunk) {
    const std::size_t count = std::min(per_chunk, plan.rows.size() - first);
    const std::span<const std::size_t> rows(plan.rows.data() + first, count);
    // Each column is gathered for the chunk's rows, then spread into the interleaved records.
    column.assign(count * 3 * sizeof(double), std::byte{0});  // z stays 0 for 2-D data
    for (std::size_t r = 0; r < count; ++r)
      std::memcpy(column.data() + r * 3 * sizeof(double), data.coordinates.data() + rows[r] * dim,
                  dim * sizeof(double));
    scatter(column.data(), count, 3 * sizeof(double), 3, chunk.data(), record);
    std::size_t offset = 3 * sizeof(double);
    for (const PlannedAttribute* planned : attributes) {
      const Attribute& attribute = *planned->attribute;
      column.resize(count * attribute.value_bytes());
      gather_rows(attribute, rows, column.data());
      if (widened(attribute.type)) widen_to_double(attribute.type, column);
      const std::size_t width = written_bytes(attribute);
      scatter(column.data(), count, width, static_cast<std::size_t>(attribute.components),
              chunk.data() + offset, record);
      offset += width;
    }
    for (const LabelColumn& label : plan.labels) {
      for (std::size_t r = 0; r < count; ++r)
        chunk[r * record + offset] = static_cast<std::byte>(label.values[rows[r]]);
      offset += 1;
    }
    if (label_colours) {
      for (std::size_t r = 0; r < count; ++r) {
        const auto rgb = label_colour(plan.labels[0].values[rows[r]]);
        std::memcpy(chunk.data() + r * record + offset, rgb.data(), 3);
      }
    }
    out.append(chunk.data(), count * record);
  }
}

}  // namespace brink::io
