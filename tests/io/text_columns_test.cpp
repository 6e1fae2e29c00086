// Text input whose header says where the coordinates are: named columns in any order, units in
// brackets, ParaView's and DualSPHysics' CSVs, --columns, the preamble rule, and the refusals (a
// header that names no coordinates; --dim 2 on a varying z).
#include "io/core/text_columns.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "io_test_support.hpp"

namespace brink::io::test {
namespace {

ParticleData read_text(const ScratchDir& dir, std::string_view content, ReadOptions options = {},
                       std::string_view name = "p.csv") {
  write_file(dir / name, content);
  return read_particles(dir / name, options);
}

std::filesystem::path fixture(const char* name) {
  const char* root = std::getenv("BRINK_SOURCE_DIR");
  return std::filesystem::path(root != nullptr ? root : ".") / "tests/io/data" / name;
}

ReadOptions columns_option(std::vector<std::string> columns) {
  ReadOptions o;
  o.columns = std::move(columns);
  return o;
}

// The fields of each line of a plain delimited file, split by hand: the independent reading the
// reader's result is compared with.
std::vector<std::vector<std::string>> split_lines(const std::filesystem::path& path, char sep) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::stringstream s(line);
    for (std::string f; std::getline(s, f, sep);) fields.push_back(f);
    rows.push_back(fields);
  }
  return rows;
}

TEST(TextColumns, IdXYZReadsXYZAsCoordinatesAndIdAsAnAttribute) {
  ScratchDir dir;
  const ParticleData data = read_text(dir, "ID,X,Y,Z\n7,1,2,3\n8,4,5,6\n");
  EXPECT_EQ(data.dim, 3);
  EXPECT_EQ(data.coordinates, (std::vector<double>{1, 2, 3, 4, 5, 6}));
  ASSERT_NE(find_attribute(data, "ID"), nullptr);
  EXPECT_EQ(find_attribute(data, "ID")->as_double(1, 0), 8.0);
  EXPECT_EQ(describe_attributes(data).size(), 1u);
}

TEST(TextColumns, NamesInAnyOrderWithUnitsAndAnyCase) {
  ScratchDir dir;
  const ParticleData data =
      read_text(dir, "rho [kg/m^3];Pos.z [m];Pos.x [m];mass;Pos.y [m]\n1000;3;1;0.5;2\n");
  EXPECT_EQ(data.coordinates, (std::vector<double>{1, 2, 3}));
  ASSERT_NE(find_attribute(data, "rho"), nullptr);  // the unit is not part of the attribute's name
  EXPECT_EQ(find_attribute(data, "mass")->as_double(0, 0), 0.5);
  const ParticleData flat = read_text(dir, "y x v\n2 1 9\n4 3 9\n", {}, "yx.txt");
  EXPECT_EQ(flat.dim, 2);
  EXPECT_EQ(flat.coordinates, (std::vector<double>{1, 2, 3, 4}));
  for (const char* name : {"x", "X", "pos.x", "Pos_X", "position.x", "Points:0", "points_0", "\"Points:0\"",
                           "Pos.x [m]", "x (m)"})
    EXPECT_EQ(coordinate_axis(name), 0) << name;
  for (const char* name : {"Points:2", "Pos.z [m]", "Z"}) EXPECT_EQ(coordinate_axis(name), 2) << name;
  for (const char* name : {"id", "vx", "Vel.x [m/s]", "xx", "Points:3"})
    EXPECT_EQ(coordinate_axis(name), -1) << name;
}

TEST(TextColumns, ParaViewCsvExportMatchesTheFileReadByHand) {
  const std::filesystem::path file = fixture("paraview_points.csv");
  const ParticleData data = read_particles(file);
  const auto rows = split_lines(file, ',');
  ASSERT_EQ(data.size() + 1, rows.size());
  ASSERT_EQ(data.dim, 3);
  for (std::size_t i = 0; i < data.size(); ++i) {
    for (int a = 0; a < 3; ++a) EXPECT_EQ(data.coordinates[3 * i + a], std::stod(rows[i + 1][2 + a])) << i;
    EXPECT_EQ(find_attribute(data, "id")->as_double(i, 0), std::stod(rows[i + 1][0]));
    EXPECT_EQ(find_attribute(data, "rho")->as_double(i, 0), std::stod(rows[i + 1][1]));
  }
}

