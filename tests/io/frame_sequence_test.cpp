// Frame patterns (brink/frames.hpp) against the folder's listing: which names are frames, their
// order, the gaps counted, and the refusals.
#include <gtest/gtest.h>

#include <fstream>

#include "brink/frames.hpp"
#include "io_test_support.hpp"

namespace brink::io::test {
namespace {

void touch(const ScratchDir& dir, const std::string& name) {
  std::ofstream(dir / name) << "0 0 0\n";
}

std::vector<long> indices(const FrameSequence& s) {
  std::vector<long> out;
  for (const FrameFile& f : s.frames) out.push_back(f.index);
  return out;
}

TEST(FrameSequence, EveryNumberPaddedOrNotInNumberOrderWithGapsCounted) {
  ScratchDir dir;
  for (const char* name :
       {"f_3.vtk", "f_0010.vtk", "f_200.vtk", "f_.vtk", "f_1x.vtk", "g_4.vtk", "f_5.vtk.bak"})
    touch(dir, name);
  std::filesystem::create_directory(dir / "f_7.vtk");  // a folder is no frame
  const FrameSequence s = expand_frames((dir / "f_{}.vtk").string());
  EXPECT_EQ(indices(s), (std::vector<long>{3, 10, 200}));
  EXPECT_EQ(s.frames[1].path, (dir / "f_0010.vtk").string());
  EXPECT_EQ(s.gaps, 2u);
  EXPECT_EQ(s.missing_indices, 6u + 189u);
  EXPECT_EQ(indices(expand_frames((dir / "f_{}.vtk").string(), 4, 200)), (std::vector<long>{10, 200}));
  EXPECT_EQ(indices(expand_frames((dir / "f_{:04}.vtk").string())), (std::vector<long>{10}));
  EXPECT_EQ(fill_frame_pattern("f_{:04}.vtk", 12345), "f_12345.vtk");
  EXPECT_EQ(fill_frame_pattern("f_{}.vtk", 7), "f_7.vtk");
}

TEST(FrameSequence, RefusalsNameThePatternAndTheFolder) {
  ScratchDir dir;
  touch(dir, "f_1.vtk");
  touch(dir, "f_01.vtk");
  const std::string pattern = (dir / "f_{}.vtk").string();
  expect_input_error([&] { expand_frames(pattern); }, {pattern, "f_01.vtk and", "f_1.vtk are both frame 1"});
  expect_input_error([&] { expand_frames((dir / "h_{}.vtk").string()); },
                     {"no file in " + dir.path().string() + " matches h_{}.vtk"});
  expect_input_error([&] { expand_frames((dir / "{}" / "a.vtk").string()); },
                     {"must be in the file name, not a folder"});
  expect_input_error([&] { expand_frames((dir / "nowhere" / "a_{}.vtk").string()); },
                     {"cannot list the folder"});
  expect_input_error([&] { expand_frames((dir / "a_{}_{}.vtk").string()); },
                     {"more than one frame placeholder"});
}

}  // namespace
}  // namespace brink::io::test
