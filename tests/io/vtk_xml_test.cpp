// VTK XML pieces that VTK's Python writers do not make on demand (their tests are in
// python/tests/test_vtk_xml.py): base64 runs padded one after another, several Pieces, InformationKey
// children, brink's own round trip with a keep mask and a time, and its 2-D mark (FieldData
// brink_dimension) read back as 2-D from a .vtu, .vtp, .pvtu and a share of a file.
#include <gtest/gtest.h>

#include <array>
#include <random>
#include <string>

#include "io/core/base64.hpp"
#include "io/io_test_support.hpp"
#include "io/partial_read.hpp"

namespace brink::io::test {
namespace {

std::string encode(std::string_view bytes) {
  std::string out;
  append_base64(out, bytes.data(), bytes.size());
  return out;
}

TEST(Base64, SeparatelyPaddedRunsDecodeAsOneByteString) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    std::string a(rng() % 9, '\0'), b(rng() % 40, '\0');
    for (char& c : a) c = static_cast<char>(rng());
    for (char& c : b) c = static_cast<char>(rng());
    std::string text = encode(a) + "\n  " + encode(b);
    Base64Reader reader(text);
    std::string got(a.size() + b.size(), '\0');
    // Read in uneven pieces, as the header and the data are.
    const std::size_t split = a.size() + b.size() == 0 ? 0 : rng() % (a.size() + b.size() + 1);
    ASSERT_EQ(reader.read(reinterpret_cast<std::byte*>(got.data()), split), Base64Reader::Status::ok);
    ASSERT_EQ(reader.read(reinterpret_cast<std::byte*>(got.data() + split), got.size() - split),
              Base64Reader::Status::ok);
    EXPECT_EQ(got, a + b);
    std::byte more;
    EXPECT_EQ(reader.read(&more, 1), Base64Reader::Status::end);
  }
}

TEST(Base64, BadCharacterAndMisplacedPaddingAreReported) {
  std::byte out[6];
  for (const char* text : {"AB*D", "A===", "AB=DAAAA"}) {
    Base64Reader reader(text);
    EXPECT_EQ(reader.read(out, 6), Base64Reader::Status::bad_character) << text;
  }
}

std::string two_pieces() {
  return R"(<?xml version="1.0"?>
<VTKFile type="PolyData" version="1.0" byte_order="LittleEndian">
  <PolyData>
    <FieldData><DataArray type="Float32" Name="TimeValue" NumberOfTuples="1" format="ascii">2.5</DataArray></FieldData>
    <Piece NumberOfPoints="2" NumberOfVerts="0">
      <PointData Vectors="v">
        <DataArray type="Int16" Name="id" format="ascii">7 -8</DataArray>
        <DataArray type="Float64" Name="v" NumberOfComponents="3" format="ascii">1 2 3 4 5 6</DataArray>
      </PointData>
      <Points>
        <DataArray type="Float32" NumberOfComponents="3" format="ascii">
          0 0 0 1 0 0
          <InformationKey name="L2_NORM_RANGE" location="vtkDataArray" length="2">
            <Value index="0">0</Value><Value index="1">1</Value>
          </InformationKey>
        </DataArray>
      </Points>
    </Piece>
    <Piece NumberOfPoints="1">
      <PointData>
        <DataArray type="Float64" Name="v" NumberOfComponents="3" format="ascii">7 8 9</DataArray>
        <DataArray type="Int16" Name="id" format="ascii">9</DataArray>
      </PointData>
      <Points><DataArray type="Float64" NumberOfComponents="3" format="ascii">0 2 0</DataArray></Points>
    </Piece>
  </PolyData>
</VTKFile>
)";
}

TEST(VtkXml, PiecesAreJoinedInFileOrderAndTheTimeIsRead) {
  ScratchDir dir;
  write_file(dir / "two.vtp", two_pieces());
  const ParticleData data = read_particles(dir / "two.vtp");
  ASSERT_EQ(data.size(), 3u);
  EXPECT_EQ(data.coordinates[3], 1.0);
  EXPECT_EQ(data.coordinates[7], 2.0);
  ASSERT_TRUE(data.time.has_value());
  EXPECT_EQ(*data.time, 2.5);
  const Attribute* id = find_attribute(data, "id");
  ASSERT_NE(id, nullptr);
  EXPECT_EQ(id->type, AttributeType::int16);
  EXPECT_EQ(id->get<std::int16_t>(1), -8);
  EXPECT_EQ(id->get<std::int16_t>(2), 9);
  const Attribute* v = find_attribute(data, "v");
  ASSERT_NE(v, nullptr);
  EXPECT_EQ(v->role, AttributeRole::vectors);
  EXPECT_EQ(v->get<double>(8), 9.0);
}

