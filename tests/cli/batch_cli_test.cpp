// Batches through the binary: {} frame patterns with and without --frames, -o patterns, --keep-going
// (the bad frame reported, the others written, exit 1) and the total line.
#include <gtest/gtest.h>

#include <cstdio>
#include <regex>

#include "brink/detect.hpp"
#include "brink/io.hpp"
#include "cli/cli_support.hpp"
#include "support/coordinate_rows.hpp"
#include "support/shapes.hpp"

namespace brink {
namespace {

using test::xyz;  // the text input files: x y z rows

std::vector<double> frame(int f) {
  return test::lattice_ball(3.0 + 0.5 * f, 0.5, 0.2, 0.0, static_cast<unsigned>(f + 1));
}

std::vector<std::uint8_t> flags(const std::vector<double>& c) {
  DetectOptions o;
  o.rho = 0.6;
  return detect_boundary(c, 3, o).is_boundary;
}

std::size_t count(const std::vector<std::uint8_t>& f) {
  return static_cast<std::size_t>(std::count(f.begin(), f.end(), 1));
}

TEST(BatchCli, PatternInputsWithAPatternOutput) {
  test::Scratch dir;
  for (int f = 0; f < 4; ++f) dir.write("frame_" + std::to_string(f) + ".xyz", xyz(frame(f)));
  auto r = dir.brink("detect frame_{}.xyz -o out_{}.txt --rho 0.6");
  ASSERT_EQ(r.code, 0) << r.err;
  std::size_t particles = 0, boundary = 0;
  for (int f = 0; f < 4; ++f) {
    const auto expected = flags(frame(f));
    EXPECT_EQ(test::read_flags(dir / ("out_" + std::to_string(f) + ".txt")), expected) << f;
    particles += expected.size();
    boundary += count(expected);
  }
  // The total line adds up the frames.
  EXPECT_NE(r.out.find("total: 4 frames, " + std::to_string(particles) + " particles, " +
                       std::to_string(boundary) + " boundary"),
            std::string::npos)
      << r.out;
  // --frames picks a range; zero-padded placeholders.
  dir.write("p_007.xyz", xyz(frame(1)));
  dir.write("p_008.xyz", xyz(frame(2)));
  r = dir.brink("detect p_{:03}.xyz --frames 7..8 --output-dir sub --rho 0.6 -q");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(test::read_flags(dir / "sub/p_007.txt"), flags(frame(1)));
  EXPECT_EQ(test::read_flags(dir / "sub/p_008.txt"), flags(frame(2)));
  EXPECT_NE(r.out.find("total: 2 frames"), std::string::npos) << r.out;
  r = dir.brink("detect frame_{}.xyz --frames 1..2 -o only_{}.txt --rho 0.6 -q");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "only_0.txt"));
  EXPECT_TRUE(std::filesystem::exists(dir / "only_2.txt"));
}

TEST(BatchCli, PatternMistakesAreRefusedBeforeAnyWork) {
  test::Scratch dir;
  dir.write("frame_1.xyz", xyz(frame(1)));
  dir.write("a.xyz", xyz(frame(1)));
  const auto before = dir.files();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"detect frame_{}.xyz --frames 2..3 -o o_{}.txt --rho 0.6",
       "frame_{}.xyz: no file in . matches frame_{}.xyz with a frame number in 2..3"},
      {"detect none_{}.xyz -o o_{}.txt --rho 0.6", "none_{}.xyz: no file in . matches none_{}.xyz"},
      {"detect frame_{}.xyz -s 1 --frames 1..2 -o o_{}.txt --rho 0.6", "excludes"},
      {"detect a.xyz -o o_{}.txt --rho 0.6", "a pattern output needs pattern inputs"},
      {"detect a.xyz --frames 1..2 -o o.txt --rho 0.6",
       "--frames (or -s/-e) needs an input with a {} placeholder"},
      {"detect frame_{}.xyz --frames 3..1 -o o_{}.txt --rho 0.6", "--frames '3..1'"},
      {"detect frame_{x}.xyz -o o.txt --rho 0.6", "is no frame placeholder"},
      {"detect frame_{}.xyz -o o.txt --rho 0.6 --frames 1..1 --output-format ply", "conflicts with -o o.txt"},
  };
  for (const auto& [args, message] : cases) {
    const auto r = dir.brink(args);
    EXPECT_EQ(r.code, 1) << args;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << "\n" << r.err;
    EXPECT_EQ(dir.files(), before) << args;
  }
}

