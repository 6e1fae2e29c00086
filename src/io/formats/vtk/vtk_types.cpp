#include "io/formats/vtk/vtk_types.hpp"

#include <array>
#include <cctype>
#include <string>
#include <utility>

namespace brink::io {

std::optional<VtkType> vtk_type_from_name(std::string_view name) {
  std::string lower(name);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  // The C names of the legacy format, the fixed-width names VTK 9 writes ("vtktypeint32", and
  // meshio's 5.1 files), and vtkIdType.
  static constexpr std::array<std::pair<std::string_view, AttributeType>, 25> names = {{
      {"unsigned_char", AttributeType::uint8},
      {"char", AttributeType::int8},
      {"signed_char", AttributeType::int8},
      {"unsigned_short", AttributeType::uint16},
      {"short", AttributeType::int16},
      {"unsigned_int", AttributeType::uint32},
      {"int", AttributeType::int32},
      {"vtkidtype", AttributeType::int32},
      {"unsigned_long", AttributeType::uint64},
      {"long", AttributeType::int64},
      {"unsigned_long_long", AttributeType::uint64},
      {"long_long", AttributeType::int64},
      {"vtktypeint8", AttributeType::int8},
      {"vtktypeuint8", AttributeType::uint8},
      {"vtktypeint16", AttributeType::int16},
      {"vtktypeuint16", AttributeType::uint16},
      {"vtktypeint32", AttributeType::int32},
      {"vtktypeuint32", AttributeType::uint32},
      {"vtktypeuint64", AttributeType::uint64},
      {"vtktypeint64", AttributeType::int64},
      {"vtktypefloat32", AttributeType::float32},
      {"vtktypefloat64", AttributeType::float64},
      {"float", AttributeType::float32},
      {"double", AttributeType::float64},
      {"bit", AttributeType::uint8},
  }};
  for (const auto& [known, type] : names)
    if (lower == known) return VtkType{type, known == "bit"};
  return std::nullopt;
}

std::string_view vtk_type_name(AttributeType type) {
  switch (type) {
    case AttributeType::int8:
      return "char";
    case AttributeType::uint8:
      return "unsigned_char";
    case AttributeType::int16:
      return "short";
    case AttributeType::uint16:
      return "unsigned_short";
    case AttributeType::int32:
      return "int";
    case AttributeType::uint32:
      return "unsigned_int";
    // "long": meshio's reader knows no other 64-bit name in files before version 5.1, and VTK reads
    // it as 64 bits where long is (Linux, macOS).
    case AttributeType::int64:
      return "long";
    case AttributeType::uint64:
      return "unsigned_long";
    case AttributeType::float32:
      return "float";
    case AttributeType::float64:
      return "double";
  }
  return "double";
}

}  // namespace brink::io

namespace brink::io {

namespace {

constexpr std::array<std::pair<std::string_view, AttributeType>, 10> xml_names = {{
    {"Int8", AttributeType::int8},
    {"UInt8", AttributeType::uint8},
    {"Int16", AttributeType::int16},
    {"UInt16", AttributeType::uint16},
    {"Int32", AttributeType::int32},
    {"UInt32", AttributeType::uint32},
    {"Int64", AttributeType::int64},
    {"UInt64", AttributeType::uint64},
    {"Float32", AttributeType::float32},
    {"Float64", AttributeType::float64},
}};

}  // namespace

std::optional<AttributeType> vtk_xml_type_from_name(std::string_view name) {
  for (const auto& [known, type] : xml_names)
    if (name == known) return type;
  // Files of VTK 4 and older wrote C type names.
  if (name == "Char") return AttributeType::int8;
  return std::nullopt;
}

std::string_view vtk_xml_type_name(AttributeType type) {
  for (const auto& [known, t] : xml_names)
    if (t == type) return known;
  return "Float64";
}

}  // namespace brink::io
