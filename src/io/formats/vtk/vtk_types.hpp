// Legacy VTK data type names and how brink stores them.
#pragma once

#include <optional>
#include <string_view>

#include "io/core/attribute_store.hpp"

namespace brink::io {

struct VtkType {
  AttributeType type;
  bool bit = false;  // "bit": packed bits in BINARY files, stored as uint8 0/1
};

// `name` as written in the file, any case. "vtkIdType" is 32-bit, as the legacy writer stores ids.
std::optional<VtkType> vtk_type_from_name(std::string_view name);
// The name VTK's legacy reader knows for `type`.
std::string_view vtk_type_name(AttributeType type);

// VTK XML's DataArray type names ("Int8" ... "Float64"), exact case as VTK writes them.
std::optional<AttributeType> vtk_xml_type_from_name(std::string_view name);
std::string_view vtk_xml_type_name(AttributeType type);

}  // namespace brink::io
