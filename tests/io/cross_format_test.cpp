// Conversions between formats keep attribute names and values.
#include <array>

#include "ply_fixtures.hpp"
#include "vtk_fixtures.hpp"

namespace brink::io::test {
namespace {

TEST(CrossFormat, PlyToVtkToPlyKeepsNamesTypesAndValues) {
  ScratchDir dir;
  write_file(dir / "in.ply", ply_fixture(PlyEncoding::big));
  const ParticleData ply = read_particles(dir / "in.ply");
  write_particles(dir / "mid.vtk", ply, {});
  const ParticleData vtk = read_particles(dir / "mid.vtk");
  expect_same_particles(vtk, ply);
  write_particles(dir / "out.ply", vtk, {});
  expect_same_particles(read_particles(dir / "out.ply"), ply);
}

TEST(CrossFormat, VtkToPlyToVtkKeepsMultiComponentArrays) {
  ScratchDir dir;
  write_file(dir / "in.vtk", vtk_ascii_polydata());
  const ParticleData vtk = read_particles(dir / "in.vtk");
  write_particles(dir / "mid.ply", vtk, {});
  const ParticleData ply = read_particles(dir / "mid.ply");
  const auto info = describe_attributes(ply);
  ASSERT_EQ(info.size(), 7u);
  EXPECT_EQ(info[2].name, "vel");
  EXPECT_EQ(info[2].components, 3);
  EXPECT_EQ(info[6].name, "my_name");  // PLY names are single words
  EXPECT_EQ(find_attribute(ply, "vel")->bytes, find_attribute(vtk, "vel")->bytes);
  EXPECT_EQ(find_attribute(ply, "tags")->bytes, find_attribute(vtk, "tags")->bytes);
  write_particles(dir / "out.vtk", ply, {});
  const ParticleData back = read_particles(dir / "out.vtk");
  EXPECT_EQ(back.coordinates, vtk.coordinates);
  EXPECT_EQ(find_attribute(back, "nrm")->bytes, find_attribute(vtk, "nrm")->bytes);
  EXPECT_EQ(find_attribute(back, "id")->type, AttributeType::int32);
}

TEST(CrossFormat, TextColumnsBecomeNamedAttributes) {
  ScratchDir dir;
  write_file(dir / "in.csv", "x;y;rho\n0.5;1.5;1000.25\n-2;3;999.75\n");
  const ParticleData text = read_particles(dir / "in.csv", dim_option(2));
  const std::array<std::uint8_t, 2> boundary = {0, 1};
  const LabelColumn labels[] = {{"boundary", boundary}};
  write_particles(dir / "out.ply", text, labels);
  write_particles(dir / "out.vtk", text, labels);
  const ParticleData ply = read_particles(dir / "out.ply");
  EXPECT_EQ(ply.dim, 2);
  EXPECT_EQ(ply.coordinates, text.coordinates);
  ASSERT_NE(find_attribute(ply, "rho"), nullptr);
  EXPECT_EQ(find_attribute(ply, "rho")->get<double>(1), 999.75);
  const ParticleData vtk = read_particles(dir / "out.vtk", dim_option(2));
  EXPECT_EQ(vtk.coordinates, text.coordinates);
  EXPECT_EQ(find_attribute(vtk, "rho")->get<double>(0), 1000.25);
  EXPECT_EQ(find_attribute(vtk, "boundary")->get<std::uint8_t>(1), 1);
}

}  // namespace
}  // namespace brink::io::test
