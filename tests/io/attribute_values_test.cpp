// attribute_values() and set_attributes(): attributes made outside a reader (the Python module's
// write) survive every binary writer bit for bit, and bad ones are refused before anything changes.
#include <cstring>

#include "io_test_support.hpp"

namespace brink::io::test {
namespace {

template <typename T>
std::span<const std::byte> bytes_of(const std::vector<T>& values) {
  return std::as_bytes(std::span<const T>(values));
}

ParticleData three_particles() {
  ParticleData data;
  data.dim = 3;
  data.coordinates = {0, 0, 0, 1, 0, 0, 0, 1, 0.5};
  return data;
}

TEST(AttributeValues, SetAttributesRoundTripsThroughPlyAndVtk) {
  ScratchDir dir;
  ParticleData data = three_particles();
  const std::vector<std::int16_t> ids{-7, 300, 12};
  const std::vector<float> velocity{1.5f, -2, 3, 4, 5, 6, 7, 8, 9.25f};
  const std::vector<std::uint64_t> tags{1, 2, (std::uint64_t{1} << 40)};
  const std::vector<AttributeValues> added{{{"id", AttributeType::int16, 1}, bytes_of(ids)},
                                           {{"velocity", AttributeType::float32, 3}, bytes_of(velocity)},
                                           {{"tag", AttributeType::uint64, 1}, bytes_of(tags)}};
  set_attributes(data, added);

  const auto values = attribute_values(data);
  ASSERT_EQ(values.size(), 3u);
  EXPECT_EQ(values[1].info.name, "velocity");
  EXPECT_EQ(values[1].info.type, AttributeType::float32);
  EXPECT_EQ(values[1].info.components, 3);
  EXPECT_EQ(std::memcmp(values[1].bytes.data(), velocity.data(), values[1].bytes.size()), 0);

  for (const char* name : {"out.ply", "out.vtk"}) {
    write_particles(dir / name, data, {});
    const ParticleData back = read_particles(dir / name);
    EXPECT_EQ(back.coordinates, data.coordinates) << name;
    EXPECT_EQ(find_attribute(back, "id")->bytes, find_attribute(data, "id")->bytes) << name;
    EXPECT_EQ(find_attribute(back, "velocity")->bytes, find_attribute(data, "velocity")->bytes) << name;
    EXPECT_EQ(find_attribute(back, "velocity")->components, 3) << name;
  }
}

TEST(AttributeValues, SameNameReplacesAndCopiesLeaveTheOriginalAlone) {
  ParticleData data = three_particles();
  const std::vector<double> first{1, 2, 3};
  const std::vector<std::uint8_t> second{4, 5, 6};
  set_attributes(data, std::vector<AttributeValues>{{{"a", AttributeType::float64, 1}, bytes_of(first)}});
  const ParticleData copy = data;
  set_attributes(data, std::vector<AttributeValues>{{{"a", AttributeType::uint8, 1}, bytes_of(second)}});
  ASSERT_EQ(attribute_values(data).size(), 1u);
  EXPECT_EQ(find_attribute(data, "a")->type, AttributeType::uint8);
  EXPECT_EQ(find_attribute(copy, "a")->type, AttributeType::float64);  // the store is shared, not changed
}

TEST(AttributeValues, BadAttributesAreRefusedAndNothingChanges) {
  ParticleData data = three_particles();
  const std::vector<double> three{1, 2, 3};
  const std::vector<double> two{1, 2};
  const auto set = [&](AttributeValues values) {
    set_attributes(
        data, std::vector<AttributeValues>{{{"ok", AttributeType::float64, 1}, bytes_of(three)}, values});
  };
  expect_input_error([&] { set({{"", AttributeType::float64, 1}, bytes_of(three)}); }, {"empty name"});
  expect_input_error(
      [&] {
        set({{"b", static_cast<AttributeType>(10), 1}, bytes_of(three)});
      },
      {"'b'", "unknown type 10"});
  expect_input_error(
      [&] {
        set({{"b", AttributeType::float64, 0}, bytes_of(three)});
      },
      {"'b'", "components must be >= 1"});
  expect_input_error(
      [&] {
        set({{"b", AttributeType::float64, 1}, bytes_of(two)});
      },
      {"'b'", "16 bytes given", "need 24"});
  EXPECT_TRUE(attribute_values(data).empty());
}

// The names are numpy's dtype names and the sizes those of the C++ types, every one both ways; a name
// outside them is refused with the attribute named (what Python's write says for a float16 array).
TEST(AttributeValues, TypeNamesAndSizesRoundTrip) {
  const std::pair<AttributeType, std::size_t> sizes[] = {
      {AttributeType::int8, sizeof(std::int8_t)},   {AttributeType::uint8, sizeof(std::uint8_t)},
      {AttributeType::int16, sizeof(std::int16_t)}, {AttributeType::uint16, sizeof(std::uint16_t)},
      {AttributeType::int32, sizeof(std::int32_t)}, {AttributeType::uint32, sizeof(std::uint32_t)},
      {AttributeType::int64, sizeof(std::int64_t)}, {AttributeType::uint64, sizeof(std::uint64_t)},
      {AttributeType::float32, sizeof(float)},      {AttributeType::float64, sizeof(double)}};
  for (const auto& [type, size] : sizes) {
    EXPECT_EQ(attribute_type_size(type), size);
    EXPECT_EQ(parse_attribute_type(attribute_type_name(type), "a"), type);
  }
  EXPECT_EQ(attribute_type_name(AttributeType::uint64), "uint64");
  EXPECT_EQ(attribute_type_size(static_cast<AttributeType>(10)), 0u);
  expect_input_error([] { parse_attribute_type("float16", "b"); }, {"'b'", "unknown type 'float16'"});
}

}  // namespace
}  // namespace brink::io::test
