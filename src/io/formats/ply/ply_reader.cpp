// PLY particle files (ascii, binary little and big endian): the vertex element's x y [z] are the
// positions and every other scalar vertex property is kept as an attribute. Other elements and list
// properties are parsed only to be skipped.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "io/core/ascii_numbers.hpp"
#include "io/core/attribute_store.hpp"
#include "io/core/huge_pages.hpp"
#include "io/core/io_error.hpp"
#include "io/formats.hpp"
#include "io/formats/ply/ply_header.hpp"

namespace brink::io {

namespace {

// Where an element's property values go. Attributes: raw bytes in host order, one value per entry.
// Positions: converted to double straight into the interleaved coordinates. Neither: skipped.
struct Targets {
  std::vector<std::vector<std::byte>*> columns;  // per property; null unless an attribute
  std::vector<int> axis;                         // per property; -1 unless a position
  double* coordinates = nullptr;
  std::size_t dim = 0;

  explicit Targets(std::size_t properties) : columns(properties, nullptr), axis(properties, -1) {}
};

double to_double(AttributeType type, const std::byte* value, ByteOrder order) {
  std::byte host[8];
  std::memcpy(host, value, scalar_size(type));
  to_from_host(host, 1, scalar_size(type), order);
  return scalar_to_double(type, host);
}

std::string shown(std::string_view token) {
  return token.size() <= 40 ? std::string(token) : std::string(token.substr(0, 40)) + "...";
}

// Whitespace-separated tokens of an ASCII body, with the line they are on for messages.
class AsciiTokens {
 public:
  AsciiTokens(std::string_view body, std::size_t first_line) : body_(body), line_(first_line) {}

  // False at the end of the body.
  bool next(std::string_view& token) {
    while (pos_ < body_.size() && is_space(body_[pos_])) {
      if (body_[pos_] == '\n') ++line_;
      ++pos_;
    }
    if (pos_ == body_.size()) return false;
    const std::size_t start = pos_;
    while (pos_ < body_.size() && !is_space(body_[pos_])) ++pos_;
    token = body_.substr(start, pos_ - start);
    return true;
  }
  std::size_t line() const { return line_; }
  std::size_t remaining() const { return body_.size() - pos_; }
  // The values left on the current line after the last token, 0 at its end.
  std::size_t left_on_line() const {
    std::size_t left = 0;
    for (std::size_t at = pos_; at < body_.size() && body_[at] != '\n';) {
      while (at < body_.size() && body_[at] != '\n' && is_space(body_[at])) ++at;
      if (at == body_.size() || body_[at] == '\n') break;
      ++left;
      while (at < body_.size() && !is_space(body_[at])) ++at;
    }
    return left;
  }

 private:
  static bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
  }
  std::string_view body_;
  std::size_t pos_ = 0;
  std::size_t line_;
};

// Binary body reader that knows which element entry it is in, for truncation messages.
class BinaryBody {
 public:
  BinaryBody(const std::filesystem::path& path, std::string_view bytes, std::size_t offset, ByteOrder order)
      : path_(path), bytes_(bytes), pos_(offset), order_(order) {}

  const std::byte* take(std::size_t size, const PlyElement& element, std::size_t index) {
    if (bytes_.size() - pos_ < size) truncated(element, index);
    const std::byte* at = reinterpret_cast<const std::byte*>(bytes_.data() + pos_);
    pos_ += size;
    return at;
  }
  std::size_t list_length(const PlyProperty& property, const PlyElement& element, std::size_t index) {
    const std::size_t width = scalar_size(property.count_type);
    std::byte value[8];
    std::memcpy(value, take(width, element, index), width);
    to_from_host(value, 1, width, order_);
    const double length = scalar_to_double(property.count_type, value);
    if (length < 0)
      throw_input(path_, "{} {}: property '{}' has a negative list length", element.name, index,
                  property.name);
    return static_cast<std::size_t>(length);
  }
  std::size_t remaining() const { return bytes_.size() - pos_; }
  [[noreturn]] void truncated(const PlyElement& element, std::size_t index) const {
    throw_input(path_, "{} {}: unexpected end of file (truncated binary data)", element.name, index);
  }
  ByteOrder order() const { return order_; }

