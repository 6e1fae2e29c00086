// Walks a legacy VTK file: keyword lines are text in both encodings; the data after them is
// whitespace-separated numbers (ASCII) or raw big-endian values (BINARY).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "io/core/io_error.hpp"
#include "io/formats/vtk/vtk_types.hpp"

namespace brink::io {

class VtkCursor {
 public:
  VtkCursor(const std::filesystem::path& path, std::string_view bytes) : path_(path), bytes_(bytes) {}

  void set_binary(bool binary) { binary_ = binary; }
  bool binary() const { return binary_; }

  // The next line exactly (for the fixed header lines); false at the end of the file.
  bool raw_line(std::string_view& line);
  // The next non-blank line split into words; false at the end of the file. A BINARY data block
  // starts right after the line this returns.
  bool words(std::vector<std::string_view>& out);

  std::size_t offset() const { return pos_; }
  void seek(std::size_t offset) { pos_ = offset; }
  std::size_t line_start() const { return line_start_; }  // of the line words() last returned

  // Reads `count` values of `type` in host byte order; `place` ("SCALARS 'rho'") names the array in
  // messages. Throws InputError for truncation and, in ASCII, for a bad number.
  std::vector<std::byte> read(const VtkType& type, std::size_t count, std::string_view place);
  void skip(const VtkType& type, std::size_t count, std::string_view place);

  // "line 12" for ASCII files, "byte 3456" for BINARY ones.
  std::string where(std::size_t offset) const;

  template <typename... Args>
  [[noreturn]] void fail(std::size_t offset, fmt::format_string<Args...> format, Args&&... args) const {
    throw_input(path_, "{}: {}", where(offset), fmt::format(format, std::forward<Args>(args)...));
  }

 private:
  bool token(std::string_view& out);
  [[noreturn]] void truncated(std::string_view place, std::size_t index, std::size_t count) const;

  const std::filesystem::path& path_;
  std::string_view bytes_;
  std::size_t pos_ = 0;
  std::size_t line_start_ = 0;
  bool binary_ = false;
};

}  // namespace brink::io