TEST(TextColumns, DualSphysicsCsvSkipsThePreambleAndKeepsEveryArray) {
  const std::filesystem::path file = fixture("dualsphysics_partvtk.csv");
  const ParticleData data = read_particles(file);
  ASSERT_EQ(data.size(), 64u);
  ASSERT_EQ(data.dim, 3);
  const auto rows = split_lines(file, ';');
  std::vector<std::string> names;
  for (const auto& h : rows[3]) names.push_back(bare_column_name(h));
  const std::vector<std::string> expected_names = {"Idp", "Vel.x", "Vel.y", "Vel.z", "Rhop", "Type"};
  std::vector<std::string> got;
  for (const auto& a : describe_attributes(data)) got.push_back(a.name);
  EXPECT_EQ(got, expected_names);
  for (std::size_t i = 0; i < data.size(); ++i) {
    const auto& row = rows[i + 4];
    for (int a = 0; a < 3; ++a) EXPECT_EQ(data.coordinates[3 * i + a], std::stod(row[a])) << i;
    EXPECT_EQ(find_attribute(data, "Idp")->as_double(i, 0), static_cast<double>(i));
    EXPECT_EQ(find_attribute(data, "Rhop")->as_double(i, 0), std::stod(row[7]));
  }
}

TEST(TextColumns, PreambleRuleFindsTheCoordinateHeaderInTheFirst64Lines) {
  ScratchDir dir;
  std::string preamble = "run 12\ntime 0.5\n0;0.5;\n";
  const ParticleData data = read_text(dir, preamble + "x;y;z;\n1;2;3;\n");
  EXPECT_EQ(data.coordinates, (std::vector<double>{1, 2, 3}));
  // Mixed preamble lines ("run 12") are skipped too; a names line after data as wide as it is not a
  // header but a bad data line.
  EXPECT_EQ(read_text(dir, "run 12\nx y\n1 2\n", {}, "mixed.txt").coordinates, (std::vector<double>{1, 2}));
  expect_input_error([&] { read_text(dir, "1 2\n3 4\nx y\n5 6\n", {}, "stray.txt"); },
                     {"stray.txt", "line 3, column 1", "'x' is not a number"});
  std::string long_preamble;
  for (int i = 0; i < 64; ++i) long_preamble += "note " + std::to_string(i) + "\n";
  // A header after 64 lines is not looked for: the first preamble line is then bad data.
  expect_input_error([&] { read_text(dir, long_preamble + "x y\n1 2\n", {}, "long.txt"); },
                     {"long.txt", "line 1, column 1", "'note' is not a number"});
}

TEST(TextColumns, HeaderWithoutCoordinatesIsAnErrorNotAGuess) {
  ScratchDir dir;
  expect_input_error([&] { read_text(dir, "a,b,c\n1,2,3\n", {}, "abc.csv"); },
                     {"abc.csv", "line 1", "names no x column", "a, b, c", "`columns`"});
  expect_input_error([&] { read_text(dir, "x,q,r\n1,2,3\n", {}, "xonly.csv"); },
                     {"xonly.csv", "names no y column"});
  expect_input_error([&] { read_text(dir, "x,X,y\n1,2,3\n", {}, "twice.csv"); },
                     {"twice.csv", "coordinate x twice", "'x' and 'X'"});
  expect_input_error([&] { read_text(dir, "x,y\n1,2\n", dim_option(3), "noz.csv"); },
                     {"noz.csv", "no z column"});
}

