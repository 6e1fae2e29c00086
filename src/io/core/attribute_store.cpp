#include "io/core/attribute_store.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <optional>

#include "brink/error.hpp"
#include "brink/io.hpp"
#include "io/core/ascii_numbers.hpp"

namespace brink::io {
namespace {

// Checks one attribute handed to set_attributes() and copies it into the store's form.
Attribute make_attribute(const ParticleData& data, const AttributeValues& values) {
  const AttributeInfo& info = values.info;
  if (info.name.empty()) throw InputError("attribute with an empty name");
  if (scalar_size(info.type) == 0)
    throw InputError(fmt::format("attribute '{}': unknown type {} (not an AttributeType)", info.name,
                                 static_cast<int>(info.type)));
  const AttributeType type = info.type;
  if (info.components < 1)
    throw InputError(
        fmt::format("attribute '{}': components must be >= 1 (got {})", info.name, info.components));
  const std::size_t expected = data.size() * static_cast<std::size_t>(info.components) * scalar_size(type);
  if (values.bytes.size() != expected)
    throw InputError(fmt::format(
        "attribute '{}': {} bytes given, {} particles x {} components x {} bytes need {}", info.name,
        values.bytes.size(), data.size(), info.components, scalar_size(type), expected));
  Attribute attribute;
  attribute.name = info.name;
  attribute.type = type;
  attribute.components = info.components;
  attribute.role = default_role(info.components);
  attribute.bytes.assign(values.bytes.begin(), values.bytes.end());
  return attribute;
}

}  // namespace

std::string_view attribute_type_name(AttributeType type) {
  return scalar_type_name(type);
}

std::size_t attribute_type_size(AttributeType type) {
  return scalar_size(type);
}

AttributeType parse_attribute_type(std::string_view name, std::string_view attribute) {
  for (int t = 0; t <= static_cast<int>(AttributeType::float64); ++t)
    if (scalar_type_name(static_cast<AttributeType>(t)) == name) return static_cast<AttributeType>(t);
  throw InputError(
      fmt::format("attribute '{}': unknown type '{}' (expected int8, uint8, int16, uint16, "
                  "int32, uint32, int64, uint64, float32 or float64)",
                  attribute, name));
}

double Attribute::as_double(std::size_t particle, int component) const {
  const std::size_t index =
      particle * static_cast<std::size_t>(components) + static_cast<std::size_t>(component);
  return scalar_to_double(type, bytes.data() + index * scalar_size(type));
}

std::vector<AttributeInfo> describe_attributes(const ParticleData& data) {
  std::vector<AttributeInfo> info;
  if (!data.attributes) return info;
  for (const Attribute& attribute : data.attributes->items)
    info.push_back({attribute.name, attribute.type, attribute.components});
  return info;
}

std::vector<AttributeValues> attribute_values(const ParticleData& data) {
  std::vector<AttributeValues> values;
  if (!data.attributes) return values;
  for (const Attribute& attribute : data.attributes->items)
    values.push_back({{attribute.name, attribute.type, attribute.components},
                      std::span<const std::byte>(attribute.bytes)});
  return values;
}

void set_attributes(ParticleData& data, std::span<const AttributeValues> attributes) {
  // Checked and copied before the store changes, so a bad attribute leaves `data` as it was.
  std::vector<Attribute> added;
  for (const AttributeValues& values : attributes) added.push_back(make_attribute(data, values));
  // The store is shared (const) between copies of a ParticleData: build a new one.
  auto store = data.attributes ? std::make_shared<AttributeStore>(*data.attributes)
                               : std::make_shared<AttributeStore>();
  for (Attribute& attribute : added) {
    const auto same = std::find_if(store->items.begin(), store->items.end(),
                                   [&](const Attribute& a) { return a.name == attribute.name; });
    if (same != store->items.end())
      *same = std::move(attribute);
    else
      store->items.push_back(std::move(attribute));
  }
  data.attributes = std::move(store);
}

}  // namespace brink::io
