// VTK output: legacy BINARY UNSTRUCTURED_GRID layout, exact VTK -> VTK round trips, labels and the keep mask.
#include <array>

#include "vtk_fixtures.hpp"

namespace brink::io::test {
namespace {

TEST(VtkWriter, LayoutIsAnUnstructuredGridOfVertexCellsWithDoublePointsAndLabelScalars) {
  ScratchDir dir;
  write_file(dir / "in.vtk", vtk_binary_polydata(4));
  const ParticleData data = read_particles(dir / "in.vtk");
  const std::array<std::uint8_t, 4> boundary = {1, 0, 0, 1};
  const LabelColumn labels[] = {{"boundary", boundary}};
  write_particles(dir / "out.vtk", data, labels);
  const std::string bytes = read_file(dir / "out.vtk");
  EXPECT_TRUE(bytes.starts_with(
      "# vtk DataFile Version 3.0\nbrink particles from in.vtk\nBINARY\nDATASET UNSTRUCTURED_GRID\n"
      "POINTS 4 double\n"));
  // Big-endian doubles: particle 1's x is 0.5.
  const std::size_t points = bytes.find("POINTS 4 double\n") + 16;
  Bytes half(true);
  half.put(0.5);
  EXPECT_EQ(bytes.substr(points + 24, 8), half.str());
  // Cells (1, i) and CELL_TYPES all VTK_VERTEX (1), big-endian int32.
  const std::size_t cells = bytes.find("\nCELLS 4 8\n");
  ASSERT_NE(cells, std::string::npos);
  Bytes cell(true);
  cell.put(std::int32_t{1});
  cell.put(std::int32_t{2});
  EXPECT_EQ(bytes.substr(cells + 11 + 16, 8), cell.str());
  const std::size_t types = bytes.find("\nCELL_TYPES 4\n");
  ASSERT_NE(types, std::string::npos);
  Bytes vertex(true);
  for (int i = 0; i < 4; ++i) vertex.put(std::int32_t{1});
  EXPECT_EQ(bytes.substr(types + 14, 16), vertex.str());
  EXPECT_NE(bytes.find("\nPOINT_DATA 4\nSCALARS Idp unsigned_int 1\nLOOKUP_TABLE default\n"),
            std::string::npos);
  EXPECT_NE(bytes.find("\nVECTORS Vel float\n"), std::string::npos);
  const std::size_t label = bytes.find("\nSCALARS boundary unsigned_char 1\nLOOKUP_TABLE default\n");
  ASSERT_NE(label, std::string::npos);
  EXPECT_EQ(bytes.substr(label + 55), std::string("\x01\x00\x00\x01\n", 5));
}

TEST(VtkWriter, RoundTripIsBitExactForEveryInputKind) {
  ScratchDir dir;
  const std::string inputs[] = {vtk_ascii_polydata(), vtk_binary_polydata(6), vtk_binary_unstructured(5),
                                vtk_binary_51(4)};
  for (const std::string& input : inputs) {
    write_file(dir / "in.vtk", input);
    const ParticleData data = read_particles(dir / "in.vtk");
    write_particles(dir / "out.vtk", data, {});
    const ParticleData back = read_particles(dir / "out.vtk");
    expect_same_particles(back, data);
    // Roles survive, except that NORMALS come back as VECTORS: brink writes no NORMALS section, which
    // meshio refuses (ParaView's Glyph orients by the vectors).
    for (std::size_t i = 0; i < store_of(data).items.size(); ++i) {
      const AttributeRole role = store_of(data).items[i].role;
      EXPECT_EQ(store_of(back).items[i].role, role == AttributeRole::normals ? AttributeRole::vectors : role)
          << store_of(data).items[i].name;
    }
    write_particles(dir / "again.vtk", back, {});
    // Apart from the title, writing what was read back reproduces the file byte for byte.
    const std::string again = read_file(dir / "again.vtk");
    const std::string out = read_file(dir / "out.vtk");
    EXPECT_EQ(again.substr(again.find("\nBINARY\n")), out.substr(out.find("\nBINARY\n")));
  }
}

TEST(VtkWriter, KeepMaskAndLabels) {
  ScratchDir dir;
  write_file(dir / "in.vtk", vtk_binary_unstructured(5));
  const ParticleData data = read_particles(dir / "in.vtk");
  const std::array<std::uint8_t, 5> boundary = {1, 0, 1, 0, 1};
  const LabelColumn labels[] = {{"boundary", boundary}};
  write_particles(dir / "kept.vtk", data, labels, keep_option(boundary));
  const ParticleData back = read_particles(dir / "kept.vtk");
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(back.coordinates[3 * 2], data.coordinates[3 * 4]);
  EXPECT_EQ(find_attribute(back, "id")->get<std::uint32_t>(1), 14u);
  EXPECT_EQ(find_attribute(back, "velocity")->get<float>(3 * 1 + 1), 3.0f);
  EXPECT_EQ(find_attribute(back, "serial")->get<std::int64_t>(2), -9000000000000000000LL + 4);
  const Attribute* label = find_attribute(back, "boundary");
  ASSERT_NE(label, nullptr);
  EXPECT_EQ(label->type, AttributeType::uint8);
  EXPECT_EQ(label->bytes, (std::vector<std::byte>(3, std::byte{1})));
}

TEST(VtkWriter, TwoDimensionalDataGetsZeroZ) {
  ScratchDir dir;
  ParticleData data;
  data.dim = 2;
  data.coordinates = {1.5, 2.5, -3.5, 4.5};
  write_particles(dir / "flat.vtk", data, {});
  const ParticleData as_3d = read_particles(dir / "flat.vtk");
  EXPECT_EQ(as_3d.coordinates, (std::vector<double>{1.5, 2.5, 0, -3.5, 4.5, 0}));
  EXPECT_EQ(read_particles(dir / "flat.vtk", dim_option(2)).coordinates, data.coordinates);
}

TEST(VtkWriter, NamesWithSpacesAreEncodedAndDecoded) {
  ScratchDir dir;
  write_file(dir / "in.vtk", vtk_ascii_polydata());
  const ParticleData data = read_particles(dir / "in.vtk");
  write_particles(dir / "out.vtk", data, {});
  EXPECT_NE(read_file(dir / "out.vtk").find("SCALARS my%20name float 1\n"), std::string::npos);
  EXPECT_NE(find_attribute(read_particles(dir / "out.vtk"), "my name"), nullptr);
}

}  // namespace
}  // namespace brink::io::test
