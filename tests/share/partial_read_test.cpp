// The shares an MPI rank reads on its own: every split of a binary PLY into vertex ranges gives back
// exactly the particles (coordinates and every attribute's bytes) the whole-file reader gives, with
// messages naming the vertex's index in the whole file; the same for point ranges of a raw appended
// .vtu (hyperslabs of a PySPH HDF5 file: partial_read_hdf5_test.cpp); a .pvtu reads as its pieces
// joined in order, empty ones included.
#include "io/partial_read.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <random>

#include "brink/error.hpp"
#include "io/core/attribute_store.hpp"
#include "share/share_slices.hpp"

namespace brink {
namespace {

using test::expect_slice;
using test::TempDir;
namespace fs = std::filesystem;

template <class T>
io::AttributeValues values(const std::string& name, io::AttributeType type, int components,
                           const std::vector<T>& v) {
  return {{name, type, components}, std::as_bytes(std::span<const T>(v))};
}

// Random particles with attributes of several types, one of them multi-component.
io::ParticleData particles(std::size_t n, int dim, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-5.0, 5.0);
  io::ParticleData data;
  data.dim = dim;
  for (std::size_t i = 0; i < n * dim; ++i) data.coordinates.push_back(u(rng));
  std::vector<float> rho(n);
  std::vector<std::int32_t> id(n);
  std::vector<std::uint8_t> tag(n);
  std::vector<double> velocity(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    rho[i] = static_cast<float>(u(rng));
    id[i] = static_cast<std::int32_t>(rng());
    tag[i] = static_cast<std::uint8_t>(rng());
    for (int k = 0; k < 3; ++k) velocity[3 * i + k] = u(rng);
  }
  const std::vector<io::AttributeValues> all = {
      values("rho", brink::io::AttributeType::float32, 1, rho),
      values("id", brink::io::AttributeType::int32, 1, id),
      values("tag", brink::io::AttributeType::uint8, 1, tag),
      values("velocity", brink::io::AttributeType::float64, 3, velocity)};
  io::set_attributes(data, all);
  return data;
}

// Every split into P equal ranges, P = 1 .. 5, and a few ranges of one vertex.
void expect_every_split_reads_back(const fs::path& path, const io::ReadOptions& options = {}) {
  const io::ParticleData whole = io::read_particles(path, options);
  const auto count = io::ply_vertex_range_count(path);
  ASSERT_TRUE(count.has_value()) << path;
  ASSERT_EQ(*count, whole.size());
  for (std::size_t parts = 1; parts <= 5; ++parts)
    for (std::size_t r = 0; r < parts; ++r) {
      const std::size_t begin = *count * r / parts, end = *count * (r + 1) / parts;
      expect_slice(io::read_ply_vertex_range(path, begin, end, options), whole, begin, end);
    }
  for (const std::size_t i : {std::size_t{0}, *count / 2, *count - 1})
    expect_slice(io::read_ply_vertex_range(path, i, i + 1, options), whole, i, i + 1);
}

TEST(PartialRead, EveryVertexRangeOfABrinkPlyIsTheWholeReadersSlice) {
  const TempDir dir;
  io::write_particles(dir / "f3.ply", particles(1001, 3, 1), {});
  io::write_particles(dir / "f2.ply", particles(777, 2, 2), {});  // brink's 2-D mark: z = 0, read as 2-D
  expect_every_split_reads_back(dir / "f3.ply");
  expect_every_split_reads_back(dir / "f2.ply");
  EXPECT_EQ(io::read_ply_vertex_range(dir / "f2.ply", 3, 9, {}).dim, 2);
  io::ReadOptions three;
  three.dim = 3;
  expect_every_split_reads_back(dir / "f2.ply", three);
  // --dim 2 --drop-z on a 3-D file: the ranges too keep z as an attribute, as the whole file does.
  io::ReadOptions dropped;
  dropped.dim = 2;
  dropped.drop_z = true;
  expect_every_split_reads_back(dir / "f3.ply", dropped);
  EXPECT_EQ(io::read_ply_vertex_range(dir / "f3.ply", 0, 5, dropped).dim, 2);
}

// A big-endian PLY of float vertices with a short attribute, after an element of fixed-size
// records and before one with lists (which the ranges never reach).
void write_big_endian(const fs::path& path, std::size_t n, std::size_t nan_at) {
  std::string s =
      "ply\nformat binary_big_endian 1.0\ncomment made by hand\nelement camera 2\nproperty float a\n"
      "property uchar b\nelement vertex " +
      std::to_string(n) +
      "\nproperty float x\nproperty float y\nproperty float z\nproperty short s\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const auto put = [&](const void* p, std::size_t size) {
    const char* c = static_cast<const char*>(p);
    for (std::size_t k = size; k-- > 0;) s += c[k];  // host little endian to big endian
  };
  for (int c = 0; c < 2; ++c) {
    const float a = 1.5f * c;
    const std::uint8_t b = 7;
    put(&a, 4);
    put(&b, 1);
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) {
      const float v = i == nan_at && k == 1 ? NAN : static_cast<float>(0.25 * i + k);
      put(&v, 4);
    }
    const std::int16_t t = static_cast<std::int16_t>(i * 31 - 500);
    put(&t, 2);
  }
  const std::uint8_t three = 3;
  put(&three, 1);
  for (int k = 0; k < 3; ++k) put(&k, 4);
  std::ofstream(path, std::ios::binary) << s;
}