TEST(VtkXml, PiecesWithDifferentArraysAreRefused) {
  ScratchDir dir;
  std::string text = two_pieces();
  text.replace(text.rfind("Name=\"id\""), 9, "Name=\"ix\"");
  write_file(dir / "bad.vtp", text);
  expect_input_error([&] { read_particles(dir / "bad.vtp"); },
                     {"bad.vtp", "line 19", "lacks the point array 'id'"});
}

TEST(VtkXml, WrittenFilesReadBackExactlyWithKeepMaskTimeAndCompression) {
  ScratchDir dir;
  write_file(dir / "two.vtp", two_pieces());
  const ParticleData data = read_particles(dir / "two.vtp");
  const std::array<std::uint8_t, 3> keep = {1, 0, 1};
  const LabelColumn labels[] = {{"boundary", keep}};
  for (const char* name : {"out.vtu", "out.vtp"}) {
    for (const bool compress : {false, true}) {
      WriteOptions options = keep_option(keep);
      options.compress = compress;
      write_particles(dir / name, data, labels, options);
      const ParticleData back = read_particles(dir / name);
      ASSERT_EQ(back.size(), 2u);
      EXPECT_EQ(back.coordinates[4], 2.0);
      EXPECT_EQ(*back.time, 2.5);
      EXPECT_EQ(find_attribute(back, "id")->get<std::int16_t>(1), 9);
      EXPECT_EQ(find_attribute(back, "v")->role, AttributeRole::vectors);
      EXPECT_EQ(find_attribute(back, "boundary")->get<std::uint8_t>(1), 1);
    }
  }
}

// A Piece of no points whose arrays are appended raw: each array is a header saying 0 bytes and no data
// (fuzz find: the empty copy passed a null pointer to memcpy, which UBSan reports). Alone: no particles;
// beside a piece with points: read as that piece.
std::string empty_appended_piece(bool with_points) {
  std::string text =
      R"(<VTKFile type="UnstructuredGrid" version="1.0" byte_order="LittleEndian" header_type="UInt64">
<UnstructuredGrid>
<Piece NumberOfPoints="0" NumberOfCells="0">
<PointData><DataArray type="Int32" Name="id" format="appended" offset="0"/></PointData>
<Points><DataArray type="Float64" NumberOfComponents="3" format="appended" offset="8"/></Points>
</Piece>
)";
  if (with_points)
    text += R"(<Piece NumberOfPoints="1" NumberOfCells="0">
<PointData><DataArray type="Int32" Name="id" format="ascii">4</DataArray></PointData>
<Points><DataArray type="Float64" NumberOfComponents="3" format="ascii">1 2 3</DataArray></Points>
</Piece>
)";
  text += "</UnstructuredGrid>\n<AppendedData encoding=\"raw\">_";
  text += std::string(16, '\0');
  return text + "</AppendedData></VTKFile>\n";
}

TEST(VtkXml, PiecesOfNoPointsWithAppendedArrays) {
  ScratchDir dir;
  write_file(dir / "empty.vtu", empty_appended_piece(false));
  expect_input_error([&] { read_particles(dir / "empty.vtu"); }, {"empty.vtu", "no particles"});
  write_file(dir / "one.vtu", empty_appended_piece(true));
  const ParticleData one = read_particles(dir / "one.vtu");
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one.coordinates[2], 3.0);
  EXPECT_EQ(find_attribute(one, "id")->get<std::int32_t>(0), 4);
}

TEST(VtkXml, OtherDataSetsAndCompressorsAreNamed) {
  ScratchDir dir;
  write_file(dir / "image.vti", "<VTKFile type=\"ImageData\"><ImageData/></VTKFile>");
  expect_input_error([&] { read_particles(dir / "image.vti", format_option("vtkxml")); },
                     {"image.vti", "line 1", "ImageData", "not supported"});
  write_file(dir / "lz4.vtu", "<VTKFile type=\"UnstructuredGrid\" compressor=\"vtkLZ4DataCompressor\"/>");
  expect_input_error([&] { read_particles(dir / "lz4.vtu"); }, {"lz4.vtu", "vtkLZ4DataCompressor", "zlib"});
}

