#include "io/core/base64.hpp"

#include <array>
#include <cstring>

namespace brink::io {

namespace {

constexpr char alphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

// 0..63 for the alphabet, 64 for '=', 65 for whitespace, 255 for anything else.
constexpr std::array<unsigned char, 256> make_table() {
  std::array<unsigned char, 256> table{};
  for (auto& entry : table) entry = 255;
  for (unsigned i = 0; i < 64; ++i)
    table[static_cast<unsigned char>(alphabet[i])] = static_cast<unsigned char>(i);
  table['='] = 64;
  for (const char c : {' ', '\t', '\n', '\r', '\f', '\v'}) table[static_cast<unsigned char>(c)] = 65;
  return table;
}
constexpr std::array<unsigned char, 256> table = make_table();

}  // namespace

bool Base64Reader::next_group() {
  unsigned char digits[4];
  std::size_t have = 0;
  std::size_t padding = 0;
  while (have < 4) {
    if (pos_ >= text_.size()) {
      if (have != 0) bad_ = true;  // a group cut short
      return false;
    }
    const unsigned char code = table[static_cast<unsigned char>(text_[pos_])];
    if (code == 65) {
      ++pos_;
      continue;
    }
    // '=' only at the end of a group, after at least two digits; a digit never after '='.
    if (code == 255 || (code == 64 && have < 2) || (code < 64 && padding > 0)) {
      bad_ = true;
      return false;
    }
    if (code == 64) ++padding;
    digits[have++] = code == 64 ? 0 : code;
    ++pos_;
  }
  const unsigned value = (unsigned{digits[0]} << 18) | (unsigned{digits[1]} << 12) |
                         (unsigned{digits[2]} << 6) | unsigned{digits[3]};
  pending_[0] = static_cast<unsigned char>(value >> 16);
  pending_[1] = static_cast<unsigned char>(value >> 8);
  pending_[2] = static_cast<unsigned char>(value);
  pending_begin_ = 0;
  pending_end_ = 3 - padding;
  return true;
}

Base64Reader::Status Base64Reader::read(std::byte* out, std::size_t size) {
  std::size_t done = 0;
  while (done < size) {
    if (pending_begin_ == pending_end_) {
      // Whole groups straight into `out` while at least three bytes are wanted: the common case.
      while (size - done >= 3 && pos_ + 4 <= text_.size()) {
        const unsigned char a = table[static_cast<unsigned char>(text_[pos_])];
        const unsigned char b = table[static_cast<unsigned char>(text_[pos_ + 1])];
        const unsigned char c = table[static_cast<unsigned char>(text_[pos_ + 2])];
        const unsigned char d = table[static_cast<unsigned char>(text_[pos_ + 3])];
        if ((a | b | c | d) >= 64) break;  // padding, whitespace or a bad character: the slow path
        const unsigned value = (unsigned{a} << 18) | (unsigned{b} << 12) | (unsigned{c} << 6) | unsigned{d};
        out[done] = static_cast<std::byte>(value >> 16);
        out[done + 1] = static_cast<std::byte>(value >> 8);
        out[done + 2] = static_cast<std::byte>(value);
        done += 3;
        pos_ += 4;
      }
      if (done == size) break;
      if (!next_group()) return bad_ ? Status::bad_character : Status::end;
      continue;
    }
    out[done++] = static_cast<std::byte>(pending_[pending_begin_++]);
  }
  return Status::ok;
}

void append_base64(std::string& out, const void* data, std::size_t size) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  const std::size_t start = out.size();
  out.resize(start + (size + 2) / 3 * 4);
  char* put = out.data() + start;
  std::size_t i = 0;
  for (; i + 3 <= size; i += 3, put += 4) {
    const unsigned value = (unsigned{bytes[i]} << 16) | (unsigned{bytes[i + 1]} << 8) | bytes[i + 2];
    put[0] = alphabet[value >> 18];
    put[1] = alphabet[(value >> 12) & 63];
    put[2] = alphabet[(value >> 6) & 63];
    put[3] = alphabet[value & 63];
  }
  if (i < size) {
    const unsigned value = (unsigned{bytes[i]} << 16) | (i + 1 < size ? unsigned{bytes[i + 1]} << 8 : 0u);
    put[0] = alphabet[value >> 18];
    put[1] = alphabet[(value >> 12) & 63];
    put[2] = i + 1 < size ? alphabet[(value >> 6) & 63] : '=';
    put[3] = '=';
  }
}

}  // namespace brink::io