TEST(TextColumns, ColumnsOptionTakesNamesOrNumbers) {
  ScratchDir dir;
  const std::string content = "a b c d\n1 2 3 4\n5 6 7 8\n";
  const ParticleData named = read_text(dir, content, columns_option({"b", "d", "c"}), "n.txt");
  EXPECT_EQ(named.coordinates, (std::vector<double>{2, 4, 3, 6, 8, 7}));
  EXPECT_EQ(find_attribute(named, "a")->as_double(1, 0), 5.0);
  const ParticleData numbered = read_text(dir, content, columns_option({"4", "1"}), "m.txt");
  EXPECT_EQ(numbered.dim, 2);
  EXPECT_EQ(numbered.coordinates, (std::vector<double>{4, 1, 8, 5}));
  // Numbers alone do not make a title line the header: the coordinate header after it still is.
  const ParticleData titled =
      read_text(dir, "run twelve\nx;y;z\n1;2;3\n", columns_option({"3", "1"}), "t.csv");
  EXPECT_EQ(titled.coordinates, (std::vector<double>{3, 1}));
  const ParticleData headerless = read_text(dir, "1 2 3\n4 5 6\n", columns_option({"3", "1"}), "h.txt");
  EXPECT_EQ(headerless.coordinates, (std::vector<double>{3, 1, 6, 4}));
  // A unit-bearing name may be given with or without its unit.
  const ParticleData units =
      read_text(dir, "P [m];Q [m];R\n1;2;3\n", columns_option({"q", "P [m]"}), "u.csv");
  EXPECT_EQ(units.coordinates, (std::vector<double>{2, 1}));
  expect_input_error(
      [&] {
        read_text(dir, content, columns_option({"b", "e"}), "e.txt");
      },
      {"e.txt", "no column named 'e'", "a, b, c, d"});
  expect_input_error(
      [&] {
        read_text(dir, content, columns_option({"1", "9"}), "r.txt");
      },
      {"r.txt", "column 9 asked for", "have 4"});
  expect_input_error(
      [&] {
        read_text(dir, "1 2 3\n", columns_option({"x", "y"}), "nh.txt");
      },
      {"nh.txt", "no header line"});
  expect_input_error([&] { read_text(dir, content, columns_option({"a"}), "one.txt"); },
                     {"one.txt", "give 2"});
  expect_input_error(
      [&] {
        read_text(dir, content, columns_option({"a", "1"}), "dup.txt");
      },
      {"dup.txt", "column 1 given twice"});
}

TEST(TextColumns, ColumnsApplyToTextOnly) {
  ScratchDir dir;
  write_file(
      dir / "p.ply",
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n0 0\n");
  expect_input_error(
      [&] {
        read_particles(dir / "p.ply", columns_option({"x", "y"}));
      },
      {"p.ply", "text files only"});
}

TEST(DimensionTwo, RefusesAVaryingZUnlessDropped) {
  ScratchDir dir;
  write_file(dir / "ball.xyz", "0 0 0\n1 0 0.5\n0 1 0\n");
  expect_input_error([&] { read_particles(dir / "ball.xyz", dim_option(2)); },
                     {"ball.xyz", "`dim` 2 would drop z", "particle 1 has 0.5", "`drop_z`"});
  ReadOptions drop = dim_option(2);
  drop.drop_z = true;
  EXPECT_EQ(read_particles(dir / "ball.xyz", drop).coordinates, (std::vector<double>{0, 0, 1, 0, 0, 1}));
  // A constant z is no loss: read as 2-D, z kept as an attribute as before.
  write_file(dir / "flat.xyz", "0 0 2\n1 0 2\n0 1 2\n");
  const ParticleData flat = read_particles(dir / "flat.xyz", dim_option(2));
  EXPECT_EQ(flat.dim, 2);
  EXPECT_EQ(find_attribute(flat, "column_3")->as_double(2, 0), 2.0);
  // A constant y (DualSPHysics' 2-D runs are in the x-z plane) or x is dropped instead of a varying z.
  write_file(dir / "xz.xyz", "0 7 0\n1 7 0.5\n0 7 1\n");
  EXPECT_EQ(read_particles(dir / "xz.xyz", dim_option(2)).coordinates,
            (std::vector<double>{0, 0, 1, 0.5, 0, 1}));
  write_file(dir / "yz.xyz", "3 0 0\n3 1 0.5\n3 0 1\n");
  EXPECT_EQ(read_particles(dir / "yz.xyz", dim_option(2)).coordinates,
            (std::vector<double>{0, 0, 1, 0.5, 0, 1}));
  // The same rule for binary formats: a PLY written by brink with a varying z.
  ParticleData ball = read_particles(dir / "ball.xyz");
  write_particles(dir / "ball.ply", ball, {});
  expect_input_error([&] { read_particles(dir / "ball.ply", dim_option(2)); }, {"ball.ply", "would drop z"});
  EXPECT_EQ(read_particles(dir / "ball.ply", drop).dim, 2);
}

}  // namespace
}  // namespace brink::io::test
