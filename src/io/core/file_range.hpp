// Reading parts of a file by offset, for the readers of one rank's share of a frame (MPI): pread
// into buffers of their own pages, so that a rank touches only its own bytes of the file.
#pragma once

#include <cstddef>
#include <filesystem>

namespace brink::io {

// An open regular file read by offset. Throws InputError naming the file when it is missing, not a
// regular file or unreadable.
class RangeFile {
 public:
  explicit RangeFile(const std::filesystem::path& path);
  ~RangeFile();
  RangeFile(const RangeFile&) = delete;
  RangeFile& operator=(const RangeFile&) = delete;

  std::size_t size() const { return size_; }
  // `count` bytes from `offset` into `out`; fewer only at the end of the file.
  std::size_t read(std::size_t offset, std::size_t count, char* out) const;

 private:
  const std::filesystem::path& path_;
  int fd_ = -1;
  std::size_t size_ = 0;
};

// A share's bytes in pages of their own (mmap): freeing a buffer this size through malloc would
// raise glibc's mmap threshold to it, and the detection's later buffers would then come from the
// heap and fragment it (docs/performance.md, "Measured choices"). Advised for
// huge pages, as the whole-file reader's buffer is (huge_pages.hpp).
class PageBuffer {
 public:
  explicit PageBuffer(std::size_t size);  // throws std::bad_alloc
  ~PageBuffer();
  PageBuffer(const PageBuffer&) = delete;
  PageBuffer& operator=(const PageBuffer&) = delete;
  char* data() const { return data_; }
  std::size_t size() const { return size_; }

 private:
  char* data_ = nullptr;
  std::size_t size_ = 0;
};

}  // namespace brink::io
