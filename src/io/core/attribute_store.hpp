// The generic per-particle attribute record every reader fills and every writer reproduces: raw
// values in their original type, so integer and multi-component arrays survive a round trip exactly.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "brink/io.hpp"

namespace brink::io {

constexpr std::size_t scalar_size(AttributeType type) {
  switch (type) {
    case AttributeType::int8:
    case AttributeType::uint8:
      return 1;
    case AttributeType::int16:
    case AttributeType::uint16:
      return 2;
    case AttributeType::int32:
    case AttributeType::uint32:
    case AttributeType::float32:
      return 4;
    case AttributeType::int64:
    case AttributeType::uint64:
    case AttributeType::float64:
      return 8;
  }
  return 0;
}

constexpr bool is_floating(AttributeType type) {
  return type == AttributeType::float32 || type == AttributeType::float64;
}

// Portable names ("int8" ... "float64", numpy's), as attribute_type_name() gives them.
constexpr std::string_view scalar_type_name(AttributeType type) {
  switch (type) {
    case AttributeType::int8:
      return "int8";
    case AttributeType::uint8:
      return "uint8";
    case AttributeType::int16:
      return "int16";
    case AttributeType::uint16:
      return "uint16";
    case AttributeType::int32:
      return "int32";
    case AttributeType::uint32:
      return "uint32";
    case AttributeType::int64:
      return "int64";
    case AttributeType::uint64:
      return "uint64";
    case AttributeType::float32:
      return "float32";
    case AttributeType::float64:
      return "float64";
  }
  return "?";
}

// How a VTK file declared the array, so VTK -> VTK keeps VECTORS as VECTORS. Other formats use
// scalars (one component) or field (several).
enum class AttributeRole : std::uint8_t { scalars, vectors, normals, tensors, field };

struct Attribute {
  std::string name;
  AttributeType type = AttributeType::float64;
  int components = 1;
  AttributeRole role = AttributeRole::scalars;
  // Host byte order, particle-major: the components of particle 0, then of particle 1, ...
  std::vector<std::byte> bytes;

  std::size_t value_bytes() const { return scalar_size(type) * static_cast<std::size_t>(components); }
  std::size_t count() const { return bytes.size() / value_bytes(); }

  template <typename T>
  T get(std::size_t index) const {  // index counts scalars, not particles
    T value;
    std::memcpy(&value, bytes.data() + index * sizeof(T), sizeof(T));
    return value;
  }
  double as_double(std::size_t particle, int component) const;
};

struct AttributeStore {
  std::vector<Attribute> items;
};

// The role a freshly read array of `components` gets when its format does not say.
constexpr AttributeRole default_role(int components) {
  return components == 1 ? AttributeRole::scalars : AttributeRole::field;
}

}  // namespace brink::io
