// Base64 (RFC 4648, standard alphabet) for VTK XML's "binary" arrays and base64 appended data.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace brink::io {

// Decodes base64 text a few bytes at a time. VTK writes an array's header and its data as two
// base64 runs, each padded on its own, one directly after the other; each group of four characters
// is therefore decoded on its own, so "AAAA" + "AA==" + "BBBB" is 4 bytes of header then 3 of data.
// Whitespace between characters is skipped.
class Base64Reader {
 public:
  explicit Base64Reader(std::string_view text) : text_(text) {}

  enum class Status { ok, end, bad_character };
  // Fills `out` with the next `size` decoded bytes. Returns end when the text ends first and
  // bad_character at a character outside the alphabet (or misplaced padding); position() then
  // says where, counting characters of `text`.
  Status read(std::byte* out, std::size_t size);
  std::size_t position() const { return pos_; }

 private:
  bool next_group();

  std::string_view text_;
  std::size_t pos_ = 0;
  unsigned char pending_[3] = {};
  std::size_t pending_begin_ = 0;
  std::size_t pending_end_ = 0;
  bool bad_ = false;
};

// Appends the base64 encoding of `size` bytes, padded, to `out`.
void append_base64(std::string& out, const void* data, std::size_t size);

}  // namespace brink::io
