// .npz input: files PySPH's own dump() wrote (plain and compressed; tests/io/data/README.md says how),
// numpy.savez's one-array-per-property layout, and damaged archives, pickles and .npy headers.
#include <cmath>

#include "io_test_support.hpp"

namespace brink::io::test {
namespace {

std::filesystem::path fixture(std::string_view name) {
  const char* root = std::getenv("BRINK_SOURCE_DIR");
  return std::filesystem::path(root != nullptr ? root : ".") / "tests/io/data" / name;
}

TEST(NpzReader, PysphDumpsPlainAndCompressed) {
  for (const char* name : {"pysph_dump.npz", "pysph_dump_compressed.npz"}) {
    SCOPED_TRACE(name);
    const ParticleData fluid = read_particles(fixture(name));
    // x = 0.1 i, y = 0.2 i, z = 0 (so 2-D), rho = 1000 + i, gid = 40 + i, gradv (stride 9) = 0 .. 53.
    ASSERT_EQ(fluid.size(), 6u);
    EXPECT_EQ(fluid.dim, 2);
    for (std::size_t i = 0; i < 6; ++i) {
      EXPECT_EQ(fluid.coordinates[2 * i], 0.1 * static_cast<double>(i));
      EXPECT_EQ(fluid.coordinates[2 * i + 1], 0.2 * static_cast<double>(i));
      EXPECT_EQ(find_attribute(fluid, "rho")->get<double>(i), 1000.0 + static_cast<double>(i));
      EXPECT_EQ(find_attribute(fluid, "gid")->get<std::uint32_t>(i), 40 + i);
    }
    const Attribute* gradv = find_attribute(fluid, "gradv");
    ASSERT_NE(gradv, nullptr);
    EXPECT_EQ(gradv->components, 9);
    EXPECT_EQ(gradv->get<double>(53), 53.0);
    EXPECT_EQ(find_attribute(fluid, "tag")->type, AttributeType::int32);
    EXPECT_EQ(find_attribute(fluid, "z"), nullptr);  // a coordinate, not an attribute
    ASSERT_TRUE(fluid.time.has_value());
    EXPECT_EQ(*fluid.time, 0.125);

    const ParticleData solid = read_particles(fixture(name), array_option("solid"));
    EXPECT_EQ(solid.dim, 3);
    EXPECT_EQ(solid.coordinates, (std::vector<double>{0, 0, 0.5, 1, -1, 1.5, 2, -2, 2.5}));
    expect_input_error(
        [&] { read_particles(fixture(name), array_option("boundary")); },
        {name, "particles.npy['boundary']: no such particle array (the file has: fluid, solid)"});
  }
}

TEST(NpzReader, OneArrayPerPropertyAsNumpySavezWritesThem) {
  // x, y, z float32, rho int16, vel big-endian float64 (4, 3) in Fortran order, flag bool, name
  // strings (skipped), t = 2.5.
  const ParticleData data = read_particles(fixture("numpy_savez.npz"));
  EXPECT_EQ(data.dim, 3);
  EXPECT_EQ(data.coordinates, (std::vector<double>{0, 0, -1, 1, 2, 0, 2, 4, 1, 3, 6, 2}));
  EXPECT_EQ(find_attribute(data, "rho")->type, AttributeType::int16);
  EXPECT_EQ(find_attribute(data, "rho")->get<std::int16_t>(3), 4);
  const Attribute* vel = find_attribute(data, "vel");
  ASSERT_NE(vel, nullptr);
  EXPECT_EQ(vel->components, 3);
  for (std::size_t v = 0; v < 12; ++v) EXPECT_EQ(vel->get<double>(v), static_cast<double>(v));
  EXPECT_EQ(find_attribute(data, "flag")->get<std::uint8_t>(1), 0);
  EXPECT_EQ(find_attribute(data, "name"), nullptr);
  EXPECT_EQ(data.time, 2.5);
  ReadOptions flattened = dim_option(2);
  flattened.drop_z = true;  // its z = x - 1 varies: dropping it is refused unless asked for
  EXPECT_EQ(read_particles(fixture("numpy_savez.npz"), flattened).coordinates.size(), 8u);
}

TEST(NpzReader, EveryTruncationIsAnInputErrorNamingTheFile) {
  ScratchDir dir;
  for (const char* name : {"pysph_dump.npz", "pysph_dump_compressed.npz", "numpy_savez.npz"}) {
    const std::string whole = read_file(fixture(name));
    for (std::size_t size = 1; size < whole.size(); size += (size < 48 ? 1 : 101)) {
      SCOPED_TRACE(std::string(name) + " cut at " + std::to_string(size));
      write_file(dir / "cut.npz", whole.substr(0, size));
      expect_input_error([&] { read_particles(dir / "cut.npz"); }, {"cut.npz: "});
    }
  }
}

TEST(NpzReader, EveryFlippedByteEndsInParticlesOrAnInputError) {
  ScratchDir dir;
  const std::string whole = read_file(fixture("pysph_dump.npz"));
  for (std::size_t at = 0; at < whole.size(); at += 29) {
    std::string damaged = whole;
    damaged[at] = static_cast<char>(damaged[at] ^ 0x5a);
    write_file(dir / "flip.npz", damaged);
    try {
      (void)read_particles(dir / "flip.npz");
    } catch (const InputError& error) {
      EXPECT_EQ(std::string(error.what()).rfind((dir / "flip.npz").string() + ": ", 0), 0u) << error.what();
    }
  }
}

TEST(NpzReader, DamagedArchivesSayWhat) {
  ScratchDir dir;
  write_file(dir / "junk.npz", "PK\x03\x04 this is not a zip archive");
  expect_input_error([&] { read_particles(dir / "junk.npz"); },
                     {"junk.npz: not a readable zip archive (.npz)"});
  // A zip without particles: an empty archive is 22 bytes of end-of-central-directory record.
  write_file(dir / "empty.npz", std::string("PK\x05\x06", 4) + std::string(18, '\0'));
  expect_input_error([&] { read_particles(dir / "empty.npz"); }, {"empty.npz: neither particles.npy"});
}

}  // namespace
}  // namespace brink::io::test