TEST(PartialRead, RangesOfABigEndianPlyBehindAnotherElement) {
  const TempDir dir;
  write_big_endian(dir / "be.ply", 50, 1000);
  expect_every_split_reads_back(dir / "be.ply");
}

TEST(PartialRead, ABadVertexIsNamedByItsIndexInTheWholeFile) {
  const TempDir dir;
  write_big_endian(dir / "nan.ply", 50, 37);
  std::string whole_error, share_error;
  try {
    io::read_particles(dir / "nan.ply");
  } catch (const InputError& e) {
    whole_error = e.what();
  }
  try {
    io::read_ply_vertex_range(dir / "nan.ply", 30, 40, {});
  } catch (const InputError& e) {
    share_error = e.what();
  }
  EXPECT_NE(whole_error.find("vertex 37: y is nan"), std::string::npos) << whole_error;
  EXPECT_EQ(share_error, whole_error);
  EXPECT_NO_THROW(io::read_ply_vertex_range(dir / "nan.ply", 0, 37, {}));  // the bad vertex is not in it
}

TEST(PartialRead, PlysThatMustBeReadWholeSayNoAndBrokenOnesSayWhere) {
  const TempDir dir;
  std::ofstream(dir / "ascii.ply")
      << "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float "
         "y\nend_header\n0 0\n1 1\n";
  EXPECT_FALSE(io::ply_vertex_range_count(dir / "ascii.ply").has_value());
  std::ofstream(dir / "list.ply", std::ios::binary)
      << "ply\nformat binary_little_endian 1.0\nelement face 1\nproperty list uchar int v\nelement vertex 1\n"
         "property float x\nproperty float y\nend_header\n"
      << std::string(1, '\0') << std::string(8, '\0');
  EXPECT_FALSE(io::ply_vertex_range_count(dir / "list.ply").has_value());
  io::write_particles(dir / "f3.ply", particles(20, 3, 3), {});

  // Cut short in the vertices: the header promises more than the file holds.
  const std::string bytes = [&] {
    std::ifstream in(dir / "f3.ply", std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  std::ofstream(dir / "short.ply", std::ios::binary) << bytes.substr(0, bytes.size() - 100);
  try {
    io::ply_vertex_range_count(dir / "short.ply");
    ADD_FAILURE() << "a truncated PLY was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("short.ply: vertex "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
}

TEST(PartialRead, APvtuReadsAsItsPiecesJoinedInOrder) {
  const TempDir dir;
  fs::create_directories(dir / "run");
  std::vector<fs::path> pieces;
  std::vector<io::ParticleData> parts;
  for (int p = 0; p < 3; ++p) {
    parts.push_back(particles(100 + 37 * p, 3, 10 + p));
    pieces.push_back(dir / ("run/run_" + std::to_string(p) + ".vtu"));
    io::write_particles(pieces.back(), parts.back(), {});
  }
  const std::vector<io::PieceArray> arrays = io::piece_arrays(pieces[0], parts[0], {});
  io::write_pvtu_index(dir / "run.pvtu", pieces, arrays);
  EXPECT_EQ(io::pvtu_pieces(dir / "run.pvtu"), pieces);
  const io::ParticleData whole = io::read_particles(dir / "run.pvtu");
  std::size_t at = 0;
  for (int p = 0; p < 3; ++p) {
    const io::ParticleData piece = io::read_particles(pieces[p]);
    expect_slice(piece, whole, at, at + piece.size());
    at += piece.size();
  }
  EXPECT_EQ(at, whole.size());

  // A piece whose arrays differ is named.
  io::ParticleData other = parts[1];
  other.attributes = nullptr;
  io::write_particles(pieces[1], other, {});
  try {
    io::read_particles(dir / "run.pvtu");
    ADD_FAILURE() << "mismatched pieces were joined";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("run_1.vtu: its point arrays differ"), std::string::npos)
        << e.what();
  }
}

// Every split into P equal point ranges, P = 1 .. 4, and a few ranges of one point, each the whole
// reader's slice (the time too).
void expect_every_point_range_reads_back(const fs::path& path, const io::ReadOptions& options = {}) {
  const io::ParticleData whole = io::read_particles(path, options);
  const auto count = io::vtk_xml_point_range_count(path, options);
  ASSERT_TRUE(count.has_value()) << path;
  ASSERT_EQ(*count, whole.size());
  for (std::size_t parts = 1; parts <= 4; ++parts)
    for (std::size_t r = 0; r < parts; ++r) {
      const std::size_t begin = *count * r / parts, end = *count * (r + 1) / parts;
      const io::ParticleData share = io::read_vtk_xml_point_range(path, begin, end, options);
      expect_slice(share, whole, begin, end);
      EXPECT_EQ(share.time, whole.time);
    }
  for (const std::size_t i : {std::size_t{0}, *count / 2, *count - 1})
    expect_slice(io::read_vtk_xml_point_range(path, i, i + 1, options), whole, i, i + 1);
}

TEST(PartialRead, EveryPointRangeOfARawAppendedVtuIsTheWholeReadersSlice) {
  const TempDir dir;
  io::ParticleData timed = particles(1001, 3, 4);
  timed.time = 0.125;
  io::write_particles(dir / "f3.vtu", timed, {});
  io::write_particles(dir / "f3.vtp", particles(333, 3, 5), {});
  io::write_particles(dir / "f2.vtu", particles(500, 2, 6), {});  // z = 0 in the file
  expect_every_point_range_reads_back(dir / "f3.vtu");
  expect_every_point_range_reads_back(dir / "f3.vtp");
  expect_every_point_range_reads_back(dir / "f2.vtu");
  io::ReadOptions two;
  two.dim = 2;
  expect_every_point_range_reads_back(dir / "f2.vtu", two);
  EXPECT_EQ(io::read_vtk_xml_point_range(dir / "f2.vtu", 3, 9, two).dim, 2);
}

// A raw appended .vtu by hand: big-endian, UInt32 size headers, Float32 points (y is NaN at point
// nan_at), a Float64 and a two-component Int16 array, a String array the reader skips, and the time
// as an appended value; with short_header, rho's size header is one value short.
std::string hand_vtu(std::size_t n, std::size_t nan_at, bool short_header = false) {
  std::string data;
  const auto put = [&](const void* p, std::size_t size) {
    const char* c = static_cast<const char*>(p);
    for (std::size_t k = size; k-- > 0;) data += c[k];  // host little endian to big endian
  };
  const auto header = [&](std::size_t bytes) {
    const auto v = static_cast<std::uint32_t>(bytes);
    put(&v, 4);
  };
  std::vector<std::size_t> offsets;
  offsets.push_back(data.size());
  header(12 * n);
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      const float v = i == nan_at && k == 1 ? NAN : static_cast<float>(0.5 * i - 3.0 * k);
      put(&v, 4);
    }
  offsets.push_back(data.size());
  header(8 * (short_header ? n - 1 : n));
  for (std::size_t i = 0; i < n; ++i) {
    const double rho = 1000.0 + 0.25 * i;
    put(&rho, 8);
  }
  offsets.push_back(data.size());
  header(7);
  data += "abcdefg";
  offsets.push_back(data.size());
  header(4 * n);
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 2; ++k) {
      const auto v = static_cast<std::int16_t>(31 * i - 7 * k);
      put(&v, 2);
    }
  offsets.push_back(data.size());
  header(8);
  const double time = 2.5;
  put(&time, 8);
  return "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"BigEndian\" "
         "header_type=\"UInt32\">\n"
         "  <UnstructuredGrid>\n    <FieldData>\n"
         "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"appended\" "
         "offset=\"" +
         std::to_string(offsets[4]) +
         "\"/>\n    </FieldData>\n"
         "    <Piece NumberOfPoints=\"" +
         std::to_string(n) +
         "\" NumberOfCells=\"0\">\n      <PointData Scalars=\"rho\">\n"
         "        <DataArray type=\"Float64\" Name=\"rho\" format=\"appended\" offset=\"" +
         std::to_string(offsets[1]) +
         "\"/>\n"
         "        <DataArray type=\"String\" Name=\"names\" format=\"appended\" offset=\"" +
         std::to_string(offsets[2]) +
         "\"/>\n"
         "        <DataArray type=\"Int16\" Name=\"pair\" NumberOfComponents=\"2\" format=\"appended\" "
         "offset=\"" +
         std::to_string(offsets[3]) +
         "\"/>\n      </PointData>\n      <Points>\n"
         "        <DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"appended\" offset=\"0\"/>\n"
         "      </Points>\n    </Piece>\n  </UnstructuredGrid>\n  <AppendedData encoding=\"raw\">\n   _" +
         data + "\n  </AppendedData>\n</VTKFile>\n";
}

