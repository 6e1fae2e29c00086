// Shared by the partial-read tests: a scratch folder, and the check that a share is the whole-file
// reader's slice.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "brink/io.hpp"
#include "io/core/attribute_store.hpp"

namespace brink::test {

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

// Particles [begin, end) of `whole`, as a reader of that share should give them.
inline void expect_slice(const io::ParticleData& share, const io::ParticleData& whole, std::size_t begin,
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

}  // namespace brink::test
