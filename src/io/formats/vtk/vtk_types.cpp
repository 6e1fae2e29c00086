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
  static constexpr std::array<std::pair<std::string_view, ScalarType>, 25> names = {{
      {"unsigned_char", ScalarType::uint8},
      {"char", ScalarType::int8},
      {"signed_char", ScalarType::int8},
      {"unsigned_short", ScalarType::uint16},
      {"short", ScalarType::int16},
      {"unsigned_int", ScalarType::uint32},
      {"int", ScalarType::int32},
      {"vtkidtype", ScalarType::int32},
      {"unsigned_long", ScalarType::uint64},
      {"long", ScalarType::int64},
      {"unsigned_long_long", ScalarType::uint64},
      {"long_long", ScalarType::int64},
      {"vtktypeint8", ScalarType::int8},
      {"vtktypeuint8", ScalarType::uint8},
      {"vtktypeint16", ScalarType::int16},
      {"vtktypeuint16", ScalarType::uint16},
      {"vtktypeint32", ScalarType::int32},
      {"vtktypeuint32", ScalarType::uint32},
      {"vtktypeuint64", ScalarType::uint64},
      {"vtktypeint64", ScalarType::int64},
      {"vtktypefloat32", ScalarType::float32},
      {"vtktypefloat64", ScalarType::float64},
      {"float", ScalarType::float32},
      {"double", ScalarType::float64},
      {"bit", ScalarType::uint8},
  }};
  for (const auto& [known, type] : names)
    if (lower == known) return VtkType{type, known == "bit"};
  return std::nullopt;
}

std::string_view vtk_type_name(ScalarType type) {
  switch (type) {
    case ScalarType::int8:
      return "char";
    case ScalarType::uint8:
      return "unsigned_char";
    case ScalarType::int16:
      return "short";
    case ScalarType::uint16:
      return "unsigned_short";
    case ScalarType::int32:
      return "int";
    case ScalarType::uint32:
      return "unsigned_int";
    // "long": meshio's reader knows no other 64-bit name in files before version 5.1, and VTK reads
    // it as 64 bits where long is (Linux, macOS).
    case ScalarType::int64:
      return "long";
    case ScalarType::uint64:
      return "unsigned_long";
    case ScalarType::float32:
      return "float";
    case ScalarType::float64:
      return "double";
  }
  return "double";
}

}  // namespace brink::io

namespace brink::io {

namespace {

constexpr std::array<std::pair<std::string_view, ScalarType>, 10> xml_names = {{
    {"Int8", ScalarType::int8},
    {"UInt8", ScalarType::uint8},
    {"Int16", ScalarType::int16},
    {"UInt16", ScalarType::uint16},
    {"Int32", ScalarType::int32},
    {"UInt32", ScalarType::uint32},
    {"Int64", ScalarType::int64},
    {"UInt64", ScalarType::uint64},
    {"Float32", ScalarType::float32},
    {"Float64", ScalarType::float64},
}};

}  // namespace

std::optional<ScalarType> vtk_xml_type_from_name(std::string_view name) {
  for (const auto& [known, type] : xml_names)
    if (name == known) return type;
  // Files of VTK 4 and older wrote C type names.
  if (name == "Char") return ScalarType::int8;
  return std::nullopt;
}

std::string_view vtk_xml_type_name(ScalarType type) {
  for (const auto& [known, t] : xml_names)
    if (t == type) return known;
  return "Float64";
}

}  // namespace brink::io