 private:
  const std::filesystem::path& path_;
  std::string_view bytes_;
  std::size_t pos_;
  ByteOrder order_;
};

template <std::size_t Width>
void copy_column(const std::byte* records, std::size_t record_bytes, std::size_t count, std::byte* out) {
  for (std::size_t i = 0; i < count; ++i) std::memcpy(out + i * Width, records + i * record_bytes, Width);
}

void copy_column(const std::byte* records, std::size_t record_bytes, std::size_t count, std::size_t width,
                 std::byte* out) {
  switch (width) {
    case 1:
      return copy_column<1>(records, record_bytes, count, out);
    case 2:
      return copy_column<2>(records, record_bytes, count, out);
    case 4:
      return copy_column<4>(records, record_bytes, count, out);
    default:
      return copy_column<8>(records, record_bytes, count, out);
  }
}

void read_binary_element(BinaryBody& body, const PlyElement& element, const Targets& targets) {
  const auto& columns = targets.columns;
  if (!element.has_lists()) {
    // Fixed-size entries: one bounds check, then each kept property is a strided copy.
    const std::size_t record = element.record_bytes();
    if (record == 0) return;
    if (body.remaining() / record < element.count) body.truncated(element, body.remaining() / record);
    const std::byte* records = body.take(record * element.count, element, 0);
    std::size_t offset = 0;
    for (std::size_t p = 0; p < element.properties.size(); ++p) {
      const std::size_t width = scalar_size(element.properties[p].type);
      const AttributeType type = element.properties[p].type;
      if (columns[p] != nullptr) {
        resize_huge(*columns[p], element.count * width);
        copy_column(records + offset, record, element.count, width, columns[p]->data());
        to_from_host(columns[p]->data(), element.count, width, body.order());
      } else if (targets.axis[p] >= 0) {
        double* out = targets.coordinates + targets.axis[p];
        for (std::size_t i = 0; i < element.count; ++i)
          out[i * targets.dim] = to_double(type, records + i * record + offset, body.order());
      }
      offset += width;
    }
    return;
  }
  for (std::size_t p = 0; p < element.properties.size(); ++p)
    if (columns[p] != nullptr)
      resize_huge(*columns[p], element.count * scalar_size(element.properties[p].type));
  for (std::size_t i = 0; i < element.count; ++i) {
    for (std::size_t p = 0; p < element.properties.size(); ++p) {
      const PlyProperty& property = element.properties[p];
      const std::size_t width = scalar_size(property.type);
      if (property.is_list) {
        const std::size_t length = body.list_length(property, element, i);
        if (length > body.remaining() / width) body.truncated(element, i);
        body.take(length * width, element, i);
      } else if (columns[p] != nullptr) {
        std::byte* out = columns[p]->data() + i * width;
        std::memcpy(out, body.take(width, element, i), width);
        to_from_host(out, 1, width, body.order());
      } else if (targets.axis[p] >= 0) {
        targets.coordinates[i * targets.dim + static_cast<std::size_t>(targets.axis[p])] =
            to_double(property.type, body.take(width, element, i), body.order());
      } else {
        body.take(width, element, i);
      }
    }
  }
}

void read_ascii_element(const std::filesystem::path& path, AsciiTokens& tokens, const PlyElement& element,
                        const Targets& targets) {
  // Entries without properties hold no tokens: nothing to read, however many there are (a count of
  // 2^64 - 1 looped forever).
  if (element.properties.empty()) return;
  const auto& columns = targets.columns;
  for (std::size_t p = 0; p < element.properties.size(); ++p)
    if (columns[p] != nullptr)
      resize_huge(*columns[p], element.count * scalar_size(element.properties[p].type));
  std::string_view token;
  auto next = [&](std::size_t i) {
    if (!tokens.next(token)) throw_input(path, "{} {}: unexpected end of file", element.name, i);
  };
  for (std::size_t i = 0; i < element.count; ++i) {
    for (std::size_t p = 0; p < element.properties.size(); ++p) {
      const PlyProperty& property = element.properties[p];
      if (property.is_list) {
        next(i);
        std::byte length_bytes[8];
        if (parse_scalar(token, property.count_type, length_bytes) != ParseStatus::ok)
          throw_input(path, "{} {} (line {}): property '{}': bad list length '{}'", element.name, i,
                      tokens.line(), property.name, shown(token));
        const double length = scalar_to_double(property.count_type, length_bytes);
        if (length < 0)
          throw_input(path, "{} {} (line {}): property '{}' has a negative list length", element.name, i,
                      tokens.line(), property.name);
        for (std::size_t k = 0; k < static_cast<std::size_t>(length); ++k) next(i);
        continue;
      }
      next(i);
      std::byte scratch[8];
      std::byte* out = columns[p] != nullptr ? columns[p]->data() + i * scalar_size(property.type) : scratch;
      const ParseStatus status = parse_scalar(token, property.type, out);
      if (status != ParseStatus::ok)
        throw_input(path, "{} {} (line {}): property '{}': '{}' is {} for {}", element.name, i, tokens.line(),
                    property.name, shown(token), describe(status), ply_type_name(property.type));
      if (targets.axis[p] >= 0)
        targets.coordinates[i * targets.dim + static_cast<std::size_t>(targets.axis[p])] =
            scalar_to_double(property.type, out);
    }
    // One entry per line: an extra value would otherwise shift every later value into the next
    // property, silently (issue 27).
    if (const std::size_t extra = tokens.left_on_line(); extra > 0) {
      if (std::none_of(element.properties.begin(), element.properties.end(),
                       [](const PlyProperty& q) { return q.is_list; }))
        throw_input(path, "line {}: {} values, the header declares {} ({} {})", tokens.line(),
                    element.properties.size() + extra, element.properties.size(), element.name, i);
      throw_input(path, "line {}: {} values past the end of {} {}", tokens.line(), extra, element.name, i);
    }
  }
}

// Joins runs of properties a_0, a_1, ... of one type into one multi-component attribute "a": the
// PLY writer splits multi-component attributes that way.
std::vector<Attribute> join_components(std::vector<Attribute> items) {
  std::vector<Attribute> joined;
  for (std::size_t i = 0; i < items.size();) {
    const std::string& name = items[i].name;
    std::size_t run = 1;
    if (name.size() > 2 && name.ends_with("_0")) {
      const std::string base = name.substr(0, name.size() - 2);
      while (i + run < items.size() && items[i + run].type == items[i].type &&
             items[i + run].name == base + "_" + std::to_string(run))
        ++run;
      if (run >= 2) {
        Attribute merged;
        merged.name = base;
        merged.type = items[i].type;
        merged.components = static_cast<int>(run);
        merged.role = AttributeRole::field;
        const std::size_t width = scalar_size(merged.type);
        const std::size_t n = items[i].count();
        resize_huge(merged.bytes, n * width * run);
        for (std::size_t c = 0; c < run; ++c)
          for (std::size_t v = 0; v < n; ++v)
            std::memcpy(merged.bytes.data() + (v * run + c) * width, items[i + c].bytes.data() + v * width,
                        width);
        joined.push_back(std::move(merged));
        i += run;
        continue;
      }
    }
    joined.push_back(std::move(items[i]));
    ++i;
  }
  return joined;
}

int find_property(const PlyElement& element, std::string_view name) {
  for (std::size_t p = 0; p < element.properties.size(); ++p)
    if (element.properties[p].name == name) return static_cast<int>(p);
  return -1;
}

}  // namespace