TEST(PartialRead, RangesOfABigEndianVtuWithUInt32HeadersAndAnAppendedTime) {
  const TempDir dir;
  std::ofstream(dir / "be.vtu", std::ios::binary) << hand_vtu(60, 1000);
  expect_every_point_range_reads_back(dir / "be.vtu");
  const io::ParticleData whole = io::read_particles(dir / "be.vtu");
  EXPECT_EQ(whole.time, 2.5);
  ASSERT_EQ(io::attribute_values(whole).size(), 2u);  // rho and pair; the String array is skipped
}

TEST(PartialRead, ABadPointIsNamedByItsIndexInTheWholeVtu) {
  const TempDir dir;
  std::ofstream(dir / "nan.vtu", std::ios::binary) << hand_vtu(60, 41);
  std::string whole_error, share_error;
  try {
    io::read_particles(dir / "nan.vtu");
  } catch (const InputError& e) {
    whole_error = e.what();
  }
  try {
    io::read_vtk_xml_point_range(dir / "nan.vtu", 35, 50, {});
  } catch (const InputError& e) {
    share_error = e.what();
  }
  EXPECT_NE(whole_error.find("point 41: y is nan"), std::string::npos) << whole_error;
  EXPECT_EQ(share_error, whole_error);
  EXPECT_NO_THROW(io::read_vtk_xml_point_range(dir / "nan.vtu", 0, 41, {}));
  EXPECT_NO_THROW(io::read_vtk_xml_point_range(dir / "nan.vtu", 42, 60, {}));
}

