// A .pvtu output replaces an earlier one as one commit (issue 27 #8): the run is killed (SIGKILL, as
// a power cut: nothing cleaned up) between its steps, through the BRINK_TEST_KILL_AT points, and the
// earlier output must still read back whole, or the new one whole. Ctrl-C after a piece was renamed
// once left the earlier index over a new piece whose arrays did not match it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "brink/io.hpp"
#include "cli/cli_support.hpp"

namespace brink {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> pieces_in(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(folder)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// The particles of `index` with every attribute, as brink reads them (throws when a piece is missing
// or its arrays differ from the index).
struct Whole {
  std::vector<double> coordinates;
  std::vector<std::pair<std::string, std::vector<std::byte>>> attributes;  // name, bytes
};
Whole read_whole(const fs::path& index) {
  const io::ParticleData data = io::read_particles(index);
  Whole whole{data.coordinates, {}};
  for (const io::AttributeValues& a : io::attribute_values(data))
    whole.attributes.emplace_back(a.info.name, std::vector<std::byte>(a.bytes.begin(), a.bytes.end()));
  return whole;
}

class PvtuCommit : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_.write("big.xyz", test::lattice_xyz(125));
    dir_.write("small.xyz", test::lattice_xyz(75));
    const auto r = dir_.brink("detect big.xyz -o out.pvtu --rho 1 -q");
    ASSERT_EQ(r.code, 0) << r.err;
    before_ = read_whole(dir_ / "out.pvtu");
    ASSERT_EQ(before_.coordinates.size(), 3u * 125);
    ASSERT_FALSE(before_.attributes.empty());
  }
  // Runs detect on small.xyz into out.pvtu, killed at `point`.
  test::Run killed_at(const std::string& point) {
    return dir_.brink("detect small.xyz -o out.pvtu --rho 1 -q", "BRINK_TEST_KILL_AT=" + point);
  }

  test::Scratch dir_;
  Whole before_;
};

TEST_F(PvtuCommit, KilledAfterThePiecesTheEarlierOutputReadsBackWhole) {
  const test::Run r = killed_at("pvtu-pieces-written");
  EXPECT_EQ(r.code, 128 + 9) << "not killed at the point: " << r.err;
  const auto after = read_whole(dir_ / "out.pvtu");
  EXPECT_EQ(after.coordinates, before_.coordinates);
  EXPECT_TRUE(after.attributes == before_.attributes);
  // The interrupted run's piece is an orphan no index lists; the next run removes it and the
  // earlier piece, and leaves one piece, its own.
  EXPECT_EQ(pieces_in(dir_ / "out").size(), 2u);
  ASSERT_EQ(dir_.brink("detect small.xyz -o out.pvtu --rho 1 -q").code, 0);
  EXPECT_EQ(read_whole(dir_ / "out.pvtu").coordinates.size(), 3u * 75);
  EXPECT_EQ(pieces_in(dir_ / "out").size(), 1u);
}

TEST_F(PvtuCommit, KilledAfterTheIndexTheNewOutputReadsBackWhole) {
  const test::Run r = killed_at("pvtu-index-written");
  EXPECT_EQ(r.code, 128 + 9) << "not killed at the point: " << r.err;
  EXPECT_EQ(read_whole(dir_ / "out.pvtu").coordinates.size(), 3u * 75);
  const std::vector<std::string> left = pieces_in(dir_ / "out");
  EXPECT_EQ(left.size(), 2u);  // the earlier piece is still there, unlisted
  ASSERT_EQ(dir_.brink("detect big.xyz -o out.pvtu --rho 1 -q").code, 0);
  EXPECT_EQ(read_whole(dir_ / "out.pvtu").coordinates, before_.coordinates);
  EXPECT_EQ(pieces_in(dir_ / "out").size(), 1u);
}

// A control character in a name an index would list (issue 27 #15: a newline was written as %0A, so
// brink could not read its own output): refused before any work, naming the index and the name,
// with nothing written.
TEST(IndexNames, AControlCharacterInAListedNameIsRefusedBeforeAnyWork) {
  const test::Scratch dir;
  dir.write("in.xyz", test::lattice_xyz(125));
  fs::create_directory(dir / "frames");
  dir.write("frames/f\n1.xyz", test::lattice_xyz(125));
  dir.write("frames/f2.xyz", test::lattice_xyz(125));
  const std::vector<std::string> before = pieces_in(dir.path());
  for (const std::string& args :
       {std::string(R"x(detect in.xyz -o "$(printf 'n\nl.pvtu')" --rho 1 -q)x"),
        std::string("detect frames/*.xyz --output-dir out --output-format vtu --rho 1 -q")}) {
    const test::Run r = dir.brink(args);
    EXPECT_EQ(r.code, 1) << args << "\n" << r.err;
    EXPECT_NE(r.err.find("cannot list"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("\\x0A"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
    EXPECT_EQ(pieces_in(dir.path()), before) << args;
  }
  // A name without one is listed and reads back.
  ASSERT_EQ(dir.brink("detect in.xyz -o 'a b&c.pvtu' --rho 1 -q").code, 0);
  EXPECT_EQ(io::read_particles(dir / "a b&c.pvtu").size(), 125u);
}

}  // namespace
}  // namespace brink
