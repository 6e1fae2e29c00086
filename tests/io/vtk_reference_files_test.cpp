// Files written by VTK 9.1's own legacy writers (tests/io/data/vtk91_*.vtk, see README.md there):
// every version and encoding reads to the same particles and arrays.
#include <cstdlib>

#include "io_test_support.hpp"

namespace brink::io::test {
namespace {

std::filesystem::path data_file(const std::string& name) {
  const char* root = std::getenv("BRINK_SOURCE_DIR");
  if (root == nullptr) throw std::runtime_error("BRINK_SOURCE_DIR is not set");
  return std::filesystem::path(root) / "tests/io/data" / name;
}

TEST(VtkReferenceFiles, EveryVersionAndEncodingReadsTheSame) {
  const ParticleData reference = read_particles(data_file("vtk91_polydata_v42_ascii.vtk"));
  ASSERT_EQ(reference.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(reference.coordinates[3 * i], 0.5 * static_cast<double>(i));
    EXPECT_EQ(reference.coordinates[3 * i + 1], -1.0 * static_cast<double>(i));
    EXPECT_EQ(reference.coordinates[3 * i + 2], 0.25);
  }
  const auto info = describe_attributes(reference);
  ASSERT_EQ(info.size(), 7u);  // the cell array is not a point attribute
  const char* names[] = {"rho", "vel", "Normals", "id", "u8 two", "i64", "u16"};
  const char* types[] = {"float32", "float64", "float32", "int32", "uint8", "int64", "uint16"};
  const int components[] = {1, 3, 3, 1, 2, 1, 1};
  for (std::size_t a = 0; a < info.size(); ++a) {
    EXPECT_EQ(info[a].name, names[a]);
    EXPECT_EQ(attribute_type_name(info[a].type), types[a]);
    EXPECT_EQ(info[a].components, components[a]);
  }
  EXPECT_EQ(find_attribute(reference, "id")->get<std::int32_t>(4), 2147483647);
  EXPECT_EQ(find_attribute(reference, "i64")->get<std::int64_t>(0), -9000000000000000000LL);
  EXPECT_EQ(find_attribute(reference, "u16")->get<std::uint16_t>(3), 65535);
  EXPECT_EQ(find_attribute(reference, "vel")->get<double>(14), 14.0);
  EXPECT_EQ(find_attribute(reference, "vel")->role, AttributeRole::vectors);
  EXPECT_EQ(find_attribute(reference, "Normals")->role, AttributeRole::normals);

  for (const char* kind : {"polydata", "unstructured"})
    for (const char* version : {"v42", "v51"})
      for (const char* encoding : {"ascii", "binary"}) {
        const std::string name = std::string("vtk91_") + kind + "_" + version + "_" + encoding + ".vtk";
        SCOPED_TRACE(name);
        expect_same_particles(read_particles(data_file(name)), reference);
      }
}

}  // namespace
}  // namespace brink::io::test
