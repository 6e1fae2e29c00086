// PLY input: the three encodings, every property type, skipped elements and lists, and errors.
#include <cmath>

#include "ply_fixtures.hpp"

namespace brink::io::test {
namespace {

ParticleData read_ply_bytes(const ScratchDir& dir, std::string_view bytes, std::string_view name = "p.ply",
                            ReadOptions options = {}) {
  write_file(dir / name, bytes);
  return read_particles(dir / name, options);
}

void expect_fixture_values(const ParticleData& data) {
  ASSERT_EQ(data.dim, 3);
  ASSERT_EQ(data.size(), 3u);
  const auto info = describe_attributes(data);
  ASSERT_EQ(info.size(), 5u);
  EXPECT_EQ(info[0].name, "flag");
  EXPECT_EQ(info[0].type, brink::io::AttributeType::uint8);
  EXPECT_EQ(info[1].type, brink::io::AttributeType::int16);
  EXPECT_EQ(info[2].type, brink::io::AttributeType::uint32);
  EXPECT_EQ(info[3].type, brink::io::AttributeType::float64);
  EXPECT_EQ(info[4].name, "c");
  EXPECT_EQ(info[4].type, brink::io::AttributeType::int8);
  for (std::size_t i = 0; i < 3; ++i) {
    const PlyVertex& v = ply_vertices[i];
    EXPECT_EQ(data.coordinates[3 * i + 0], static_cast<double>(v.x));
    EXPECT_EQ(data.coordinates[3 * i + 1], static_cast<double>(v.y));
    EXPECT_EQ(data.coordinates[3 * i + 2], static_cast<double>(v.z));
    EXPECT_EQ(find_attribute(data, "flag")->get<std::uint8_t>(i), v.flag);
    EXPECT_EQ(find_attribute(data, "s")->get<std::int16_t>(i), v.s);
    EXPECT_EQ(find_attribute(data, "id")->get<std::uint32_t>(i), v.id);
    EXPECT_EQ(find_attribute(data, "rho")->get<double>(i), v.rho);
    EXPECT_EQ(find_attribute(data, "c")->get<std::int8_t>(i), v.c);
  }
}

TEST(PlyReader, AsciiLittleAndBigEndianGiveTheSameParticles) {
  ScratchDir dir;
  const ParticleData ascii = read_ply_bytes(dir, ply_fixture(PlyEncoding::ascii), "a.ply");
  const ParticleData little = read_ply_bytes(dir, ply_fixture(PlyEncoding::little), "l.ply");
  const ParticleData big = read_ply_bytes(dir, ply_fixture(PlyEncoding::big), "b.ply");
  expect_fixture_values(ascii);
  expect_fixture_values(little);
  expect_fixture_values(big);
  expect_same_particles(ascii, little);
  expect_same_particles(little, big);
}

TEST(PlyReader, SkipsElementsBeforeTheVerticesAndListProperties) {
  ScratchDir dir;
  Bytes out(true);
  out.text("ply\nformat binary_big_endian 1.0\nelement face 2\nproperty list uchar int vertex_indices\n");
  out.text("property ushort tag\nelement vertex 2\nproperty double x\nproperty list ushort float extra\n");
  out.text("property double y\nproperty uint16 w\nend_header\n");
  out.put(std::uint8_t{3})
      .put(std::int32_t{0})
      .put(std::int32_t{1})
      .put(std::int32_t{2})
      .put(std::uint16_t{9});
  out.put(std::uint8_t{0}).put(std::uint16_t{8});
  out.put(1.5).put(std::uint16_t{2}).put(1.0f).put(2.0f).put(-2.5).put(std::uint16_t{65535});
  out.put(3.5).put(std::uint16_t{0}).put(4.5).put(std::uint16_t{1});
  const ParticleData data = read_ply_bytes(dir, out.str());
  EXPECT_EQ(data.dim, 2);
  EXPECT_EQ(data.coordinates, (std::vector<double>{1.5, -2.5, 3.5, 4.5}));
  const auto info = describe_attributes(data);
  ASSERT_EQ(info.size(), 1u);  // the list is not kept
  EXPECT_EQ(info[0].name, "w");
  EXPECT_EQ(find_attribute(data, "w")->get<std::uint16_t>(0), 65535);
  EXPECT_EQ(find_attribute(data, "w")->get<std::uint16_t>(1), 1);
}

TEST(PlyReader, ReadsEveryScalarTypeName) {
  ScratchDir dir;
  const char* names[] = {"char", "uchar", "short", "ushort", "int",   "uint",   "float",   "double",
                         "int8", "uint8", "int16", "uint16", "int32", "uint32", "float32", "float64"};
  std::string text = "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n";
  for (const char* name : names) text += std::string("property ") + name + " p_" + name + "\n";
  text +=
      "end_header\n0 0 -128 255 -32768 65535 -2147483648 4294967295 0.25 -0.5 127 0 32767 0 2147483647 0 1.5 "
      "2.5\n";
  const ParticleData data = read_ply_bytes(dir, text);
  const auto info = describe_attributes(data);
  ASSERT_EQ(info.size(), 16u);
  EXPECT_EQ(find_attribute(data, "p_char")->get<std::int8_t>(0), -128);
  EXPECT_EQ(find_attribute(data, "p_uchar")->get<std::uint8_t>(0), 255);
  EXPECT_EQ(find_attribute(data, "p_short")->get<std::int16_t>(0), -32768);
  EXPECT_EQ(find_attribute(data, "p_ushort")->get<std::uint16_t>(0), 65535);
  EXPECT_EQ(find_attribute(data, "p_int")->get<std::int32_t>(0), -2147483647 - 1);
  EXPECT_EQ(find_attribute(data, "p_uint")->get<std::uint32_t>(0), 4294967295u);
  EXPECT_EQ(find_attribute(data, "p_float")->get<float>(0), 0.25f);
  EXPECT_EQ(find_attribute(data, "p_double")->get<double>(0), -0.5);
  EXPECT_EQ(find_attribute(data, "p_int32")->get<std::int32_t>(0), 2147483647);
  EXPECT_EQ(find_attribute(data, "p_float32")->type, AttributeType::float32);
  EXPECT_EQ(find_attribute(data, "p_float64")->get<double>(0), 2.5);
}

TEST(PlyReader, JoinsNumberedPropertiesIntoOneMultiComponentAttribute) {
  ScratchDir dir;
  const ParticleData data = read_ply_bytes(
      dir,
      "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float vel_0\n"
      "property float vel_1\nproperty float vel_2\nproperty int n_0\nproperty float n_1\nend_header\n"
      "0 0 1 2 3 4 5\n1 1 6 7 8 9 10\n");
  const auto info = describe_attributes(data);
  ASSERT_EQ(info.size(), 3u);
  EXPECT_EQ(info[0].name, "vel");
  EXPECT_EQ(info[0].components, 3);
  EXPECT_EQ(find_attribute(data, "vel")->as_double(1, 2), 8.0);
  EXPECT_EQ(info[1].name, "n_0");  // different types: not joined
  EXPECT_EQ(info[2].name, "n_1");
}

TEST(PlyReader, ForcedTwoDimensionsKeepsZAsAnAttribute) {
  ScratchDir dir;
  ReadOptions drop = dim_option(2);
  drop.drop_z = true;  // the fixture's z varies: dropped on purpose (text_columns_test checks the refusal)
  const ParticleData data = read_ply_bytes(dir, ply_fixture(PlyEncoding::little), "p.ply", drop);
  EXPECT_EQ(data.dim, 2);
  EXPECT_EQ(data.coordinates[2], 0.001f);
  EXPECT_EQ(find_attribute(data, "z")->get<float>(2), 30.0f);
}

TEST(PlyReader, TruncatedBinaryNamesTheVertex) {
  ScratchDir dir;
  std::string bytes = ply_fixture(PlyEncoding::little);
  const std::size_t record = 4 * 3 + 1 + 2 + 4 + 8 + 1;
  bytes.resize(bytes.find("end_header\n") + 11 + record + 5);  // vertex 1 is cut short
  expect_input_error([&] { read_ply_bytes(dir, bytes, "cut.ply"); },
                     {"cut.ply: vertex 1: unexpected end of file (truncated binary data)"});
  // A cut inside a list of an element with lists.
  Bytes lists(false);
  lists.text("ply\nformat binary_little_endian 1.0\nelement face 2\nproperty list uchar int idx\n");
  lists.text("element vertex 1\nproperty float x\nproperty float y\nend_header\n");
  lists.put(std::uint8_t{1}).put(std::int32_t{0}).put(std::uint8_t{3}).put(std::int32_t{0});
  expect_input_error([&] { read_ply_bytes(dir, lists.str(), "lists.ply"); },
                     {"lists.ply: face 1: unexpected end of file"});
}

TEST(PlyReader, InflatedCountsAreTruncationNotAllocation) {
  ScratchDir dir;
  Bytes binary(false);
  binary.text("ply\nformat binary_little_endian 1.0\nelement vertex 1000000000000\nproperty double x\n");
  binary.text("property double y\nend_header\n").put(1.0).put(2.0).put(3.0);
  expect_input_error([&] { read_ply_bytes(dir, binary.str(), "huge.ply"); },
                     {"huge.ply: vertex 1: unexpected end of file (truncated binary data)"});
  expect_input_error(
      [&] {
        read_ply_bytes(
            dir,
            "ply\nformat ascii 1.0\nelement vertex 999999999999\nproperty float x\nproperty float y\n"
            "end_header\n1 2\n3 4\n5\n",
            "huge_ascii.ply");
      },
      {"huge_ascii.ply: vertex 2: unexpected end of file"});
}

TEST(PlyReader, MalformedHeadersNameTheLine) {
  ScratchDir dir;
  expect_input_error([&] { read_ply_bytes(dir, "plx\nformat ascii 1.0\nend_header\n", "magic.ply"); },
                     {"magic.ply", "header line 1", "not a PLY file"});
  expect_input_error(
      [&] { read_ply_bytes(dir, "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n", "open.ply"); },
      {"open.ply", "header line 5", "end_header"});
  expect_input_error(
      [&] {
        read_ply_bytes(dir, "ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n",
                       "type.ply");
      },
      {"type.ply", "header line 4", "unknown property type 'quad'"});
  expect_input_error(
      [&] { read_ply_bytes(dir, "ply\nformat ascii 1.0\nelement face 0\nend_header\n", "nov.ply"); },
      {"nov.ply", "no 'vertex' element"});
  expect_input_error(
      [&] {
        read_ply_bytes(dir, "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n1\n",
                       "noy.ply");
      },
      {"noy.ply", "no 'y' property"});
  expect_input_error(
      [&] { read_ply_bytes(dir, "ply\nformat binary_middle_endian 1.0\nend_header\n", "fmt.ply"); },
      {"fmt.ply", "header line 2", "unknown format"});
}

// Fuzz find: a brink 2-D file whose z was a list skipped the list check (only x and y were checked), so
// the z = 0 check read z values that were never stored.
TEST(PlyReader, ListCoordinatesAreRefused) {
  ScratchDir dir;
  const std::string lists = "ply\nformat ascii 1.0\ncomment brink: 2-D data, z = 0\nelement vertex 1\n";
  expect_input_error(
      [&] {
        read_ply_bytes(dir, lists + "property list uchar int x\nproperty float y\nend_header\n1 0 0\n",
                       "x.ply");
      },
      {"x.ply: header: vertex property 'x' is a list"});
  for (const char* format : {"ascii", "binary_little_endian"}) {
    std::string bytes = lists + "property float x\nproperty float y\nproperty list uchar int z\nend_header\n";
    bytes.replace(bytes.find("ascii"), 5, format);
    expect_input_error([&] { read_ply_bytes(dir, bytes + "0 0 1 0\n", "z.ply"); },
                       {"z.ply: header: vertex property 'z' is a list"});
  }
  // Read as 3-D on request, z is a coordinate and refused the same way.
  expect_input_error(
      [&] {
        read_ply_bytes(dir,
                       lists + "property float x\nproperty float y\nproperty list uchar int z\nend_header\n",
                       "z3.ply", dim_option(3));
      },
      {"z3.ply: header: vertex property 'z' is a list"});
}

TEST(PlyReader, BadAsciiValuesNameTheVertexAndLine) {
  ScratchDir dir;
  const std::string head =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property uchar k\nend_header\n";
  expect_input_error([&] { read_ply_bytes(dir, head + "0 0 1\n1 1 2\n2 two 3\n", "word.ply"); },
                     {"word.ply", "vertex 2 (line 10)", "'two' is not a number"});
  expect_input_error([&] { read_ply_bytes(dir, head + "0 0 1\n1 1 256\n2 2 3\n", "range.ply"); },
                     {"range.ply", "vertex 1 (line 9)", "out of range"});
  expect_input_error([&] { read_ply_bytes(dir, head + "0 0 1\n1 1\n", "short.ply"); },
                     {"short.ply", "vertex 1", "unexpected end of file"});
  expect_input_error([&] { read_ply_bytes(dir, head + "0 0 1\nnan 1 2\n2 2 3\n", "nan.ply"); },
                     {"nan.ply", "vertex 1: x is nan"});
}

TEST(PlyReader, NoVerticesIsAnError) {
  ScratchDir dir;
  expect_input_error(
      [&] {
        read_ply_bytes(dir,
                       "ply\nformat binary_little_endian 1.0\nelement vertex 0\nproperty float x\n"
                       "property float y\nend_header\n",
                       "zero.ply");
      },
      {"zero.ply", "no particles"});
}

}  // namespace
}  // namespace brink::io::test
