#include "io/formats/ply/ply_header.hpp"

#include <charconv>

#include "io/core/io_error.hpp"

namespace brink::io {

namespace {

std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

}  // namespace

bool PlyElement::has_lists() const {
  for (const PlyProperty& property : properties)
    if (property.is_list) return true;
  return false;
}

std::size_t PlyElement::record_bytes() const {
  std::size_t bytes = 0;
  for (const PlyProperty& property : properties) bytes += scalar_size(property.type);
  return bytes;
}

std::optional<AttributeType> ply_type_from_name(std::string_view name) {
  if (name == "char" || name == "int8") return AttributeType::int8;
  if (name == "uchar" || name == "uint8") return AttributeType::uint8;
  if (name == "short" || name == "int16") return AttributeType::int16;
  if (name == "ushort" || name == "uint16") return AttributeType::uint16;
  if (name == "int" || name == "int32") return AttributeType::int32;
  if (name == "uint" || name == "uint32") return AttributeType::uint32;
  if (name == "float" || name == "float32") return AttributeType::float32;
  if (name == "double" || name == "float64") return AttributeType::float64;
  return std::nullopt;
}

// The sized names (PLY 1.0 has both spellings): meshio's binary reader knows only these, and reads
// "uchar" as signed (grey 215 as -41). float64 stays "double", which it knows and "float64" it does not.
std::string_view ply_type_name(AttributeType type) {
  switch (type) {
    case AttributeType::float64:
    case AttributeType::int64:
    case AttributeType::uint64:
      return "double";
    default:
      return attribute_type_name(type);  // the sized names are the portable ones
  }
}

PlyHeader parse_ply_header(const std::filesystem::path& path, std::string_view bytes) {
  PlyHeader header;
  bool have_format = false;
  std::size_t pos = 0;
  for (std::size_t line_number = 1;; ++line_number) {
    if (pos >= bytes.size())
      throw_input(path, "header line {}: unexpected end of file before 'end_header'", line_number);
    std::size_t eol = bytes.find('\n', pos);
    if (eol == std::string_view::npos) eol = bytes.size();
    std::string_view line = bytes.substr(pos, eol - pos);
    pos = eol + 1;
    if (line.ends_with('\r')) line.remove_suffix(1);
    const std::vector<std::string_view> words = split_words(line);

    if (line_number == 1) {
      if (words.size() != 1 || words[0] != "ply")
        throw_input(path, "header line 1: not a PLY file (no 'ply' magic)");
      continue;
    }
    if (!words.empty() && words[0] == "comment" &&
        line.substr(line.find("comment") + 7).find(kPly2dComment) == 1)
      header.brink_2d = true;
    if (words.empty() || words[0] == "comment" || words[0] == "obj_info") continue;
    const std::string_view keyword = words[0];

    if (keyword == "format") {
      if (words.size() != 3) throw_input(path, "header line {}: expected 'format <type> 1.0'", line_number);
      if (words[1] == "ascii") {
        header.ascii = true;
      } else if (words[1] == "binary_little_endian") {
        header.byte_order = ByteOrder::little;
      } else if (words[1] == "binary_big_endian") {
        header.byte_order = ByteOrder::big;
      } else {
        throw_input(path, "header line {}: unknown format '{}'", line_number, words[1]);
      }
      have_format = true;
    } else if (keyword == "element") {
      if (words.size() != 3)
        throw_input(path, "header line {}: expected 'element <name> <count>'", line_number);
      PlyElement& element = header.elements.emplace_back();
      element.name = words[1];
      const auto [end, ec] =
          std::from_chars(words[2].data(), words[2].data() + words[2].size(), element.count);
      if (ec != std::errc() || end != words[2].data() + words[2].size())
        throw_input(path, "header line {}: element '{}' has a bad count '{}'", line_number, words[1],
                    words[2]);
    } else if (keyword == "property") {
      if (header.elements.empty())
        throw_input(path, "header line {}: property before any element", line_number);
      PlyProperty property;
      if (words.size() == 5 && words[1] == "list") {
        const auto count_type = ply_type_from_name(words[2]);
        const auto item_type = ply_type_from_name(words[3]);
        if (!count_type || is_floating(*count_type))
          throw_input(path, "header line {}: bad list count type '{}'", line_number, words[2]);
        if (!item_type)
          throw_input(path, "header line {}: unknown property type '{}'", line_number, words[3]);
        property = {std::string(words[4]), *item_type, true, *count_type};
      } else if (words.size() == 3) {
        const auto type = ply_type_from_name(words[1]);
        if (!type) throw_input(path, "header line {}: unknown property type '{}'", line_number, words[1]);
        property = {std::string(words[2]), *type, false, AttributeType::uint8};
      } else {
        throw_input(
            path,
            "header line {}: expected 'property <type> <name>' or 'property list <count type> <type> <name>'",
            line_number);
      }
      header.elements.back().properties.push_back(std::move(property));
    } else if (keyword == "end_header") {
      if (!have_format) throw_input(path, "header line {}: no 'format' line before end_header", line_number);
      header.body_offset = pos < bytes.size() ? pos : bytes.size();
      return header;
    } else {
      throw_input(path, "header line {}: unknown keyword '{}'", line_number, keyword);
    }
  }
}

}  // namespace brink::io