// PySPH numbers its dumps by iteration (_0, _100, _200): every file the pattern matches is a frame, in
// the order of the numbers, padded or not, and the gaps are one note, as splashsurf does it.
TEST(BatchCli, PatternsTakeEveryNumberedFileAndSkipGaps) {
  test::Scratch dir;
  for (const char* name : {"d_0.xyz", "d_100.xyz", "d_0200.xyz", "d_1000.xyz"})
    dir.write(name, xyz(frame(1)));
  dir.write("d_x.xyz", xyz(frame(1)));    // no number: not a frame
  dir.write("d_12.xyzz", xyz(frame(1)));  // another suffix
  auto r = dir.brink("detect d_{}.xyz -o o_{}.txt --rho 0.6");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* name : {"o_0.txt", "o_100.txt", "o_200.txt", "o_1000.txt"})
    EXPECT_EQ(test::read_flags(dir / name), flags(frame(1))) << name;
  EXPECT_NE(r.out.find("total: 4 frames"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("d_{}.xyz: 4 frames from 0 to 1000, 997 numbers missing in 3 gaps (skipped)"),
            std::string::npos)
      << r.err;
  // The frames run in the order of their numbers, not of their names (d_1000 after d_0200).
  const std::size_t at_200 = r.out.find("d_0200.xyz:"), at_1000 = r.out.find("d_1000.xyz:");
  ASSERT_NE(at_200, std::string::npos);
  EXPECT_LT(at_200, at_1000) << r.out;
  // --frames bounds the numbers without needing each to exist; -s/-e are its two sides.
  r = dir.brink("detect d_{}.xyz --frames 50..999 -o a_{}.txt --rho 0.6 -q");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(dir.files_matching("a_"), (std::vector<std::string>{"a_100.txt", "a_200.txt"}));
  r = dir.brink("detect d_{}.xyz -s 100 -o b_{}.txt --rho 0.6 -q");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(dir.files_matching("b_"), (std::vector<std::string>{"b_100.txt", "b_1000.txt", "b_200.txt"}));
  r = dir.brink("detect d_{}.xyz -e 100 -o c_{}.txt --rho 0.6 -q");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(dir.files_matching("c_"), (std::vector<std::string>{"c_0.txt", "c_100.txt"}));
  // {:04} takes only the four-digit names.
  r = dir.brink("detect d_{:04}.xyz -o e_{}.txt --rho 0.6 -q");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(dir.files_matching("e_"), (std::vector<std::string>{"e_1000.txt", "e_200.txt"}));
  // Untimed frames are numbered in the .pvd by their names' numbers, gaps and all.
  r = dir.brink("detect d_{}.xyz --output-dir series --output-format vtu --rho 0.6 -q");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string pvd = test::slurp(dir / "series/d.pvd");
  for (const char* step : {"timestep=\"0\"", "timestep=\"100\"", "timestep=\"200\"", "timestep=\"1000\""})
    EXPECT_NE(pvd.find(step), std::string::npos) << step << "\n" << pvd;
  EXPECT_NE(r.err.find("by the numbers in their names (0 to 1000)"), std::string::npos) << r.err;
  // Two names for one number are refused, naming both.
  dir.write("d_07.xyz", xyz(frame(1)));
  dir.write("d_7.xyz", xyz(frame(1)));
  r = dir.brink("detect d_{}.xyz -o f_{}.txt --rho 0.6 -q");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("d_07.xyz and d_7.xyz are both frame 7"), std::string::npos) << r.err;
}

TEST(BatchCli, KeepGoingReportsTheBadFrameWritesTheOthersAndExitsOne) {
  test::Scratch dir;
  dir.write("f_0.xyz", xyz(frame(0)));
  dir.write("f_1.xyz", "0 0 0\n1 nan 0\n");
  dir.write("f_2.xyz", xyz(frame(2)));
  auto r = dir.brink("detect f_{}.xyz --output-dir out --keep-going --rho 0.6");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_EQ(test::read_flags(dir / "out/f_0.txt"), flags(frame(0)));
  EXPECT_EQ(test::read_flags(dir / "out/f_2.txt"), flags(frame(2)));
  EXPECT_FALSE(std::filesystem::exists(dir / "out/f_1.txt"));
  EXPECT_NE(r.err.find("f_1.xyz: line 2"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("1 of 3 frames failed: f_1.xyz"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("total: 2 frames, " + std::to_string(frame(0).size() / 3 + frame(2).size() / 3) +
                       " particles"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("1 failed"), std::string::npos) << r.out;
  // Without --keep-going the batch stops at the bad frame: the frame after it is not written.
  r = dir.brink("detect f_{}.xyz --output-dir stop --rho 0.6");
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(std::filesystem::exists(dir / "stop/f_0.txt"));
  EXPECT_FALSE(std::filesystem::exists(dir / "stop/f_2.txt"));
}

// With --keep-going a bad frame leaves a gap in the .pvd: frames without a time are numbered by their
// place in the input (issue 27 #15: frame 3 of 0-4 bad gave the last file, index 4, time step 3).
TEST(BatchCli, KeepGoingLeavesAGapInTheCollectionSteps) {
  test::Scratch dir;
  for (int f = 0; f < 5; ++f)
    dir.write("f_" + std::to_string(f) + ".xyz", f == 3 ? "0 0 0\n1 nan 0\n" : xyz(frame(f)));
  const auto r = dir.brink("detect f_{}.xyz --output-dir out --output-format vtu --keep-going --rho 0.6 -q");
  EXPECT_EQ(r.code, 1) << r.err;
  const std::vector<io::CollectionEntry> entries = io::read_collection(dir / "out/f.pvd");
  std::vector<double> times;
  std::vector<std::string> files;
  for (const auto& e : entries) {
    times.push_back(e.time);
    files.push_back(e.file.filename().string());
  }
  EXPECT_EQ(times, (std::vector<double>{0, 1, 2, 4}));
  EXPECT_EQ(files, (std::vector<std::string>{"f_0.vtu", "f_1.vtu", "f_2.vtu", "f_4.vtu"}));
}

TEST(BatchCli, ReconstructTakesPatternsAndKeepsGoing) {
  test::Scratch dir;
  dir.write("s_1.xyz", xyz(test::lattice_ball(3.0, 0.5, 0.2)));
  dir.write("s_2.xyz", "1 2 3\nbad\n");
  const auto r = dir.brink("reconstruct s_{}.xyz -o mesh_{}.ply --keep-going --rho 0.6 --method hpr -q");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir / "mesh_1.ply"));
  EXPECT_FALSE(std::filesystem::exists(dir / "mesh_2.ply"));
  EXPECT_NE(r.err.find("s_2.xyz: line 2"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("total: 1 frame,"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace brink
