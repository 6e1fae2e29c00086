// The header of a PLY file: format, elements and their properties, and where the body starts.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/core/attribute_store.hpp"
#include "io/core/byte_order.hpp"

namespace brink::io {

struct PlyProperty {
  std::string name;
  AttributeType type = AttributeType::float32;  // of the items, for a list
  bool is_list = false;
  AttributeType count_type = AttributeType::uint8;  // lists only
};

struct PlyElement {
  std::string name;
  std::size_t count = 0;
  std::vector<PlyProperty> properties;

  bool has_lists() const;
  std::size_t record_bytes() const;  // binary size of one entry; only meaningful without lists
};

// The header comment brink's writer puts in a PLY of 2-D particles, whose z it writes as 0 for other
// readers' sake: brink's reader then reads the file as 2-D again.
inline constexpr std::string_view kPly2dComment = "brink: 2-D data, z = 0";

struct PlyHeader {
  bool ascii = false;
  bool brink_2d = false;                     // the header carries kPly2dComment
  ByteOrder byte_order = ByteOrder::little;  // binary only
  std::vector<PlyElement> elements;
  std::size_t body_offset = 0;  // first byte after the end_header line
};

// Throws InputError naming the file and the header line for anything malformed.
PlyHeader parse_ply_header(const std::filesystem::path& path, std::string_view bytes);

// PLY type names, both spellings ("uchar" and "uint8"). Unknown names give nullopt.
std::optional<AttributeType> ply_type_from_name(std::string_view name);
// The classic spelling ("char" "uchar" "short" "ushort" "int" "uint" "float" "double"); 64-bit integers
// have none (PLY lacks them).
std::string_view ply_type_name(AttributeType type);

}  // namespace brink::io
