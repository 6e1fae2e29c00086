// Legacy VTK input: POLYDATA and UNSTRUCTURED_GRID in ASCII and BINARY, every array kind, skipped
// cells, and errors naming the section and index.
#include <cmath>

#include "vtk_fixtures.hpp"

namespace brink::io::test {
namespace {

ParticleData read_vtk_bytes(const ScratchDir& dir, std::string_view bytes, std::string_view name = "p.vtk",
                            ReadOptions options = {}) {
  write_file(dir / name, bytes);
  return read_particles(dir / name, options);
}

TEST(VtkReader, AsciiPolydataKeepsEveryPointArray) {
  ScratchDir dir;
  const ParticleData data = read_vtk_bytes(dir, vtk_ascii_polydata());
  EXPECT_EQ(data.dim, 3);
  EXPECT_EQ(data.coordinates, (std::vector<double>{0, 0, 0, 1, 0, 0, 0, 1, 0.5}));
  const auto info = describe_attributes(data);
  ASSERT_EQ(info.size(), 7u);
  const char* names[] = {"rho", "id", "vel", "nrm", "mass", "tags", "my name"};
  const char* types[] = {"float64", "int32", "float32", "float64", "float64", "uint8", "float32"};
  const int components[] = {1, 1, 3, 3, 1, 2, 1};
  for (std::size_t i = 0; i < info.size(); ++i) {
    EXPECT_EQ(info[i].name, names[i]);
    EXPECT_EQ(attribute_type_name(info[i].type), types[i]);
    EXPECT_EQ(info[i].components, components[i]);
  }
  EXPECT_EQ(find_attribute(data, "rho")->get<double>(1), 1001.5);
  EXPECT_EQ(find_attribute(data, "id")->get<std::int32_t>(0), -5);
  EXPECT_EQ(find_attribute(data, "vel")->as_double(2, 1), 8.0);
  EXPECT_EQ(find_attribute(data, "vel")->role, AttributeRole::vectors);
  EXPECT_EQ(find_attribute(data, "nrm")->role, AttributeRole::normals);
  EXPECT_EQ(find_attribute(data, "mass")->get<double>(2), 0.3);
  EXPECT_EQ(find_attribute(data, "tags")->get<std::uint8_t>(5), 6);
  EXPECT_EQ(find_attribute(data, "my name")->get<float>(2), 0.125f);
}

TEST(VtkReader, BinaryPolydataLikeDualSphysics) {
  ScratchDir dir;
  const ParticleData data = read_vtk_bytes(dir, vtk_binary_polydata(5));
  ASSERT_EQ(data.size(), 5u);
  EXPECT_EQ(data.coordinates[3 * 4 + 0], 2.0);
  EXPECT_EQ(data.coordinates[3 * 4 + 1], -4.0);
  EXPECT_EQ(data.coordinates[3 * 4 + 2], 0.25);
  EXPECT_EQ(find_attribute(data, "Idp")->get<std::uint32_t>(3), 4000000003u);
  EXPECT_EQ(find_attribute(data, "Vel")->get<float>(3 * 2), 2.0f);
  EXPECT_EQ(find_attribute(data, "Vel")->get<float>(3 * 2 + 2), -3.0f);
  EXPECT_EQ(find_attribute(data, "Rhop")->get<float>(4), 1004.0f);
  EXPECT_EQ(find_attribute(data, "Type")->get<std::uint8_t>(4), 1);
}

TEST(VtkReader, BinaryUnstructuredGridLikeSplishSplash) {
  ScratchDir dir;
  const ParticleData data = read_vtk_bytes(dir, vtk_binary_unstructured(4));
  ASSERT_EQ(data.size(), 4u);
  EXPECT_EQ(data.coordinates[3 * 3 + 1], 0.1 * 3);
  EXPECT_EQ(find_attribute(data, "id")->get<std::uint32_t>(3), 21u);
  EXPECT_EQ(find_attribute(data, "velocity")->components, 3);
  EXPECT_EQ(find_attribute(data, "velocity")->get<float>(3 * 3 + 1), 4.5f);
  EXPECT_EQ(find_attribute(data, "serial")->get<std::int64_t>(2), -9000000000000000000LL + 2);
}

TEST(VtkReader, AsciiUnstructuredGrid) {
  ScratchDir dir;
  const ParticleData data = read_vtk_bytes(
      dir,
      "# vtk DataFile Version 2.0\n\nascii\nDATASET UNSTRUCTURED_GRID\nPOINTS 2 double\n1 2 3\n4 5 6\n"
      "CELLS 2 4\n1 0\n1 1\nCELL_TYPES 2\n1\n1\nCELL_DATA 2\nSCALARS k int\nLOOKUP_TABLE default\n1 2\n"
      "POINT_DATA 2\nSCALARS rho float\nLOOKUP_TABLE default\n1.5 2.5\n");
  EXPECT_EQ(data.coordinates, (std::vector<double>{1, 2, 3, 4, 5, 6}));
  ASSERT_EQ(describe_attributes(data).size(), 1u);
  EXPECT_EQ(find_attribute(data, "rho")->get<float>(1), 2.5f);
}

TEST(VtkReader, Version51CellArraysAndMetadataAreSkipped) {
  ScratchDir dir;
  const ParticleData data = read_vtk_bytes(dir, vtk_binary_51(3));
  ASSERT_EQ(data.size(), 3u);
  EXPECT_EQ(data.coordinates[3 * 2 + 2], 6.0);
  const auto info = describe_attributes(data);
  ASSERT_EQ(info.size(), 1u);
  EXPECT_EQ(info[0].name, "p");
  EXPECT_EQ(info[0].components, 2);
  EXPECT_EQ(find_attribute(data, "p")->get<std::int16_t>(2 * 2), -2);
  EXPECT_EQ(find_attribute(data, "p")->get<std::int16_t>(2 * 2 + 1), 5);
}

TEST(VtkReader, ForcedTwoDimensionsTakesXAndY) {
  ScratchDir dir;
  ReadOptions drop = dim_option(2);
  drop.drop_z = true;  // the fixture's z varies: dropped on purpose
  const ParticleData data = read_vtk_bytes(dir, vtk_ascii_polydata(), "p.vtk", drop);
  EXPECT_EQ(data.dim, 2);
  EXPECT_EQ(data.coordinates, (std::vector<double>{0, 0, 1, 0, 0, 1}));
}

TEST(VtkReader, TruncatedBinaryNamesTheSectionAndValue) {
  ScratchDir dir;
  const std::string full = vtk_binary_polydata(10);
  const std::size_t points = full.find("POINTS 10 float\n") + 16;
  expect_input_error([&] { read_vtk_bytes(dir, full.substr(0, points + 4 * 17 + 2), "points.vtk"); },
                     {"points.vtk: POINTS value 17 of 30: unexpected end of file (truncated binary data)"});
  const std::size_t rhop = full.find("SCALARS Rhop float\nLOOKUP_TABLE default\n") + 40;
  expect_input_error(
      [&] { read_vtk_bytes(dir, full.substr(0, rhop + 4 * 6), "rhop.vtk"); },
      {"rhop.vtk: SCALARS 'Rhop' value 6 of 10: unexpected end of file (truncated binary data)"});
  const std::size_t cells = full.find("VERTICES 10 20\n") + 15;
  expect_input_error([&] { read_vtk_bytes(dir, full.substr(0, cells + 4 * 3), "cells.vtk"); },
                     {"cells.vtk: VERTICES value 3 of 20: unexpected end of file"});
}

TEST(VtkReader, InflatedCountsAreTruncationNotAllocation) {
  ScratchDir dir;
  expect_input_error(
      [&] {
        read_vtk_bytes(
            dir, "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\nPOINTS 999999999999 float\n1 2 3\n",
            "huge.vtk");
      },
      {"huge.vtk: POINTS value 3 of 2999999999997: unexpected end of file"});
}

TEST(VtkReader, MalformedFilesNameThePlace) {
  ScratchDir dir;
  expect_input_error([&] { read_vtk_bytes(dir, "hello\n", "magic.vtk"); },
                     {"magic.vtk", "not a legacy VTK file"});
  const std::string head = "# vtk DataFile Version 3.0\nt\nASCII\n";
  expect_input_error([&] { read_vtk_bytes(dir, head + "DATASET STRUCTURED_POINTS\n", "sp.vtk"); },
                     {"sp.vtk", "line 4", "STRUCTURED_POINTS is not supported"});
  expect_input_error(
      [&] {
        read_vtk_bytes(dir, head + "DATASET POLYDATA\nPOINTS 1 float\n0 0 0\nPOINT_DATA 2\n", "pd.vtk");
      },
      {"pd.vtk", "line 7", "POINT_DATA 2 for 1 points"});
  expect_input_error(
      [&] { read_vtk_bytes(dir, head + "DATASET POLYDATA\nPOINTS 1 float\n0 0 0\nBOGUS 1\n", "kw.vtk"); },
      {"kw.vtk", "line 7", "unknown keyword 'BOGUS'"});
  expect_input_error(
      [&] { read_vtk_bytes(dir, head + "DATASET POLYDATA\nPOINTS 2 float\n0 0 0\n1 x 1\n", "num.vtk"); },
      {"num.vtk", "line 7", "POINTS value 4", "'x' is not a number"});
  expect_input_error(
      [&] { read_vtk_bytes(dir, head + "DATASET POLYDATA\nPOINTS 2 float\n0 0 0\n1 1\n", "few.vtk"); },
      {"few.vtk", "POINTS value 5 of 6: unexpected end of file"});
  expect_input_error(
      [&] { read_vtk_bytes(dir, head + "DATASET POLYDATA\nPOINTS 2 double\n0 0 0\n1 nan 1\n", "nan.vtk"); },
      {"nan.vtk", "POINTS point 1: y is nan"});
  expect_input_error([&] { read_vtk_bytes(dir, head + "DATASET POLYDATA\nPOINTS 0 float\n", "zero.vtk"); },
                     {"zero.vtk", "no particles"});
  expect_input_error([&] { read_vtk_bytes(dir, head + "DATASET POLYDATA\n", "nopoints.vtk"); },
                     {"nopoints.vtk", "no POINTS"});
  expect_input_error([&] { read_vtk_bytes(dir, head + "DATASET POLYDATA\nPOINTS 1 string\n", "type.vtk"); },
                     {"type.vtk", "line 5", "unsupported data type 'string'"});
}

}  // namespace
}  // namespace brink::io::test
