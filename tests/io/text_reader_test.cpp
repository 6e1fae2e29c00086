// Plain-text input: separators, header, comments, dimension rules and every malformed-line error.
#include <cmath>
#include <limits>

#include "io_test_support.hpp"

namespace brink::io::test {
namespace {

ParticleData read_text_file(const ScratchDir& dir, std::string_view content, ReadOptions options = {},
                            std::string_view name = "particles.txt") {
  write_file(dir / name, content);
  return read_particles(dir / name, options);
}

TEST(TextReader, TwoColumnsAre2D) {
  ScratchDir dir;
  const ParticleData data = read_text_file(dir, "0.5 1.25\n-3 4e2\n");
  EXPECT_EQ(data.dim, 2);
  EXPECT_EQ(data.size(), 2u);
  EXPECT_EQ(data.coordinates, (std::vector<double>{0.5, 1.25, -3.0, 400.0}));
  EXPECT_EQ(data.attributes, nullptr);
  EXPECT_EQ(data.source, dir / "particles.txt");
}

TEST(TextReader, ExtraColumnsBecomeNumberedAttributes) {
  ScratchDir dir;
  const ParticleData data = read_text_file(dir, "1 2 3 4 5\n6 7 8 9 10\n", {}, "p.xyz");
  EXPECT_EQ(data.dim, 3);
  EXPECT_EQ(data.coordinates, (std::vector<double>{1, 2, 3, 6, 7, 8}));
  const auto info = describe_attributes(data);
  ASSERT_EQ(info.size(), 2u);
  EXPECT_EQ(info[0].name, "column_4");
  EXPECT_EQ(info[1].name, "column_5");
  EXPECT_EQ(info[0].type, brink::io::AttributeType::float64);
  EXPECT_EQ(find_attribute(data, "column_4")->as_double(1, 0), 9.0);
  EXPECT_EQ(find_attribute(data, "column_5")->as_double(0, 0), 5.0);
}

TEST(TextReader, AcceptsCommasSemicolonsTabsAndMixedSpacing) {
  ScratchDir dir;
  const std::vector<double> expected{1, 2, 3, 4, 5, 6};
  EXPECT_EQ(read_text_file(dir, "1,2,3\n4,5,6\n", {}, "a.csv").coordinates, expected);
  EXPECT_EQ(read_text_file(dir, "1;2;3\n4;5;6\n", {}, "b.csv").coordinates, expected);
  EXPECT_EQ(read_text_file(dir, "1\t2\t3\n4\t5\t6\n", {}, "c.dat").coordinates, expected);
  EXPECT_EQ(read_text_file(dir, "  1 ,  2 ;\t3\n4 , 5 , 6 ,\n", {}, "d.txt").coordinates, expected);
}

TEST(TextReader, HeaderNamesTheAttributeColumns) {
  ScratchDir dir;
  const ParticleData data =
      read_text_file(dir, "\"x\",\"y\",\"z\",\"rho\",mass\n0,0,0,1000,0.5\n1,1,1,999,0.25\n", {}, "h.csv");
  EXPECT_EQ(data.size(), 2u);
  ASSERT_NE(find_attribute(data, "rho"), nullptr);
  EXPECT_EQ(find_attribute(data, "rho")->as_double(1, 0), 999.0);
  EXPECT_EQ(find_attribute(data, "mass")->as_double(0, 0), 0.5);
}

TEST(TextReader, SkipsCommentsBlankLinesCarriageReturnsAndByteOrderMark) {
  ScratchDir dir;
  const ParticleData data =
      read_text_file(dir, "\xEF\xBB\xBF# frame 1\r\n\r\n   \n1 2 # first\r\n# between\n3 4\n\n# end");
  EXPECT_EQ(data.dim, 2);
  EXPECT_EQ(data.coordinates, (std::vector<double>{1, 2, 3, 4}));
}

TEST(TextReader, ParsesNumbersExactly) {
  ScratchDir dir;
  const ParticleData data = read_text_file(dir, "0.1 +2.5 1e-320\n.5 5. -0.0\n");
  EXPECT_EQ(data.coordinates[0], 0.1);
  EXPECT_EQ(data.coordinates[1], 2.5);
  EXPECT_EQ(data.coordinates[2], 1e-320);  // subnormal, not an error
  EXPECT_EQ(data.coordinates[3], 0.5);
  EXPECT_EQ(data.coordinates[4], 5.0);
  EXPECT_TRUE(std::signbit(data.coordinates[5]));
}

TEST(TextReader, ForcedDimensionControlsThePosition) {
  ScratchDir dir;
  ReadOptions drop = dim_option(2);
  drop.drop_z = true;  // z varies: dropped on purpose (text_columns_test checks the refusal)
  const ParticleData flat = read_text_file(dir, "1 2 3\n4 5 6\n", drop);
  EXPECT_EQ(flat.dim, 2);
  EXPECT_EQ(flat.coordinates, (std::vector<double>{1, 2, 4, 5}));
  EXPECT_EQ(find_attribute(flat, "column_3")->as_double(1, 0), 6.0);
  expect_input_error([&] { read_text_file(dir, "1 2\n3 4\n", dim_option(3), "two.txt"); },
                     {"two.txt", "line 1", "3 coordinates"});
}

TEST(TextReader, NanOrInfiniteCoordinateNamesItsLine) {
  ScratchDir dir;
  expect_input_error([&] { read_text_file(dir, "1 2\n3 4\n# c\n5 nan\n", {}, "nan.txt"); },
                     {"nan.txt", "line 4", "column 2", "nan"});
  expect_input_error([&] { read_text_file(dir, "1 2 3\n-inf 2 3\n", {}, "inf.txt"); },
                     {"inf.txt", "line 2", "column 1", "inf"});
  // Attributes may be NaN: only positions must be finite.
  const ParticleData data = read_text_file(dir, "1 2 3 nan\n", {}, "attr.txt");
  EXPECT_TRUE(std::isnan(find_attribute(data, "column_4")->as_double(0, 0)));
}

TEST(TextReader, InconsistentColumnCountsNameTheLine) {
  ScratchDir dir;
  expect_input_error([&] { read_text_file(dir, "1 2 3\n4 5 6\n7 8\n", {}, "ragged.txt"); },
                     {"ragged.txt", "line 3", "2 columns, expected 3", "line 1"});
  expect_input_error([&] { read_text_file(dir, "a b\n1 2 3\n", {}, "header.txt"); },
                     {"header.txt", "line 2", "header on line 1 names 2"});
}

TEST(TextReader, NonNumbersAndEmptyFieldsNameTheLine) {
  ScratchDir dir;
  expect_input_error([&] { read_text_file(dir, "1 2\n3 x4\n", {}, "word.txt"); },
                     {"word.txt", "line 2, column 2", "'x4' is not a number"});
  expect_input_error([&] { read_text_file(dir, "x y\nname other\n1 2\n", {}, "two_headers.txt"); },
                     {"two_headers.txt", "line 2", "'name' is not a number"});
  expect_input_error([&] { read_text_file(dir, "1 2 zz\n1 2 3\n", {}, "mixed.txt"); },
                     {"mixed.txt", "line 1, column 3", "'zz' is not a number"});
  expect_input_error([&] { read_text_file(dir, "1,,2\n", {}, "gap.csv"); },
                     {"gap.csv", "line 1", "empty field"});
  expect_input_error([&] { read_text_file(dir, "1 2 1e999\n", {}, "huge.txt"); },
                     {"huge.txt", "line 1, column 3", "out of range"});
  expect_input_error([&] { read_text_file(dir, "7\n8\n", {}, "single.txt"); },
                     {"single.txt", "line 1", "1 column"});
}

TEST(TextReader, FileWithoutParticlesIsAnError) {
  ScratchDir dir;
  expect_input_error([&] { read_text_file(dir, "# nothing\n\n", {}, "comments.txt"); },
                     {"comments.txt", "no particles"});
  expect_input_error([&] { read_text_file(dir, "x y z\n", {}, "header_only.txt"); },
                     {"header_only.txt", "no particles"});
  expect_input_error([&] { read_text_file(dir, "", {}, "empty.txt"); }, {"empty.txt", "empty file"});
}

TEST(TextReader, ReadsTheAuthorsVortexFrame) {
  const char* root = std::getenv("BRINK_SOURCE_DIR");
  ASSERT_NE(root, nullptr) << "BRINK_SOURCE_DIR is not set";
  const ParticleData data = read_particles(std::filesystem::path(root) / "tests/io/data/pdata.1.dat");
  EXPECT_EQ(data.dim, 2);
  ASSERT_EQ(data.size(), 1698u);
  EXPECT_EQ(data.coordinates[0], 0.487902);
  EXPECT_EQ(data.coordinates[1], 0.749868);
  EXPECT_EQ(data.coordinates[2 * 1697], 0.480026);
  EXPECT_EQ(data.coordinates[2 * 1697 + 1], 0.749372);
  EXPECT_EQ(data.attributes, nullptr);
}

}  // namespace
}  // namespace brink::io::test
