#include "io/formats/npz/npy_format.hpp"

#include <cstring>

#include "io/core/io_error.hpp"

namespace brink::io {

std::optional<NumpyType> numpy_type(std::string_view descr) {
  ByteOrder order = host_byte_order();
  if (!descr.empty() && (descr[0] == '<' || descr[0] == '>' || descr[0] == '|' || descr[0] == '=')) {
    if (descr[0] == '<') order = ByteOrder::little;
    if (descr[0] == '>') order = ByteOrder::big;
    descr.remove_prefix(1);
  }
  if (descr.size() != 2) return std::nullopt;
  const char kind = descr[0];
  const char size = descr[1];
  auto pick = [&](AttributeType type) { return std::optional<NumpyType>(NumpyType{type, order}); };
  switch (kind) {
    case 'f':
      if (size == '4') return pick(AttributeType::float32);
      if (size == '8') return pick(AttributeType::float64);
      return std::nullopt;
    case 'i':
      if (size == '1') return pick(AttributeType::int8);
      if (size == '2') return pick(AttributeType::int16);
      if (size == '4') return pick(AttributeType::int32);
      if (size == '8') return pick(AttributeType::int64);
      return std::nullopt;
    case 'u':
      if (size == '1') return pick(AttributeType::uint8);
      if (size == '2') return pick(AttributeType::uint16);
      if (size == '4') return pick(AttributeType::uint32);
      if (size == '8') return pick(AttributeType::uint64);
      return std::nullopt;
    case 'b':
      if (size == '1') return pick(AttributeType::uint8);
      return std::nullopt;
    default:
      return std::nullopt;
  }
}

std::optional<std::size_t> element_count(const std::vector<std::size_t>& shape) {
  std::size_t count = 1;
  for (const std::size_t extent : shape) {
    if (extent != 0 && count > static_cast<std::size_t>(-1) / extent) return std::nullopt;
    count *= extent;
  }
  return count;
}

std::size_t NumpyArray::count() const {
  return element_count(shape).value_or(0);
}

namespace {

// The header is a Python dict literal, e.g. {'descr': '<f8', 'fortran_order': False, 'shape': (5,), }:
// string keys; values are strings, True/False or tuples of integers.
class Literal {
 public:
  Literal(const std::filesystem::path& path, std::string_view entry, std::string_view text, std::size_t base)
      : path_(path), entry_(entry), text_(text), base_(base) {}

  NpyHeader parse() {
    NpyHeader header;
    bool seen[3] = {false, false, false};
    expect('{');
    while (!peek('}')) {
      const std::string key = string();
      expect(':');
      if (key == "descr") {
        if (peek('[')) fail("a structured dtype (several fields) is not a particle array");
        header.descr = string();
        seen[0] = true;
      } else if (key == "fortran_order") {
        header.fortran_order = boolean();
        seen[1] = true;
      } else if (key == "shape") {
        header.shape = shape();
        seen[2] = true;
      } else {
        fail("unknown header key '" + key + "'");
      }
      if (!peek('}')) expect(',');
    }
    expect('}');
    if (!seen[0] || !seen[1] || !seen[2]) fail("the header lacks descr, fortran_order or shape");
    return header;
  }

 private:
  [[noreturn]] void fail(const std::string& what) {
    throw_input(path_, "{}: .npy header byte {}: {}", entry_, base_ + at_, what);
  }
  void skip_space() {
    while (at_ < text_.size() && (text_[at_] == ' ' || text_[at_] == '\n' || text_[at_] == '\t')) ++at_;
  }
  bool peek(char c) {
    skip_space();
    return at_ < text_.size() && text_[at_] == c;
  }
  void expect(char c) {
    if (!peek(c)) fail(std::string("expected '") + c + "'");
    ++at_;
  }
  std::string string() {
    skip_space();
    if (at_ >= text_.size() || (text_[at_] != '\'' && text_[at_] != '"')) fail("expected a quoted string");
    const char quote = text_[at_++];
    const std::size_t end = text_.find(quote, at_);
    if (end == std::string_view::npos) fail("unterminated string");
    std::string value(text_.substr(at_, end - at_));
    at_ = end + 1;
    return value;
  }
  bool boolean() {
    skip_space();
    if (text_.substr(at_, 4) == "True") {
      at_ += 4;
      return true;
    }
    if (text_.substr(at_, 5) == "False") {
      at_ += 5;
      return false;
    }
    fail("expected True or False");
  }
  std::vector<std::size_t> shape() {
    std::vector<std::size_t> extents;
    expect('(');
    while (!peek(')')) {
      std::size_t value = 0;
      const std::size_t start = at_;
      while (at_ < text_.size() && text_[at_] >= '0' && text_[at_] <= '9') {
        const std::size_t digit = static_cast<std::size_t>(text_[at_] - '0');
        if (value > (static_cast<std::size_t>(-1) - digit) / 10) fail("a shape extent overflows");
        value = value * 10 + digit;
        ++at_;
      }
      if (at_ == start) fail("expected a non-negative integer in the shape");
      if (at_ < text_.size() && text_[at_] == 'L') ++at_;  // Python 2 longs
      extents.push_back(value);
      if (extents.size() > 32) fail("more than 32 dimensions");
      if (!peek(')')) expect(',');
    }
    expect(')');
    return extents;
  }

  const std::filesystem::path& path_;
  std::string_view entry_;
  std::string_view text_;
  std::size_t base_;
  std::size_t at_ = 0;
};

}  // namespace

NpyHeader parse_npy_header(const std::filesystem::path& path, std::string_view entry,
                           std::string_view bytes) {
  if (bytes.size() < 10 || std::memcmp(bytes.data(), "\x93NUMPY", 6) != 0)
    throw_input(path, "{}: byte 0: not a .npy array (no \\x93NUMPY magic)", entry);
  const auto major = static_cast<unsigned char>(bytes[6]);
  std::size_t length = 0;
  std::size_t start = 0;
  if (major == 1) {
    length = static_cast<unsigned char>(bytes[8]) |
             static_cast<std::size_t>(static_cast<unsigned char>(bytes[9])) << 8;
    start = 10;
  } else if (major == 2 || major == 3) {
    if (bytes.size() < 12) throw_input(path, "{}: byte 8: the header length ends early (truncated)", entry);
    for (int b = 0; b < 4; ++b)
      length |= static_cast<std::size_t>(static_cast<unsigned char>(bytes[8 + b])) << (8 * b);
    start = 12;
  } else {
    throw_input(path, "{}: byte 6: .npy format version {} is not known (1 to 3 are)", entry, major);
  }
  if (length > bytes.size() - start)
    throw_input(path, "{}: byte {}: a {}-byte header does not fit in the {} bytes left (truncated)", entry,
                start, length, bytes.size() - start);
  NpyHeader header = Literal(path, entry, bytes.substr(start, length), start).parse();
  header.data_offset = start + length;
  return header;
}

}  // namespace brink::io
