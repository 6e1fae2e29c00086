// Reads a whole file into memory at once: the parsers then work on one contiguous buffer.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string_view>

#include "io/core/huge_pages.hpp"

namespace brink::io {

// Throws InputError unless `mode` (a stat st_mode) is a regular file: reading a FIFO or a terminal
// would block, a device could be endless.
void refuse_irregular(const std::filesystem::path& path, unsigned mode);
// The same for a path, by stat(); also throws when it is missing.
void require_regular_file(const std::filesystem::path& path);

class FileBytes {
 public:
  // Throws InputError naming the path when it is missing, not a regular file or unreadable.
  explicit FileBytes(const std::filesystem::path& path);

  std::string_view view() const { return {data_.get(), size_}; }
  std::size_t size() const { return size_; }

 private:
  HugeBuffer data_;
  std::size_t size_ = 0;
};

}  // namespace brink::io