// Compressed, base64, inline, several pieces or broken: read whole, where the serial reader says
// what is wrong.
TEST(PartialRead, VtusThatMustBeReadWholeSayNo) {
  const TempDir dir;
  const io::ParticleData data = particles(50, 3, 7);
  io::WriteOptions zlib;
  zlib.compress = true;
  io::write_particles(dir / "zlib.vtu", data, {}, zlib);
  EXPECT_FALSE(io::vtk_xml_point_range_count(dir / "zlib.vtu", {}).has_value());
  std::ofstream(dir / "ascii.vtu") << "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid>"
                                      "<Piece NumberOfPoints=\"2\"><Points><DataArray type=\"Float32\" "
                                      "NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 1 1</DataArray>"
                                      "</Points></Piece></UnstructuredGrid></VTKFile>\n";
  EXPECT_EQ(io::read_particles(dir / "ascii.vtu").size(), 2u);
  EXPECT_FALSE(io::vtk_xml_point_range_count(dir / "ascii.vtu", {}).has_value());
  // Two pieces: the head of a one-piece file with its Piece repeated.
  std::string two = hand_vtu(10, 1000);
  const std::size_t begin = two.find("    <Piece"), end = two.find("  </UnstructuredGrid>");
  two.insert(end, two.substr(begin, end - begin));
  std::ofstream(dir / "two.vtu", std::ios::binary) << two;
  EXPECT_EQ(io::read_particles(dir / "two.vtu").size(), 20u);
  EXPECT_FALSE(io::vtk_xml_point_range_count(dir / "two.vtu", {}).has_value());
  std::string base64 = hand_vtu(10, 1000);
  base64.replace(base64.find("encoding=\"raw\""), 14, "encoding=\"base64\"");
  std::ofstream(dir / "base64.vtu", std::ios::binary) << base64;
  EXPECT_FALSE(io::vtk_xml_point_range_count(dir / "base64.vtu", {}).has_value());
  std::ofstream(dir / "short_header.vtu", std::ios::binary) << hand_vtu(10, 1000, true);
  EXPECT_THROW(io::read_particles(dir / "short_header.vtu"), InputError);
  EXPECT_FALSE(io::vtk_xml_point_range_count(dir / "short_header.vtu", {}).has_value());
  const std::string full = hand_vtu(10, 1000);
  std::ofstream(dir / "cut.vtu", std::ios::binary) << full.substr(0, full.size() - 80);
  EXPECT_THROW(io::read_particles(dir / "cut.vtu"), InputError);
  EXPECT_FALSE(io::vtk_xml_point_range_count(dir / "cut.vtu", {}).has_value());
  EXPECT_FALSE(io::vtk_xml_point_range_count(dir / "missing.vtu", {}).has_value());
}