ParticleData read_ply(const std::filesystem::path& path, std::string_view bytes, const ReadOptions& options,
                      std::size_t first_vertex) {
  const PlyHeader header = parse_ply_header(path, bytes);
  std::size_t vertex = header.elements.size();
  for (std::size_t e = 0; e < header.elements.size(); ++e)
    if (header.elements[e].name == "vertex") vertex = e;
  if (vertex == header.elements.size()) throw_input(path, "header: no 'vertex' element");
  const PlyElement& vertices = header.elements[vertex];

  const int axis[3] = {find_property(vertices, "x"), find_property(vertices, "y"),
                       find_property(vertices, "z")};
  for (int a = 0; a < 2; ++a)
    if (axis[a] < 0) throw_input(path, "header: element 'vertex' has no '{}' property", "xy"[a]);
  // A 2-D file brink wrote has z = 0 for other readers; brink reads it as 2-D again unless told
  // otherwise, and its z is no attribute (checked to be 0 once read).
  const bool brink_2d = header.brink_2d && axis[2] >= 0 && options.dim != 3;
  const int dim = options.dim == 2 || brink_2d ? 2 : (axis[2] >= 0 ? 3 : 2);
  if (options.dim == 3 && axis[2] < 0)
    throw_input(path, "header: element 'vertex' has no 'z' property, but 3-D particles were asked for");
  // A brink 2-D file's z is read too, to check that it is 0.
  for (int a = 0; a < (brink_2d ? 3 : dim); ++a)
    if (vertices.properties[static_cast<std::size_t>(axis[a])].is_list)
      throw_input(path, "header: vertex property '{}' is a list", "xyz"[a]);
  if (vertices.count == 0) throw_input(path, "no particles (element 'vertex' has 0 entries)");

  // The elements before the vertices are skipped first, so that the vertex count can be checked
  // against the bytes left before anything is allocated for it.
  std::size_t header_lines = 0;
  if (header.ascii)
    for (std::size_t i = 0; i < header.body_offset; ++i) header_lines += bytes[i] == '\n';
  AsciiTokens tokens(bytes.substr(header.body_offset), header_lines + 1);
  BinaryBody body(path, bytes, header.body_offset, header.byte_order);
  auto read_element = [&](const PlyElement& element, const Targets& targets) {
    if (header.ascii) {
      read_ascii_element(path, tokens, element, targets);
    } else {
      read_binary_element(body, element, targets);
    }
  };
  for (std::size_t e = 0; e < vertex; ++e)
    read_element(header.elements[e], Targets(header.elements[e].properties.size()));

  const std::size_t n = vertices.count;
  // At least one character per ASCII value, or the fixed bytes per binary entry.
  const std::size_t least = header.ascii ? vertices.properties.size() : [&] {
    std::size_t bytes_per_entry = 0;
    for (const PlyProperty& property : vertices.properties)
      bytes_per_entry += scalar_size(property.is_list ? property.count_type : property.type);
    return bytes_per_entry;
  }();
  if (n > (header.ascii ? tokens.remaining() : body.remaining()) / least) {
    read_element(vertices, Targets(vertices.properties.size()));  // reports where the data ends
    throw_input(path, "element 'vertex': {} entries cannot fit in the rest of the file", n);
  }

  ParticleData data;
  data.dim = dim;
  data.source = path;
  const std::size_t d = static_cast<std::size_t>(dim);
  resize_huge(data.coordinates, n * d);

  std::vector<Attribute> attributes;
  attributes.reserve(vertices.properties.size());  // no reallocation: targets point into it
  std::vector<std::byte> flat_z;                   // the z column of a brink 2-D file, in its own type
  Targets vertex_targets(vertices.properties.size());
  vertex_targets.coordinates = data.coordinates.data();
  vertex_targets.dim = d;
  for (std::size_t p = 0; p < vertices.properties.size(); ++p) {
    const PlyProperty& property = vertices.properties[p];
    bool is_position = false;
    for (int a = 0; a < dim; ++a) {
      if (axis[a] == static_cast<int>(p)) {
        vertex_targets.axis[p] = a;
        is_position = true;
      }
    }
    if (is_position || property.is_list) continue;
    if (brink_2d && static_cast<int>(p) == axis[2]) {
      vertex_targets.columns[p] = &flat_z;
      continue;
    }
    Attribute& attribute = attributes.emplace_back();
    attribute.name = property.name;
    attribute.type = property.type;
    vertex_targets.columns[p] = &attribute.bytes;
  }
  read_element(vertices, vertex_targets);
  if (brink_2d) {
    const AttributeType z_type = vertices.properties[static_cast<std::size_t>(axis[2])].type;
    for (std::size_t i = 0; i < n; ++i)
      if (scalar_to_double(z_type, flat_z.data() + i * scalar_size(z_type)) != 0.0)
        throw_input(path, "vertex {}: z is not 0 in a file marked '{}'", first_vertex + i, kPly2dComment);
  }

  for (std::size_t i = 0; i < n * d; ++i)
    if (!std::isfinite(data.coordinates[i]))
      throw_input(path, "vertex {}: {} is {}", first_vertex + i / d, "xyz"[i % d], data.coordinates[i]);
  if (!attributes.empty()) {
    auto store = std::make_shared<AttributeStore>();
    store->items = join_components(std::move(attributes));
    data.attributes = std::move(store);
  }
  return data;
}

}  // namespace brink::io
