// raw3f input: little-endian float32 x y z triples without a header (splashsurf's binary .xyz).
#include <limits>

#include "io_test_support.hpp"

namespace brink::io::test {
namespace {

TEST(Raw3fReader, Float32TriplesAndTheirErrors) {
  ScratchDir dir;
  Bytes raw(false);
  raw.put(1.5f).put(-2.0f).put(0.25f).put(3.0f).put(4.0f).put(5.0f);
  write_file(dir / "p.raw3f", raw.str());
  const ParticleData data = read_particles(dir / "p.raw3f");
  EXPECT_EQ(data.dim, 3);
  EXPECT_EQ(data.coordinates, (std::vector<double>{1.5, -2, 0.25, 3, 4, 5}));
  EXPECT_EQ(describe_attributes(data).size(), 0u);
  Bytes flat(false);
  flat.put(1.0f).put(2.0f).put(0.0f).put(3.0f).put(4.0f).put(-0.0f);
  write_file(dir / "flat.bin", flat.str());
  EXPECT_EQ(read_particles(dir / "flat.bin", format_option("raw3f")).dim, 2);  // z = 0 throughout
  write_file(dir / "odd.raw3f", raw.str() + "abcde");
  expect_input_error([&] { read_particles(dir / "odd.raw3f"); },
                     {"odd.raw3f: byte 24: 29 bytes are not a whole number of 12-byte", "5 bytes left over"});
  Bytes nan(false);
  nan.put(0.0f).put(0.0f).put(std::numeric_limits<float>::infinity());
  write_file(dir / "inf.raw3f", nan.str());
  expect_input_error([&] { read_particles(dir / "inf.raw3f"); }, {"inf.raw3f: byte 8: particle 0: z is inf"});
}

}  // namespace
}  // namespace brink::io::test