// Pieces of no particles (a solver's rank that owned none) are read as nothing; a .pvtu all of whose
// pieces are empty is refused.
TEST(PartialRead, APvtuWithEmptyPiecesReadsAsItsOtherPiecesJoined) {
  const TempDir dir;
  fs::create_directories(dir / "run");
  const io::ParticleData frame = particles(300, 3, 8);
  const std::size_t cuts[] = {0, 0, 100, 100, 300, 300};
  std::vector<fs::path> pieces;
  for (std::size_t p = 0; p + 1 < std::size(cuts); ++p) {
    std::vector<std::uint8_t> keep(frame.size(), 0);
    std::fill(keep.begin() + cuts[p], keep.begin() + cuts[p + 1], 1);
    pieces.push_back(dir / ("run/run_" + std::to_string(p) + ".vtu"));
    io::WriteOptions only;
    only.keep = keep;
    io::write_particles(pieces.back(), frame, {}, only);
  }
  io::write_pvtu_index(dir / "run.pvtu", pieces, io::piece_arrays(pieces[1], frame, {}));
  const io::ParticleData whole = io::read_particles(dir / "run.pvtu");
  expect_slice(whole, frame, 0, frame.size());
  EXPECT_EQ(io::read_pvtu_piece(pieces[0], {}).size(), 0u);
  EXPECT_THROW(io::read_particles(pieces[0]), InputError);  // alone, a file of no particles is refused

  io::write_pvtu_index(dir / "empty.pvtu", std::vector<fs::path>{pieces[0], pieces[2]},
                       io::piece_arrays(pieces[1], frame, {}));
  try {
    io::read_particles(dir / "empty.pvtu");
    ADD_FAILURE() << "a .pvtu of empty pieces was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("empty.pvtu: no particles in any piece"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace brink
