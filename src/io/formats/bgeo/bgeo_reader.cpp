// BGEO input (see bgeo_layout.hpp), plain or gzip-compressed: positions and every point attribute;
// primitives and detail attributes are checked for truncation where their layout is known, not kept.
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "io/core/attribute_store.hpp"
#include "io/core/byte_order.hpp"
#include "io/core/float_records.hpp"
#include "io/core/gzip.hpp"
#include "io/core/huge_pages.hpp"
#include "io/core/io_error.hpp"
#include "io/formats.hpp"
#include "io/formats/bgeo/bgeo_layout.hpp"

namespace brink::io {

namespace {

// Reads big-endian values front to back; running past the end names the byte and what was wanted.
class Cursor {
 public:
  Cursor(const std::filesystem::path& path, std::string_view bytes, const char* stream)
      : path_(path), bytes_(bytes), stream_(stream) {}

  std::size_t offset() const { return at_; }
  std::size_t remaining() const { return bytes_.size() - at_; }
  const char* stream() const { return stream_; }

  std::string_view take(std::size_t n, std::string_view what) {
    if (n > remaining()) throw_input(path_, "{}byte {}: {} ends early (truncated file)", stream_, at_, what);
    const std::string_view piece = bytes_.substr(at_, n);
    at_ += n;
    return piece;
  }
  template <typename T>
  T get(std::string_view what) {
    T value;
    std::memcpy(&value, take(sizeof(T), what).data(), sizeof(T));
    to_from_host(reinterpret_cast<std::byte*>(&value), 1, sizeof(T), ByteOrder::big);
    return value;
  }
  std::string text(std::string_view what) {
    const auto length = get<std::uint16_t>(what);
    return std::string(take(length, what));
  }

