// The shares an MPI rank reads on its own: every split of a binary PLY into vertex ranges gives back
// exactly the particles (coordinates and every attribute's bytes) the whole-file reader gives, with
// messages naming the vertex's index in the whole file; the same for hyperslabs of a PySPH HDF5 file;
// a .pvtu reads as its pieces joined in order.
#include "io/partial_read.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <random>

#include "brink/error.hpp"
#include "io/attribute_store.hpp"

namespace brink {
namespace {

namespace fs = std::filesystem;

class TempDir {
 public:
  TempDir() : path_(fs::temp_directory_path() / ("brink_partial_" + std::to_string(::getpid()))) {
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

template <class T>
io::AttributeValues values(const std::string& name, const std::string& type, int components,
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
  const std::vector<io::AttributeValues> all = {values("rho", "float32", 1, rho),
                                                values("id", "int32", 1, id), values("tag", "uint8", 1, tag),
                                                values("velocity", "float64", 3, velocity)};
  io::set_attributes(data, all);
  return data;
}

// Particles [begin, end) of `whole`, as a reader of that share should give them.
void expect_slice(const io::ParticleData& share, const io::ParticleData& whole, std::size_t begin,
                  std::size_t end) {
  ASSERT_EQ(share.dim, whole.dim);
  ASSERT_EQ(share.size(), end - begin);
  const std::size_t d = static_cast<std::size_t>(whole.dim);
  EXPECT_TRUE(
      std::equal(share.coordinates.begin(), share.coordinates.end(), whole.coordinates.begin() + begin * d));
  const std::vector<io::AttributeValues> mine = io::attribute_values(share),
                                         all = io::attribute_values(whole);
  ASSERT_EQ(mine.size(), all.size());
  for (std::size_t a = 0; a < all.size(); ++a) {
    EXPECT_EQ(mine[a].info.name, all[a].info.name);
    EXPECT_EQ(mine[a].info.type, all[a].info.type);
    EXPECT_EQ(mine[a].info.components, all[a].info.components);
    const std::size_t width = all[a].bytes.size() / whole.size();
    ASSERT_EQ(mine[a].bytes.size(), (end - begin) * width);
    EXPECT_EQ(std::memcmp(mine[a].bytes.data(), all[a].bytes.data() + begin * width, mine[a].bytes.size()), 0)
        << all[a].info.name;
  }
}

// Every split into P equal ranges, P = 1 .. 5, and a few ranges of one vertex.
void expect_every_split_reads_back(const fs::path& path, const io::ReadOptions& options = {}) {
  const io::ParticleData whole = io::read_particles(path, options);
  const auto count = io::ply_vertex_range_count(path, options);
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
  EXPECT_FALSE(io::ply_vertex_range_count(dir / "ascii.ply", {}).has_value());
  std::ofstream(dir / "list.ply", std::ios::binary)
      << "ply\nformat binary_little_endian 1.0\nelement face 1\nproperty list uchar int v\nelement vertex 1\n"
         "property float x\nproperty float y\nend_header\n"
      << std::string(1, '\0') << std::string(8, '\0');
  EXPECT_FALSE(io::ply_vertex_range_count(dir / "list.ply", {}).has_value());
  io::write_particles(dir / "f3.ply", particles(20, 3, 3), {});
  io::ReadOptions two;
  two.dim = 2;  // which coordinate to drop depends on every particle
  EXPECT_FALSE(io::ply_vertex_range_count(dir / "f3.ply", two).has_value());

  // Cut short in the vertices: the header promises more than the file holds.
  const std::string bytes = [&] {
    std::ifstream in(dir / "f3.ply", std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  std::ofstream(dir / "short.ply", std::ios::binary) << bytes.substr(0, bytes.size() - 100);
  try {
    io::ply_vertex_range_count(dir / "short.ply", {});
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

}  // namespace
}  // namespace brink

namespace brink {
namespace {

// A PySPH-layout HDF5 file: /particles/fluid/arrays/{x,y,z,rho,tag} and the time on /solver_data.
void write_pysph(const fs::path& path, std::size_t n, bool flat_z, std::size_t nan_at) {
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t particles = H5Gcreate2(file, "particles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t fluid = H5Gcreate2(particles, "fluid", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t arrays = H5Gcreate2(fluid, "arrays", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  const auto dataset = [&](const char* name, hid_t type, const void* values) {
    const hsize_t dims[1] = {n};
    const hid_t space = H5Screate_simple(1, dims, nullptr);
    const hid_t set = H5Dcreate2(arrays, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values);
    H5Dclose(set);
    H5Sclose(space);
  };
  std::vector<double> x(n), y(n), z(n), rho(n);
  std::vector<std::int32_t> tag(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = 0.5 * i, y[i] = i == nan_at ? NAN : -0.25 * i, z[i] = flat_z ? 0.0 : std::sin(0.1 * i);
    rho[i] = 1000.0 + i, tag[i] = static_cast<std::int32_t>(i % 3);
  }
  dataset("x", H5T_NATIVE_DOUBLE, x.data());
  dataset("y", H5T_NATIVE_DOUBLE, y.data());
  dataset("z", H5T_NATIVE_DOUBLE, z.data());
  dataset("rho", H5T_NATIVE_DOUBLE, rho.data());
  dataset("tag", H5T_NATIVE_INT32, tag.data());
  H5Gclose(arrays);
  H5Gclose(fluid);
  H5Gclose(particles);
  H5Fclose(file);
}

TEST(PartialRead, EveryRangeOfAPysphHdf5FileIsTheWholeReadersSlice) {
  const TempDir dir;
  write_pysph(dir / "run.h5", 500, false, 1000);
  write_pysph(dir / "flat.h5", 300, true, 1000);
  // --dim 2 and a file's own dimension with z all 0 are the whole frame's decisions (the MPI reader
  // reads z, then drops it over all ranks); every range of a given dimension is the whole's slice.
  for (const auto& [name, dim] : {std::pair{"run.h5", 0}, std::pair{"run.h5", 3}, std::pair{"flat.h5", 3}}) {
    {
      io::ReadOptions options;
      options.dim = dim;
      const io::ParticleData whole = io::read_particles(dir / name, options);
      const io::Hdf5Shape shape = io::hdf5_shape(dir / name, options);
      ASSERT_EQ(shape.count, whole.size());
      EXPECT_TRUE(shape.has_z);
      for (std::size_t parts = 1; parts <= 4; ++parts)
        for (std::size_t r = 0; r < parts; ++r) {
          const std::size_t begin = shape.count * r / parts, end = shape.count * (r + 1) / parts;
          expect_slice(io::read_hdf5_range(dir / name, begin, end, options), whole, begin, end);
        }
    }
  }
  write_pysph(dir / "nan.h5", 300, false, 211);
  std::string whole_error, share_error;
  try {
    io::read_particles(dir / "nan.h5");
  } catch (const InputError& e) {
    whole_error = e.what();
  }
  try {
    io::read_hdf5_range(dir / "nan.h5", 200, 250, {});
  } catch (const InputError& e) {
    share_error = e.what();
  }
  EXPECT_NE(whole_error.find("/particles/fluid/arrays/y: particle 211 is nan"), std::string::npos)
      << whole_error;
  EXPECT_EQ(share_error, whole_error);
  io::ReadOptions other;
  other.array = "solid";
  EXPECT_THROW(io::hdf5_shape(dir / "run.h5", other), InputError);
}

}  // namespace
}  // namespace brink
