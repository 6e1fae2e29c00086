// Inputs that were read or written wrong with no error (issue 27): an ASCII PLY line with more values
// than the header declares, two columns whose PLY names coincide, and text with CR-only line endings.
#include "io_test_support.hpp"

namespace brink::io::test {
namespace {

TEST(SilentMisreads, AsciiPlyLineWithAnExtraValueNamesTheLine) {
  ScratchDir dir;
  // Read as a stream of tokens, the 4th value became the next particle's x and shifted the rest.
  write_file(dir / "extra.ply",
             "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
             "end_header\n0 0 0\n1 0 0 9\n0 1 0\n");
  expect_input_error([&] { read_particles(dir / "extra.ply"); },
                     {"extra.ply", "line 9: 4 values, the header declares 3"});
}

TEST(SilentMisreads, AsciiPlyWithOneEntryPerLineStillReads) {
  ScratchDir dir;
  write_file(
      dir / "ok.ply",
      "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0 \r\n1 2 3\n3 0 1 1\n");
  const ParticleData data = read_particles(dir / "ok.ply");
  EXPECT_EQ(data.coordinates, (std::vector<double>{0, 0, 0, 1, 2, 3}));
}

TEST(SilentMisreads, PlyPropertyNamesStayUnique) {
  ScratchDir dir;
  write_file(dir / "in.csv", "x,y,z,a b,a_b\n0,0,0,1,2\n1,0,0,3,4\n");
  write_particles(dir / "out.ply", read_particles(dir / "in.csv"), {}, {});
  // Both columns were written as 'a_b': a reader then saw one of them twice.
  const std::string bytes = read_file(dir / "out.ply");
  const std::string header = bytes.substr(0, bytes.find("end_header"));
  EXPECT_NE(header.find("property double a_b\nproperty double a_b_1\n"), std::string::npos) << header;
  const ParticleData back = read_particles(dir / "out.ply");
  ASSERT_NE(find_attribute(back, "a_b"), nullptr);
  ASSERT_NE(find_attribute(back, "a_b_1"), nullptr);
  EXPECT_EQ(find_attribute(back, "a_b")->as_double(1, 0), 3.0);
  EXPECT_EQ(find_attribute(back, "a_b_1")->as_double(1, 0), 4.0);
}

TEST(SilentMisreads, TextWithCrOnlyLineEndsReadsEveryLine) {
  ScratchDir dir;
  // Old Mac line ends: the whole file was one line, read as 1 particle of 9 columns.
  write_file(dir / "cr.xyz", "0 0 0\r1 0 0\r0 1 0\r");
  const ParticleData data = read_particles(dir / "cr.xyz");
  EXPECT_EQ(data.coordinates, (std::vector<double>{0, 0, 0, 1, 0, 0, 0, 1, 0}));
  write_file(dir / "crlf.xyz", "0 0 0\r\n1 0 0\r\n");  // CR LF stays one line end
  EXPECT_EQ(read_particles(dir / "crlf.xyz").size(), 2u);
}

}  // namespace
}  // namespace brink::io::test
