// PLY output: header layout, exact round trips of every attribute type, labels and the keep mask.
#include <array>
#include <cstring>

#include "ply_fixtures.hpp"
#include "vtk_fixtures.hpp"

namespace brink::io::test {
namespace {

std::string header_of(const std::string& bytes) {
  return bytes.substr(0, bytes.find("end_header\n") + 11);
}

TEST(PlyWriter, HeaderListsPositionsAttributesAndLabels) {
  ScratchDir dir;
  write_file(dir / "in.ply", ply_fixture(PlyEncoding::big));
  const ParticleData data = read_particles(dir / "in.ply");
  const std::array<std::uint8_t, 3> boundary = {1, 0, 1};
  const LabelColumn labels[] = {{"boundary", boundary}};
  write_particles(dir / "out.ply", data, labels);
  EXPECT_EQ(
      header_of(read_file(dir / "out.ply")),
      "ply\nformat binary_little_endian 1.0\ncomment written by brink\nelement vertex 3\n"
      "property double x\nproperty double y\nproperty double z\nproperty uint8 flag\nproperty int16 s\n"
      "property uint32 id\nproperty double rho\nproperty int8 c\nproperty uint8 boundary\nend_header\n");
  const std::size_t record = 3 * 8 + 1 + 2 + 4 + 8 + 1 + 1;
  EXPECT_EQ(read_file(dir / "out.ply").size(), header_of(read_file(dir / "out.ply")).size() + 3 * record);
}

TEST(PlyWriter, RoundTripIsBitExactAndAddsLabels) {
  ScratchDir dir;
  for (const PlyEncoding encoding : {PlyEncoding::ascii, PlyEncoding::little, PlyEncoding::big}) {
    write_file(dir / "in.ply", ply_fixture(encoding));
    const ParticleData data = read_particles(dir / "in.ply");
    const std::array<std::uint8_t, 3> boundary = {1, 0, 1};
    const std::array<std::uint8_t, 3> layer = {2, 255, 0};
    const LabelColumn labels[] = {{"boundary", boundary}, {"layer", layer}};
    write_particles(dir / "out.ply", data, labels);
    const ParticleData back = read_particles(dir / "out.ply");
    EXPECT_EQ(back.coordinates, data.coordinates);
    const auto& items = store_of(back).items;
    ASSERT_EQ(items.size(), store_of(data).items.size() + 2);
    for (std::size_t i = 0; i < store_of(data).items.size(); ++i) {
      EXPECT_EQ(items[i].name, store_of(data).items[i].name);
      EXPECT_EQ(items[i].type, store_of(data).items[i].type);
      EXPECT_EQ(items[i].bytes, store_of(data).items[i].bytes);
    }
    EXPECT_EQ(find_attribute(back, "boundary")->get<std::uint8_t>(1), 0);
    EXPECT_EQ(find_attribute(back, "layer")->get<std::uint8_t>(1), 255);
    // Writing what was read back reproduces the file byte for byte.
    write_particles(dir / "again.ply", back, {});
    EXPECT_EQ(read_file(dir / "again.ply"), read_file(dir / "out.ply"));
  }
}

TEST(PlyWriter, MultiComponentAndSixtyFourBitAttributes) {
  ScratchDir dir;
  write_file(dir / "in.vtk", vtk_binary_unstructured(3));
  const ParticleData data = read_particles(dir / "in.vtk");
  write_particles(dir / "out.ply", data, {});
  const std::string header = header_of(read_file(dir / "out.ply"));
  EXPECT_NE(
      header.find("property float32 velocity_0\nproperty float32 velocity_1\nproperty float32 velocity_2\n"),
      std::string::npos);
  EXPECT_NE(header.find("property double serial\n"), std::string::npos);  // PLY has no 64-bit integers
  const ParticleData back = read_particles(dir / "out.ply");
  EXPECT_EQ(find_attribute(back, "velocity")->components, 3);
  EXPECT_EQ(find_attribute(back, "velocity")->bytes, find_attribute(data, "velocity")->bytes);
  EXPECT_EQ(find_attribute(back, "serial")->get<double>(1),
            static_cast<double>(find_attribute(data, "serial")->get<std::int64_t>(1)));
  // A PLY -> PLY round trip of the joined attribute is exact.
  write_particles(dir / "again.ply", back, {});
  expect_same_particles(read_particles(dir / "again.ply"), back);
}

TEST(PlyWriter, KeepMaskWritesOnlySelectedParticles) {
  ScratchDir dir;
  write_file(dir / "in.ply", ply_fixture(PlyEncoding::little));
  const ParticleData data = read_particles(dir / "in.ply");
  const std::array<std::uint8_t, 3> boundary = {0, 1, 1};
  const std::array<std::uint8_t, 3> keep = {1, 0, 3};
  const LabelColumn labels[] = {{"boundary", boundary}};
  write_particles(dir / "kept.ply", data, labels, keep_option(keep));
  const ParticleData back = read_particles(dir / "kept.ply");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back.coordinates[3], data.coordinates[6]);
  EXPECT_EQ(find_attribute(back, "id")->get<std::uint32_t>(0), ply_vertices[0].id);
  EXPECT_EQ(find_attribute(back, "id")->get<std::uint32_t>(1), ply_vertices[2].id);
  EXPECT_EQ(find_attribute(back, "boundary")->get<std::uint8_t>(0), 0);
  EXPECT_EQ(find_attribute(back, "boundary")->get<std::uint8_t>(1), 1);
}

TEST(PlyWriter, TwoDimensionalDataHasZeroZAndReadsBackAsTwoDimensional) {
  ScratchDir dir;
  ParticleData data;
  data.dim = 2;
  data.coordinates = {0.25, -8.0, 1e-300, 3.5};
  write_particles(dir / "flat.ply", data, {});
  const std::string bytes = read_file(dir / "flat.ply");
  const std::string header = header_of(bytes);
  // vtkPLYReader (ParaView) crashes on a vertex without z and meshio refuses one: z is written as 0.
  EXPECT_NE(header.find("property double x\nproperty double y\nproperty double z\n"), std::string::npos);
  EXPECT_NE(header.find("\ncomment brink: 2-D data, z = 0\n"), std::string::npos);
  ASSERT_EQ(bytes.size(), header.size() + 2 * 24);
  double z[2];
  std::memcpy(&z[0], bytes.data() + header.size() + 16, 8);
  std::memcpy(&z[1], bytes.data() + header.size() + 40, 8);
  EXPECT_EQ(z[0], 0.0);
  EXPECT_EQ(z[1], 0.0);
  // brink reads its own 2-D file as 2-D again (z is no attribute), or as 3-D when told.
  const ParticleData back = read_particles(dir / "flat.ply");
  EXPECT_EQ(back.dim, 2);
  EXPECT_EQ(back.coordinates, data.coordinates);
  EXPECT_EQ(back.attributes, nullptr);
  EXPECT_EQ(read_particles(dir / "flat.ply", dim_option(2)).attributes, nullptr);
  EXPECT_EQ(read_particles(dir / "flat.ply", dim_option(3)).coordinates,
            (std::vector<double>{0.25, -8.0, 0.0, 1e-300, 3.5, 0.0}));
  // A marked file whose z is not 0 was changed by something else: refused, not guessed.
  std::string changed = bytes;
  const double one = 1.0;
  std::memcpy(changed.data() + header.size() + 40, &one, 8);
  write_file(dir / "changed.ply", changed);
  expect_input_error([&] { read_particles(dir / "changed.ply"); }, {"changed.ply: vertex 1: z is not 0"});
}

TEST(PlyWriter, LabelColoursAreTheOnePropertyVtkKeeps) {
  ScratchDir dir;
  write_file(dir / "in.ply", ply_fixture(PlyEncoding::little));
  const ParticleData data = read_particles(dir / "in.ply");
  const std::array<std::uint8_t, 3> boundary = {1, 0, 2};
  const LabelColumn labels[] = {{"boundary", boundary}};
  WriteOptions options;
  options.label_colours = true;
  write_particles(dir / "out.ply", data, labels, options);
  EXPECT_NE(
      header_of(read_file(dir / "out.ply"))
          .find("property uint8 boundary\nproperty uint8 red\nproperty uint8 green\nproperty uint8 blue\n"),
      std::string::npos);
  const ParticleData back = read_particles(dir / "out.ply");
  const std::uint8_t expected[3][3] = {{215, 25, 28}, {190, 190, 190}, {44, 123, 182}};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(find_attribute(back, "red")->get<std::uint8_t>(i), expected[i][0]);
    EXPECT_EQ(find_attribute(back, "green")->get<std::uint8_t>(i), expected[i][1]);
    EXPECT_EQ(find_attribute(back, "blue")->get<std::uint8_t>(i), expected[i][2]);
  }
  EXPECT_EQ(find_attribute(back, "boundary")->get<std::uint8_t>(2), 2);
  expect_input_error([&] { write_particles(dir / "none.ply", data, {}, options); },
                     {"none.ply: label colours asked for, but there is no label column"});
}

TEST(PlyWriter, LabelReplacesAnAttributeOfTheSameName) {
  ScratchDir dir;
  write_file(dir / "in.ply", ply_fixture(PlyEncoding::little));
  const ParticleData data = read_particles(dir / "in.ply");
  const std::array<std::uint8_t, 3> fresh = {9, 8, 7};
  const LabelColumn labels[] = {{"flag", fresh}};
  write_particles(dir / "out.ply", data, labels);
  const ParticleData back = read_particles(dir / "out.ply");
  const auto info = describe_attributes(back);
  EXPECT_EQ(std::count_if(info.begin(), info.end(), [](const AttributeInfo& a) { return a.name == "flag"; }),
            1);
  EXPECT_EQ(find_attribute(back, "flag")->get<std::uint8_t>(2), 7);
}

}  // namespace
}  // namespace brink::io::test
