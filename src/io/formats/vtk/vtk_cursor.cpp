#include "io/formats/vtk/vtk_cursor.hpp"

#include <algorithm>
#include <cstring>

#include "io/core/ascii_numbers.hpp"
#include "io/core/byte_order.hpp"
#include "io/core/huge_pages.hpp"

namespace brink::io {

namespace {

constexpr bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

std::string shown(std::string_view token) {
  return token.size() <= 40 ? std::string(token) : std::string(token.substr(0, 40)) + "...";
}

}  // namespace

bool VtkCursor::raw_line(std::string_view& line) {
  if (pos_ >= bytes_.size()) return false;
  std::size_t eol = bytes_.find('\n', pos_);
  if (eol == std::string_view::npos) eol = bytes_.size();
  line_start_ = pos_;
  line = bytes_.substr(pos_, eol - pos_);
  if (line.ends_with('\r')) line.remove_suffix(1);
  pos_ = std::min(eol + 1, bytes_.size());
  return true;
}

bool VtkCursor::words(std::vector<std::string_view>& out) {
  out.clear();
  while (pos_ < bytes_.size() && is_space(bytes_[pos_])) ++pos_;
  std::string_view line;
  if (!raw_line(line)) return false;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !is_space(line[i])) ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return true;
}

bool VtkCursor::token(std::string_view& out) {
  while (pos_ < bytes_.size() && is_space(bytes_[pos_])) ++pos_;
  if (pos_ == bytes_.size()) return false;
  const std::size_t start = pos_;
  while (pos_ < bytes_.size() && !is_space(bytes_[pos_])) ++pos_;
  out = bytes_.substr(start, pos_ - start);
  return true;
}

std::string VtkCursor::where(std::size_t offset) const {
  if (binary_) return fmt::format("byte {}", offset);
  offset = std::min(offset, bytes_.size());
  return fmt::format(
      "line {}", 1 + std::count(bytes_.begin(), bytes_.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
}

void VtkCursor::truncated(std::string_view place, std::size_t index, std::size_t count) const {
  throw_input(path_, "{} value {} of {}: unexpected end of file{}", place, index, count,
              binary_ ? " (truncated binary data)" : "");
}

void VtkCursor::skip(const VtkType& type, std::size_t count, std::string_view place) {
  if (binary_) {
    const std::size_t width = scalar_size(type.type);
    const std::size_t left = bytes_.size() - pos_;
    if (type.bit) {
      const std::size_t need = count / 8 + (count % 8 != 0);
      if (left < need) truncated(place, left * 8, count);
      pos_ += need;
    } else {
      if (left / width < count) truncated(place, left / width, count);
      pos_ += count * width;
    }
    return;
  }
  std::string_view value;
  for (std::size_t i = 0; i < count; ++i)
    if (!token(value)) truncated(place, i, count);
}

std::vector<std::byte> VtkCursor::read(const VtkType& type, std::size_t count, std::string_view place) {
  const std::size_t width = scalar_size(type.type);
  const std::size_t start = pos_;
  // Prove the values are there before allocating for a count a damaged header may have inflated.
  if (binary_ || count > bytes_.size() - pos_) {
    skip(type, count, place);
    pos_ = start;
  }
  std::vector<std::byte> values;
  resize_huge(values, count * width);
  if (binary_) {
    if (type.bit) {
      const auto* packed = reinterpret_cast<const unsigned char*>(bytes_.data() + pos_);
      for (std::size_t i = 0; i < count; ++i) values[i] = std::byte((packed[i / 8] >> (7 - i % 8)) & 1u);
      pos_ += count / 8 + (count % 8 != 0);
    } else {
      // No copy for zero values: an empty vector's data() may be null, which memcpy must not see.
      if (count > 0) std::memcpy(values.data(), bytes_.data() + pos_, count * width);
      to_from_host(values.data(), count, width, ByteOrder::big);
      pos_ += count * width;
    }
    return values;
  }
  std::string_view value;
  for (std::size_t i = 0; i < count; ++i) {
    if (!token(value)) truncated(place, i, count);
    const ParseStatus status = parse_scalar(value, type.type, values.data() + i * width);
    if (status != ParseStatus::ok)
      fail(pos_ - value.size(), "{} value {}: '{}' is {} for {}", place, i, shown(value), describe(status),
           vtk_type_name(type.type));
  }
  return values;
}

}  // namespace brink::io
