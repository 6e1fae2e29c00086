// BGEO in and out: the header and records byte by byte against the layout partio documents, a file
// built by hand from that layout (index, vector, primitive and detail attributes), round trips plain
// and gzip (the .gz checked against the gzip tool), and every truncation or damage an InputError.
#include <zlib.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "io_test_support.hpp"

namespace brink::io::test {
namespace {

// A big-endian builder for hand-made files.
Bytes big() {
  return Bytes(true);
}

Bytes& houdini_string(Bytes& b, std::string_view s) {
  return b.put(static_cast<std::uint16_t>(s.size())).text(s);
}

// The header fields after "Bgeo" 'V' 5.
Bytes bgeo_header(std::int32_t points, std::int32_t primitives, std::int32_t point_attributes,
                  std::int32_t primitive_attributes = 0, std::int32_t detail_attributes = 0) {
  Bytes b = big();
  b.text("BgeoV").put(std::int32_t{5}).put(points).put(primitives).put(std::int32_t{0}).put(std::int32_t{0});
  b.put(point_attributes).put(std::int32_t{0}).put(primitive_attributes).put(detail_attributes);
  return b;
}

// Two points with a 3-float vector "v", an int "id" and an index "kind" (strings "fluid", "wall"), one
// particle-system primitive holding both, a detail float "time", and the end marker.
std::string hand_made() {
  Bytes b = bgeo_header(2, 1, 3, 0, 1);
  houdini_string(b, "v").put(std::uint16_t{3}).put(std::int32_t{5});
  b.put(0.0f).put(0.0f).put(0.0f);
  houdini_string(b, "id").put(std::uint16_t{1}).put(std::int32_t{1}).put(std::int32_t{-1});
  houdini_string(b, "kind").put(std::uint16_t{1}).put(std::int32_t{4}).put(std::int32_t{2});
  houdini_string(b, "fluid");
  houdini_string(b, "wall");
  for (int i = 0; i < 2; ++i) {
    b.put(0.5f + static_cast<float>(i)).put(-1.25f).put(2.0f * static_cast<float>(i)).put(1.0f);
    b.put(0.1f * static_cast<float>(i)).put(1e-3f).put(-7.0f);
    b.put(std::int32_t{100 + i}).put(std::int32_t{i});
  }
  b.put(std::int32_t{0x8000}).put(std::int32_t{2}).put(std::uint16_t{0}).put(std::uint16_t{1});
  houdini_string(b, "time").put(std::uint16_t{1}).put(std::int32_t{0}).put(0.0f);
  b.put(0.25f);
  b.put(std::uint8_t{0x00}).put(std::uint8_t{0xff});
  return b.str();
}

TEST(BgeoReader, HandMadeFileFromThePublishedLayout) {
  ScratchDir dir;
  write_file(dir / "hand.bgeo", hand_made());
  const ParticleData data = read_particles(dir / "hand.bgeo");
  EXPECT_EQ(data.dim, 3);
  EXPECT_EQ(data.coordinates, (std::vector<double>{0.5, -1.25, 0.0, 1.5, -1.25, 2.0}));
  const Attribute* v = find_attribute(data, "v");
  ASSERT_NE(v, nullptr);
  EXPECT_EQ(v->type, AttributeType::float32);
  EXPECT_EQ(v->components, 3);
  EXPECT_EQ(v->role, AttributeRole::vectors);
  EXPECT_EQ(v->get<float>(3), 0.1f);
  EXPECT_EQ(v->get<float>(5), -7.0f);
  EXPECT_EQ(find_attribute(data, "id")->type, AttributeType::int32);
  EXPECT_EQ(find_attribute(data, "id")->get<std::int32_t>(1), 101);
  EXPECT_EQ(find_attribute(data, "kind")->get<std::int32_t>(1), 1);  // the index of "wall"
  EXPECT_EQ(describe_attributes(data).size(), 3u);
}

TEST(BgeoWriter, HeaderAndRecordsFollowTheLayoutByteByByte) {
  ScratchDir dir;
  ParticleData data;
  data.dim = 2;
  data.coordinates = {1.0, 2.0, -0.5, 0.25};
  const std::array<std::uint8_t, 2> boundary = {1, 0};
  const LabelColumn labels[] = {{"boundary", boundary}};
  write_particles(dir / "p.bgeo", data, labels);
  Bytes expected = bgeo_header(2, 0, 1);
  houdini_string(expected, "boundary").put(std::uint16_t{1}).put(std::int32_t{1}).put(std::int32_t{0});
  expected.put(1.0f).put(2.0f).put(0.0f).put(1.0f).put(std::int32_t{1});
  expected.put(-0.5f).put(0.25f).put(0.0f).put(1.0f).put(std::int32_t{0});
  expected.put(std::uint8_t{0x00}).put(std::uint8_t{0xff});
  EXPECT_EQ(read_file(dir / "p.bgeo"), expected.str());
  // The header is 41 bytes: magic, 'V', version and the eight counts.
  EXPECT_EQ(read_file(dir / "p.bgeo").substr(0, 9), std::string("BgeoV\0\0\0\5", 9));
  const ParticleData back = read_particles(dir / "p.bgeo");
  EXPECT_EQ(back.dim, 2);  // z = 0 throughout
  EXPECT_EQ(back.coordinates, data.coordinates);
  EXPECT_EQ(find_attribute(back, "boundary")->get<std::int32_t>(0), 1);
}

ParticleData mixed_particles() {
  ParticleData data;
  data.dim = 3;
  data.coordinates = {0.1, 0.2, 0.3, -4.0, 5.5, 1e-20, 3e38, -3e38, 7.0};
  auto store = std::make_shared<AttributeStore>();
  auto add = [&](std::string name, AttributeType type, int components, AttributeRole role, auto values) {
    Attribute& a = store->items.emplace_back();
    a.name = std::move(name);
    a.type = type;
    a.components = components;
    a.role = role;
    a.bytes.resize(values.size() * sizeof(values[0]));
    std::memcpy(a.bytes.data(), values.data(), a.bytes.size());
  };
  add("vel", AttributeType::float32, 3, AttributeRole::vectors,
      std::vector<float>{1, 2, 3, 4, 5, 6, 7, 8, std::numeric_limits<float>::quiet_NaN()});
  add("rho", AttributeType::float64, 1, AttributeRole::scalars, std::vector<double>{1000.125, 999.0, 0.1});
  add("tag", AttributeType::int8, 1, AttributeRole::scalars, std::vector<std::int8_t>{-3, 0, 127});
  add("gid", AttributeType::uint32, 1, AttributeRole::scalars, std::vector<std::uint32_t>{0, 7, 2147483647});
  add("big", AttributeType::uint32, 1, AttributeRole::scalars, std::vector<std::uint32_t>{0, 1, 4294967295u});
  add("i64", AttributeType::int64, 2, AttributeRole::field, std::vector<std::int64_t>{-1, 2, -3, 4, -5, 6});
  data.attributes = std::move(store);
  return data;
}

TEST(BgeoWriter, EveryAttributeComesBackAs32BitValues) {
  ScratchDir dir;
  const ParticleData data = mixed_particles();
  const std::array<std::uint8_t, 3> boundary = {0, 1, 1};
  const LabelColumn labels[] = {{"boundary", boundary}};
  for (const char* name : {"m.bgeo", "m.bgeo.gz"}) {
    SCOPED_TRACE(name);
    write_particles(dir / name, data, labels);
    const ParticleData back = read_particles(dir / name);
    ASSERT_EQ(back.size(), 3u);
    for (std::size_t i = 0; i < 9; ++i)
      EXPECT_EQ(back.coordinates[i], static_cast<double>(static_cast<float>(data.coordinates[i])));
    const Attribute* vel = find_attribute(back, "vel");
    EXPECT_EQ(vel->role, AttributeRole::vectors);
    EXPECT_EQ(vel->bytes, find_attribute(data, "vel")->bytes);  // NaN included, bit for bit
    EXPECT_EQ(find_attribute(back, "rho")->get<float>(0), 1000.125f);
    EXPECT_EQ(find_attribute(back, "rho")->type, AttributeType::float32);
    EXPECT_EQ(find_attribute(back, "tag")->type, AttributeType::int32);
    EXPECT_EQ(find_attribute(back, "tag")->get<std::int32_t>(0), -3);
    EXPECT_EQ(find_attribute(back, "gid")->type, AttributeType::int32);  // every value fits
    EXPECT_EQ(find_attribute(back, "gid")->get<std::int32_t>(2), 2147483647);
    EXPECT_EQ(find_attribute(back, "big")->type, AttributeType::float32);  // 2^32 - 1 does not
    EXPECT_EQ(find_attribute(back, "big")->get<float>(2), 4294967296.0f);
    EXPECT_EQ(find_attribute(back, "i64")->components, 2);
    EXPECT_EQ(find_attribute(back, "i64")->get<std::int32_t>(4), -5);
    EXPECT_EQ(find_attribute(back, "boundary")->get<std::int32_t>(1), 1);
  }
  // The gzip file inflates (by the gzip tool) to exactly the plain file.
  const std::string command =
      "gzip -dc '" + (dir / "m.bgeo.gz").string() + "' > '" + (dir / "gunzipped").string() + "'";
  ASSERT_EQ(std::system(command.c_str()), 0);
  EXPECT_EQ(read_file(dir / "gunzipped"), read_file(dir / "m.bgeo"));
  EXPECT_EQ(read_file(dir / "m.bgeo.gz").substr(0, 2), "\x1f\x8b");
}

TEST(BgeoReader, ConcatenatedGzipMembersAndTheFormatByName) {
  ScratchDir dir;
  const std::string plain = hand_made();
  // Two members, split inside the header, as `cat a.gz b.gz` gives.
  std::string joined;
  for (const std::string_view part :
       {std::string_view(plain).substr(0, 20), std::string_view(plain).substr(20)}) {
    uLongf size = compressBound(part.size()) + 32;
    std::string member(size, '\0');
    z_stream z{};
    ASSERT_EQ(deflateInit2(&z, 6, Z_DEFLATED, 16 + MAX_WBITS, 8, Z_DEFAULT_STRATEGY), Z_OK);
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(part.data()));
    z.avail_in = static_cast<uInt>(part.size());
    z.next_out = reinterpret_cast<Bytef*>(member.data());
    z.avail_out = static_cast<uInt>(member.size());
    ASSERT_EQ(deflate(&z, Z_FINISH), Z_STREAM_END);
    member.resize(z.total_out);
    deflateEnd(&z);
    joined += member;
  }
  write_file(dir / "joined.bin", joined);
  const ParticleData data = read_particles(dir / "joined.bin", format_option("bgeo"));
  EXPECT_EQ(data.size(), 2u);
  EXPECT_EQ(find_attribute(data, "id")->get<std::int32_t>(0), 100);
}

TEST(BgeoReader, DimensionFromTheFileOrForced) {
  ScratchDir dir;
  write_file(dir / "hand.bgeo", hand_made());
  // Its y is -1.25 for both points and z varies: --dim 2 drops the constant y; drop_z keeps x, y.
  EXPECT_EQ(read_particles(dir / "hand.bgeo", dim_option(2)).coordinates,
            (std::vector<double>{0.5, 0, 1.5, 2}));
  ReadOptions dropped = dim_option(2);
  dropped.drop_z = true;
  EXPECT_EQ(read_particles(dir / "hand.bgeo", dropped).coordinates,
            (std::vector<double>{0.5, -1.25, 1.5, -1.25}));
  ParticleData flat;
  flat.dim = 2;
  flat.coordinates = {1, 2, 3, 4};
  write_particles(dir / "flat.bgeo", flat, {});
  EXPECT_EQ(read_particles(dir / "flat.bgeo", dim_option(3)).coordinates,
            (std::vector<double>{1, 2, 0, 3, 4, 0}));
  // z = -0 is zero too: its big-endian bytes 80 00 00 00 are a denormal until they are swapped.
  Bytes signed_zero = bgeo_header(2, 0, 0);
  signed_zero.put(1.0f).put(2.0f).put(0.0f).put(1.0f).put(3.0f).put(4.0f).put(-0.0f).put(1.0f);
  signed_zero.put(std::uint8_t{0x00}).put(std::uint8_t{0xff});
  write_file(dir / "signed_zero.bgeo", signed_zero.str());
  EXPECT_EQ(read_particles(dir / "signed_zero.bgeo").coordinates, (std::vector<double>{1, 2, 3, 4}));
}

TEST(BgeoReader, EveryTruncationIsAnInputErrorNamingTheFileAndByte) {
  ScratchDir dir;
  const std::string whole = hand_made();
  // Every cut in the header and attribute definitions, then every 5th byte of points and trailer.
  for (std::size_t size = 1; size < whole.size(); size += size < 96 ? 1 : 5) {
    SCOPED_TRACE(size);
    write_file(dir / "cut.bgeo", whole.substr(0, size));
    expect_input_error([&] { read_particles(dir / "cut.bgeo"); }, {"cut.bgeo: ", "byte "});
  }
  // The same through gzip: the compressed stream ends early.
  ParticleData data = mixed_particles();
  write_particles(dir / "m.bgeo.gz", data, {});
  const std::string gz = read_file(dir / "m.bgeo.gz");
  for (std::size_t size : {std::size_t{1}, std::size_t{5}, gz.size() / 2, gz.size() - 9, gz.size() - 1}) {
    SCOPED_TRACE(size);
    write_file(dir / "cut.bgeo.gz", gz.substr(0, size));
    expect_input_error([&] { read_particles(dir / "cut.bgeo.gz"); }, {"cut.bgeo.gz: ", "byte "});
  }
}

TEST(BgeoReader, DamagedFilesAreRefusedWithThePlace) {
  ScratchDir dir;
  auto refused = [&](const std::string& bytes, std::initializer_list<std::string_view> parts) {
    write_file(dir / "bad.bgeo", bytes);
    expect_input_error([&] { read_particles(dir / "bad.bgeo"); }, parts);
  };
  std::string whole = hand_made();
  refused("Bgeq" + whole.substr(4), {"bad.bgeo: byte 0: not a BGEO file"});
  refused(std::string("\x7fNSJ", 4) + whole.substr(4), {"byte 0: a binary JSON geometry"});
  std::string version = whole;
  version[8] = 4;
  refused(version, {"byte 4: BGEO version 'V' 4"});
  refused(bgeo_header(-1, 0, 0).str(), {"byte 9: header: -1 points"});
  refused(bgeo_header(0, 0, 0).str(), {"no particles"});
  // 2^31 - 1 points of 16 bytes in a file of 43.
  refused(bgeo_header(2147483647, 0, 0).str() + "ab", {"byte 41: 2147483647 points of 16 bytes cannot fit"});
  Bytes string_type = bgeo_header(1, 0, 1);
  houdini_string(string_type, "name").put(std::uint16_t{1}).put(std::int32_t{2});
  refused(string_type.str(), {"byte 41: point attribute 'name' has the string type (2)"});
  Bytes unknown = bgeo_header(1, 0, 1);
  houdini_string(unknown, "q").put(std::uint16_t{1}).put(std::int32_t{9});
  refused(unknown.str(), {"byte 41: point attribute 'q' has unknown type 9"});
  Bytes nan = bgeo_header(1, 0, 0);
  nan.put(0.0f).put(std::numeric_limits<float>::quiet_NaN()).put(0.0f).put(1.0f);
  refused(nan.str() + std::string("\0\xff", 2), {"byte 45: point 0: y is nan"});
  std::string end = whole;
  end.back() = '\x7f';
  refused(end, {"expected the end marker 00 ff"});
  refused(std::string("\x1f\x8b\x08\x00", 4) + "garbage-that-is-no-deflate-stream",
          {"bad.bgeo: gzip stream"});
}

TEST(BgeoWriter, CoordinatesBeyondFloat32AreRefusedAndNothingIsWritten) {
  ScratchDir dir;
  ParticleData data;
  data.dim = 3;
  data.coordinates = {0, 0, 0, 1e39, 0, 0};
  expect_input_error([&] { write_particles(dir / "far.bgeo", data, {}); },
                     {"far.bgeo: particle 1: x = 1e+39 is beyond float32"});
  EXPECT_TRUE(dir.entries().empty());
}

}  // namespace
}  // namespace brink::io::test