 private:
  const std::filesystem::path& path_;
  std::string_view bytes_;
  const char* stream_;
  std::size_t at_ = 0;
};

struct Definition {
  std::string name;
  std::int32_t type = bgeo::kFloat;
  std::size_t size = 0;  // 32-bit values per point
};

// One attribute definition; strings (type 2) and unknown types are refused, as partio does.
Definition read_definition(const std::filesystem::path& path, Cursor& in, const char* kind,
                           std::int32_t index) {
  const std::size_t at = in.offset();
  Definition definition;
  definition.name = in.text("an attribute name");
  definition.size = in.get<std::uint16_t>("an attribute size");
  definition.type = in.get<std::int32_t>("an attribute type");
  if (definition.size == 0)
    throw_input(path, "{}byte {}: {} attribute {} '{}' has size 0", in.stream(), at, kind, index,
                definition.name);
  switch (definition.type) {
    case bgeo::kFloat:
    case bgeo::kInt:
    case bgeo::kVector:
      in.take(4 * definition.size, "the attribute's defaults");
      break;
    case bgeo::kIndex: {
      const std::int32_t strings = in.get<std::int32_t>("an index attribute's string count");
      if (strings < 0)
        throw_input(path, "{}byte {}: {} attribute '{}' has {} strings", in.stream(), at, kind,
                    definition.name, strings);
      for (std::int32_t s = 0; s < strings; ++s) in.text("an index attribute's string");
      break;
    }
    case bgeo::kString:
      throw_input(path,
                  "{}byte {}: {} attribute '{}' has the string type (2), which BGEO readers do not support",
                  in.stream(), at, kind, definition.name);
    default:
      throw_input(path, "{}byte {}: {} attribute '{}' has unknown type {}", in.stream(), at, kind,
                  definition.name, definition.type);
  }
  return definition;
}

std::size_t values_per_entry(const std::vector<Definition>& definitions) {
  std::size_t values = 0;
  for (const Definition& d : definitions) values += d.size;
  return values;
}

// What follows the points, where partio's layout describes it: particle-system primitives with their
// attributes, the detail attributes and the end marker. Only truncation and damage are reported.
void check_rest(const std::filesystem::path& path, Cursor& in, std::int32_t points, std::int32_t primitives,
                std::int32_t primitive_attributes, std::int32_t detail_attributes) {
  std::vector<Definition> definitions;
  for (std::int32_t a = 0; a < primitive_attributes; ++a)
    definitions.push_back(read_definition(path, in, "primitive", a));
  const std::size_t primitive_values = values_per_entry(definitions);
  const std::size_t index_bytes = points >= (1 << 16) ? 4 : 2;
  for (std::int32_t p = 0; p < primitives; ++p) {
    const std::size_t at = in.offset();
    const auto type = in.get<std::int32_t>("a primitive");
    if (type != bgeo::kParticleSystem) return;  // a layout partio does not describe: stop checking
    const auto vertices = in.get<std::int32_t>("a primitive's vertex count");
    if (vertices < 0)
      throw_input(path, "{}byte {}: primitive {} has {} vertices", in.stream(), at, p, vertices);
    in.take(static_cast<std::size_t>(vertices) * index_bytes, "a primitive's point indices");
    in.take(primitive_values * 4, "a primitive's attribute values");
  }
  definitions.clear();
  for (std::int32_t a = 0; a < detail_attributes; ++a)
    definitions.push_back(read_definition(path, in, "detail", a));
  in.take(values_per_entry(definitions) * 4, "the detail attribute values");
  const std::size_t at = in.offset();
  const std::string_view end = in.take(2, "the end marker");
  if (std::memcmp(end.data(), bgeo::kEnd, 2) != 0)
    throw_input(path, "{}byte {}: expected the end marker 00 ff", in.stream(), at);
}

// The 4-byte magic: checked on the first inflated bytes of a .bgeo.gz before the rest is inflated (a
// 1 MB file of zeros inflated whole to 1 GiB before this check failed).
void check_magic(const std::filesystem::path& path, std::string_view magic, const char* stream) {
  if (std::memcmp(magic.data(), bgeo::kJsonMagic, 4) == 0)
    throw_input(path,
                "{}byte 0: a binary JSON geometry (Houdini 12 and later), not classic BGEO; save it as "
                "classic BGEO (.bhclassic) from Houdini",
                stream);
  if (std::memcmp(magic.data(), bgeo::kMagic, 4) != 0)
    throw_input(path, "{}byte 0: not a BGEO file (no 'Bgeo' magic)", stream);
}

ParticleData parse(const std::filesystem::path& path, std::string_view bytes, const char* stream,
                   const ReadOptions& options) {
  Cursor in(path, bytes, stream);
  check_magic(path, in.take(4, "the header"), stream);
  const char version_char = in.take(1, "the header")[0];
  const auto version = in.get<std::int32_t>("the header");
  if (version_char != bgeo::kVersionChar || version != bgeo::kVersion)
    throw_input(path, "{}byte 4: BGEO version '{}' {}; only version 5 is known", stream, version_char,
                version);
  const char* const names[8] = {
      "points",           "primitives",        "point groups",         "primitive groups",
      "point attributes", "vertex attributes", "primitive attributes", "detail attributes"};
  std::int32_t count[8];
  for (int c = 0; c < 8; ++c) {
    count[c] = in.get<std::int32_t>("the header");
    if (count[c] < 0)
      throw_input(path, "{}byte {}: header: {} {}", stream, in.offset() - 4, count[c], names[c]);
  }
  const std::size_t n = static_cast<std::size_t>(count[0]);
  if (n == 0) throw_input(path, "{}header: no particles (0 points)", stream);

  std::vector<Definition> definitions;
  for (std::int32_t a = 0; a < count[4]; ++a) definitions.push_back(read_definition(path, in, "point", a));
  const std::size_t record = 16 + 4 * values_per_entry(definitions);
  if (n > in.remaining() / record)
    throw_input(path, "{}byte {}: {} points of {} bytes cannot fit in the {} bytes left (truncated file)",
                stream, in.offset(), n, record, in.remaining());

  const std::size_t first = in.offset();
  const std::string_view body = in.take(n * record, "the points");
  ParticleData data = positions_from_float_records(path, {body.data(), n, record, ByteOrder::big},
                                                   options.dim, {stream, first, "point"});

  if (!definitions.empty()) {
    auto store = std::make_shared<AttributeStore>();
    std::size_t offset = 16;
    for (const Definition& d : definitions) {
      Attribute& attribute = store->items.emplace_back();
      attribute.name = d.name;
      // Index attributes keep their per-point indices; the string table is not kept.
      attribute.type =
          d.type == bgeo::kFloat || d.type == bgeo::kVector ? AttributeType::float32 : AttributeType::int32;
      attribute.components = static_cast<int>(d.size);
      attribute.role = d.type == bgeo::kVector && d.size == 3 ? AttributeRole::vectors
                                                              : default_role(attribute.components);
      const std::size_t width = 4 * d.size;
      resize_huge(attribute.bytes, n * width);
      for (std::size_t i = 0; i < n; ++i)
        std::memcpy(attribute.bytes.data() + i * width, body.data() + i * record + offset, width);
      to_from_host(attribute.bytes.data(), n * d.size, 4, ByteOrder::big);
      offset += width;
    }
    data.attributes = std::move(store);
  }

  // Vertex attributes and groups have no layout in partio's description: the rest is left unchecked.
  if (count[2] == 0 && count[3] == 0 && count[5] == 0)
    check_rest(path, in, count[0], count[1], count[6], count[7]);
  return data;
}

}  // namespace

ParticleData read_bgeo(const std::filesystem::path& path, std::string_view bytes,
                       const ReadOptions& options) {
  if (!is_gzip(bytes)) return parse(path, bytes, "", options);
  const Inflated inflated =
      gunzip(path, bytes, 4, [&](std::string_view head) { check_magic(path, head, "inflated "); });
  return parse(path, inflated.view(), "inflated ", options);
}

}  // namespace brink::io
