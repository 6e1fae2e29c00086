// BGEO output (see bgeo_layout.hpp), plain or gzip: positions as float32 x y z w (z = 0 for 2-D data,
// w = 1), every attribute as 32-bit values (BGEO has no others) and each label as an int attribute.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "io/core/atomic_file.hpp"
#include "io/core/byte_order.hpp"
#include "io/core/gzip.hpp"
#include "io/core/io_error.hpp"
#include "io/core/write_plan.hpp"
#include "io/formats.hpp"
#include "io/formats/bgeo/bgeo_layout.hpp"

namespace brink::io {

namespace {

// How one attribute is stored: as float32 or as int32, and under which Houdini type.
struct Column {
  const Attribute* attribute = nullptr;  // null for a label
  std::size_t label = 0;
  std::string name;
  std::int32_t type = bgeo::kFloat;
  std::size_t size = 1;
};

bool fits_int32(const Attribute& attribute) {
  const std::size_t values = attribute.bytes.size() / scalar_size(attribute.type);
  for (std::size_t i = 0; i < values; ++i) {
    const double v =
        attribute.as_double(i / static_cast<std::size_t>(attribute.components),
                            static_cast<int>(i % static_cast<std::size_t>(attribute.components)));
    if (v < std::numeric_limits<std::int32_t>::min() || v > std::numeric_limits<std::int32_t>::max())
      return false;
  }
  return true;
}

std::int32_t houdini_type(const Attribute& attribute) {
  switch (attribute.type) {
    case AttributeType::int8:
    case AttributeType::uint8:
    case AttributeType::int16:
    case AttributeType::uint16:
    case AttributeType::int32:
      return bgeo::kInt;
    case AttributeType::uint32:
    case AttributeType::int64:
    case AttributeType::uint64:
      // Exact as int while every value fits; else as float, the nearest value BGEO can hold.
      return fits_int32(attribute) ? bgeo::kInt : bgeo::kFloat;
    case AttributeType::float32:
    case AttributeType::float64:
      break;
  }
  const bool vector = attribute.components == 3 &&
                      (attribute.role == AttributeRole::vectors || attribute.role == AttributeRole::normals);
  return vector ? bgeo::kVector : bgeo::kFloat;
}

std::vector<Column> columns_of(const std::filesystem::path& target, const WritePlan& plan) {
  std::vector<Column> columns;
  for (const PlannedAttribute& planned : plan.attributes) {
    const Attribute& attribute = *planned.attribute;
    if (attribute.components > 0xffff)
      throw_input(target, "attribute '{}': {} components, BGEO allows at most 65535", planned.name,
                  attribute.components);
    columns.push_back({&attribute, 0, planned.name, houdini_type(attribute),
                       static_cast<std::size_t>(attribute.components)});
  }
  for (std::size_t l = 0; l < plan.labels.size(); ++l)
    columns.push_back({nullptr, l, plan.labels[l].name, bgeo::kInt, 1});
  for (const Column& column : columns)
    if (column.name.size() > 0xffff)
      throw_input(target, "attribute name of {} bytes; BGEO allows at most 65535", column.name.size());
  return columns;
}

// Appends big-endian values to a byte string.
class BigEndian {
 public:
  template <typename T>
  void put(T value) {
    to_from_host(reinterpret_cast<std::byte*>(&value), 1, sizeof(T), ByteOrder::big);
    bytes.append(reinterpret_cast<const char*>(&value), sizeof(T));
  }
  void text(std::string_view s) {
    put(static_cast<std::uint16_t>(s.size()));
    bytes.append(s);
  }
  std::string bytes;
};

std::string header(const WritePlan& plan, const std::vector<Column>& columns) {
  BigEndian out;
  out.bytes.append(bgeo::kMagic, 4);
  out.bytes.push_back(bgeo::kVersionChar);
  out.put(bgeo::kVersion);
  out.put(static_cast<std::int32_t>(plan.rows.size()));
  for (int c = 0; c < 3; ++c) out.put(std::int32_t{0});  // primitives, point groups, primitive groups
  out.put(static_cast<std::int32_t>(columns.size()));
  for (int c = 0; c < 3; ++c) out.put(std::int32_t{0});  // vertex, primitive and detail attributes
  for (const Column& column : columns) {
    out.text(column.name);
    out.put(static_cast<std::uint16_t>(column.size));
    out.put(column.type);
    for (std::size_t k = 0; k < column.size; ++k) out.put(std::int32_t{0});  // the defaults
  }
  return out.bytes;
}

float to_float32(const std::filesystem::path& target, double value, std::size_t row, std::string_view what) {
  if (std::isfinite(value) && std::fabs(value) > static_cast<double>(std::numeric_limits<float>::max()))
    throw_input(target, "particle {}: {} = {} is beyond float32, which BGEO stores", row, what, value);
  return static_cast<float>(value);
}

template <typename Sink>
void write_records(Sink& sink, const std::filesystem::path& target, const WritePlan& plan,
                   const std::vector<Column>& columns) {
  const ParticleData& data = *plan.data;
  const std::size_t dim = static_cast<std::size_t>(data.dim);
  std::size_t values = 4;
  for (const Column& column : columns) values += column.size;
  const std::size_t record = 4 * values;
  const std::size_t per_chunk = chunk_rows(record, plan.rows.size());
  std::vector<std::uint32_t> chunk(values * per_chunk);
  for (std::size_t first = 0; first < plan.rows.size(); first += per_chunk) {
    const std::size_t count = std::min(per_chunk, plan.rows.size() - first);
    for (std::size_t r = 0; r < count; ++r) {
      const std::size_t row = plan.rows[first + r];
      std::uint32_t* out = chunk.data() + r * values;
      float p[4] = {0.0f, 0.0f, 0.0f, 1.0f};
      for (std::size_t k = 0; k < dim; ++k)
        p[k] = to_float32(target, data.coordinates[row * dim + k], row, std::string_view(&"xyz"[k], 1));
      std::memcpy(out, p, 16);
      std::size_t at = 4;
      for (const Column& column : columns) {
        for (std::size_t k = 0; k < column.size; ++k, ++at) {
          if (column.attribute == nullptr) {
            out[at] = plan.labels[column.label].values[row];
            continue;
          }
          const Attribute& a = *column.attribute;
          if (a.type == AttributeType::float32) {
            std::memcpy(&out[at], a.bytes.data() + (row * column.size + k) * 4, 4);
          } else if (column.type == bgeo::kInt) {
            const auto v = static_cast<std::int32_t>(a.as_double(row, static_cast<int>(k)));
            std::memcpy(&out[at], &v, 4);
          } else {
            // Beyond float32's range an attribute value becomes infinite, as any float32 cast makes it.
            const auto v = static_cast<float>(a.as_double(row, static_cast<int>(k)));
            std::memcpy(&out[at], &v, 4);
          }
        }
      }
    }
    to_from_host(reinterpret_cast<std::byte*>(chunk.data()), count * values, 4, ByteOrder::big);
    sink.append(chunk.data(), count * record);
  }
}

template <typename Sink>
void write_all(Sink& sink, const std::filesystem::path& target, const WritePlan& plan) {
  if (plan.rows.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    throw_input(target, "{} particles; BGEO counts at most 2147483647", plan.rows.size());
  const std::vector<Column> columns = columns_of(target, plan);
  const std::string head = header(plan, columns);
  sink.append(head.data(), head.size());
  write_records(sink, target, plan, columns);
  sink.append(bgeo::kEnd, 2);
}

}  // namespace

void write_bgeo(AtomicFile& out, const WritePlan& plan, bool compressed) {
  if (!compressed) return write_all(out, out.target(), plan);
  GzipWriter gzip(out);
  write_all(gzip, out.target(), plan);
  gzip.finish();
}

}  // namespace brink::io