ParticleData planar(std::size_t n) {
  ParticleData data;
  data.dim = 2;
  for (std::size_t i = 0; i < n; ++i) {
    data.coordinates.push_back(0.25 * static_cast<double>(i));
    data.coordinates.push_back(-1.5 + static_cast<double>(i * i));
  }
  return data;
}

TEST(VtkXml, TwoDimensionalFilesAreMarkedAndReadBackAs2d) {
  ScratchDir dir;
  const ParticleData data = planar(5);
  for (const char* name : {"flat.vtu", "flat.vtp"}) {
    for (const bool compress : {false, true}) {
      WriteOptions options;
      options.compress = compress;
      write_particles(dir / name, data, {}, options);
      EXPECT_NE(read_file(dir / name).find("Name=\"brink_dimension\""), std::string::npos);
      const ParticleData back = read_particles(dir / name);
      EXPECT_EQ(back.dim, 2) << name;
      EXPECT_EQ(back.coordinates, data.coordinates) << name;
      // Forced 3-D: the file's points, z = 0.
      const ParticleData three = read_particles(dir / name, dim_option(3));
      ASSERT_EQ(three.dim, 3);
      EXPECT_EQ(three.coordinates[3], data.coordinates[2]);
      EXPECT_EQ(three.coordinates[5], 0.0);
    }
  }
  // A 3-D frame carries no mark; a file without one (every file before it) reads as 3-D.
  ParticleData solid;
  solid.coordinates = {1, 2, 3, 4, 5, 6};
  write_particles(dir / "solid.vtu", solid, {});
  EXPECT_EQ(read_file(dir / "solid.vtu").find("brink_dimension"), std::string::npos);
  EXPECT_EQ(read_particles(dir / "solid.vtu").dim, 3);
}

TEST(VtkXml, TwoDimensionalPiecesAndSharesReadAs2d) {
  ScratchDir dir;
  const ParticleData data = planar(6);
  ParticleData first = data, second = data;
  first.coordinates.resize(6);
  second.coordinates.erase(second.coordinates.begin(), second.coordinates.begin() + 6);
  const std::vector<std::filesystem::path> pieces = {dir / "p0.vtu", dir / "p1.vtu"};
  write_particles(pieces[0], first, {});
  write_particles(pieces[1], second, {});
  write_pvtu_index(dir / "run.pvtu", pieces, piece_arrays(pieces[0], first, {}));
  const ParticleData whole = read_particles(dir / "run.pvtu");
  EXPECT_EQ(whole.dim, 2);
  EXPECT_EQ(whole.coordinates, data.coordinates);
  // A rank's share of a raw appended file keeps the mark.
  write_particles(dir / "all.vtu", data, {});
  ASSERT_EQ(vtk_xml_point_range_count(dir / "all.vtu", {}), std::optional<std::size_t>(6));
  const ParticleData share = read_vtk_xml_point_range(dir / "all.vtu", 2, 5, {});
  EXPECT_EQ(share.dim, 2);
  EXPECT_EQ(share.coordinates,
            std::vector<double>(data.coordinates.begin() + 4, data.coordinates.begin() + 10));
}

TEST(VtkXml, AMarked2dFileWithAZOrABadDimensionIsRefused) {
  ScratchDir dir;
  const std::string head =
      R"(<VTKFile type="PolyData" version="1.0"><PolyData><FieldData>
<DataArray type="UInt8" Name="brink_dimension" NumberOfTuples="1" format="ascii">)";
  const std::string piece = R"(</DataArray></FieldData><Piece NumberOfPoints="2">
<Points><DataArray type="Float64" NumberOfComponents="3" format="ascii">0 0 0 1 1 )";
  write_file(dir / "z.vtp", head + "2" + piece + "0.5</DataArray></Points></Piece></PolyData></VTKFile>\n");
  expect_input_error([&] { read_particles(dir / "z.vtp"); }, {"z.vtp", "point 1", "z is 0.5", "marked 2-D"});
  EXPECT_EQ(read_particles(dir / "z.vtp", dim_option(3)).coordinates[5], 0.5);  // forced: as any file
  write_file(dir / "four.vtp", head + "4" + piece + "0</DataArray></Points></Piece></PolyData></VTKFile>\n");
  expect_input_error([&] { read_particles(dir / "four.vtp"); }, {"four.vtp", "brink_dimension", "is 4"});
}

}  // namespace
}  // namespace brink::io::test
