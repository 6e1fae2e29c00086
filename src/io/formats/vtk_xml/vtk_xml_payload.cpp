#include "io/formats/vtk_xml/vtk_xml_payload.hpp"

#include <zlib.h>

#include <cctype>
#include <cstring>
#include <limits>

#include "io/core/ascii_numbers.hpp"
#include "io/core/base64.hpp"
#include "io/core/huge_pages.hpp"
#include "io/core/io_error.hpp"
#include "validation/team.hpp"

namespace brink::io {

namespace {

constexpr std::size_t zlib_max_ratio = kZlibMaxRatio;

// Where the binary bytes of one array come from: raw file bytes or base64 text.
class ByteSource {
 public:
  ByteSource(const std::filesystem::path& path, const DataArrayPlace& place, std::string_view bytes,
             std::size_t file_offset, bool base64)
      : path_(path),
        place_(place),
        bytes_(bytes),
        file_offset_(file_offset),
        base64_(base64),
        decoder_(bytes) {}

  // Bytes that may still come: an upper bound, to refuse absurd sizes before allocating them.
  std::size_t available() const {
    return base64_ ? (bytes_.size() - decoder_.position()) / 4 * 3 + 3 : bytes_.size() - raw_pos_;
  }

  void take(std::byte* out, std::size_t size, std::string_view what) {
    if (size == 0) return;  // an empty array's `out` may be null, which memcpy must not get
    if (!base64_) {
      if (size > bytes_.size() - raw_pos_)
        fail(raw_pos_, "{} needs {} bytes but the file ends {} bytes later (truncated?)", what, size,
             bytes_.size() - raw_pos_);
      std::memcpy(out, bytes_.data() + raw_pos_, size);
      raw_pos_ += size;
      return;
    }
    switch (decoder_.read(out, size)) {
      case Base64Reader::Status::ok:
        return;
      case Base64Reader::Status::end:
        fail(decoder_.position(), "the base64 text ends inside the {} (truncated?)", what);
      case Base64Reader::Status::bad_character:
        fail(decoder_.position(), "bad base64 character '{}' in the {}", printable(decoder_.position()),
             what);
    }
  }

  // A view of the next `size` raw bytes without copying (raw sources only).
  const std::byte* take_view(std::size_t size, std::string_view what) {
    if (size > bytes_.size() - raw_pos_)
      fail(raw_pos_, "{} needs {} bytes but the file ends {} bytes later (truncated?)", what, size,
           bytes_.size() - raw_pos_);
    const auto* view = reinterpret_cast<const std::byte*>(bytes_.data() + raw_pos_);
    raw_pos_ += size;
    return view;
  }

  bool base64() const { return base64_; }

  std::uint64_t header_value(ByteOrder order, std::size_t width, std::string_view what) {
    std::byte word[8] = {};
    take(word, width, what);
    return unsigned_word(word, width, order);
  }

  template <typename... Args>
  [[noreturn]] void fail(std::size_t at, fmt::format_string<Args...> format, Args&&... args) const {
    throw_input(path_, "{} (byte {}): {}", place_.where, file_offset_ + at,
                fmt::format(format, std::forward<Args>(args)...));
  }

 private:
  std::string printable(std::size_t at) const {
    const std::size_t i = at < bytes_.size() ? at : bytes_.size() - 1;
    const auto c = static_cast<unsigned char>(bytes_[i]);
    return std::isprint(c) ? std::string(1, static_cast<char>(c)) : fmt::format("\\x{:02x}", c);
  }

  const std::filesystem::path& path_;
  const DataArrayPlace& place_;
  std::string_view bytes_;
  std::size_t file_offset_;
  bool base64_;
  Base64Reader decoder_;
  std::size_t raw_pos_ = 0;
};

std::vector<std::byte> read_uncompressed(ByteSource& source, const VtkXmlEncoding& encoding,
                                         std::size_t expected) {
  const std::uint64_t size = source.header_value(encoding.byte_order, encoding.header_bytes, "size header");
  if (size != expected)
    source.fail(0, "its header says {} bytes of data, but the array's size needs {}", size, expected);
  if (expected > source.available())
    source.fail(0, "{} bytes of data declared, only {} left in the file (truncated?)", expected,
                source.available());
  std::vector<std::byte> out;
  resize_huge(out, expected);
  source.take(out.data(), expected, "data");
  return out;
}

std::vector<std::byte> read_compressed(ByteSource& source, const VtkXmlEncoding& encoding,
                                       std::size_t expected) {
  const std::size_t width = encoding.header_bytes;
  const std::uint64_t blocks = source.header_value(encoding.byte_order, width, "compression header");
  const std::uint64_t block_size = source.header_value(encoding.byte_order, width, "compression header");
  const std::uint64_t last_size = source.header_value(encoding.byte_order, width, "compression header");
  if (blocks > source.available() / width)
    source.fail(0, "the compression header declares {} blocks, more than the file holds", blocks);
  std::uint64_t total = 0;
  if (blocks > 0) {
    const std::uint64_t last = last_size == 0 ? block_size : last_size;
    if (last > block_size || __builtin_mul_overflow(blocks - 1, block_size, &total) ||
        __builtin_add_overflow(total, last, &total))
      source.fail(0, "inconsistent compression header ({} blocks of {} bytes, the last {})", blocks,
                  block_size, last_size);
  }
  if (total != expected)
    source.fail(0, "the compression header says {} bytes uncompressed, but the array's size needs {}", total,
                expected);
  std::vector<std::uint64_t> sizes(blocks);
  std::uint64_t compressed = 0;
  for (auto& size : sizes) {
    size = source.header_value(encoding.byte_order, width, "compression header");
    if (__builtin_add_overflow(compressed, size, &compressed) || compressed > source.available())
      source.fail(0, "the compressed blocks declared are larger than the rest of the file (truncated?)");
  }
  if (expected / zlib_max_ratio > compressed + 64 * blocks)
    source.fail(0, "{} compressed bytes cannot hold {} bytes of data", compressed, expected);

  // All compressed bytes first (raw files: a view, no copy), then inflate the blocks in parallel.
  std::vector<std::byte> staged;
  const std::byte* input = nullptr;
  if (source.base64()) {
    resize_huge(staged, compressed);
    source.take(staged.data(), compressed, "compressed blocks");
    input = staged.data();
  } else {
    input = source.take_view(compressed, "compressed blocks");
  }
  std::vector<std::uint64_t> starts(blocks);
  for (std::size_t b = 1; b < blocks; ++b) starts[b] = starts[b - 1] + sizes[b - 1];

  std::vector<std::byte> out;
  resize_huge(out, expected);
  const auto count = static_cast<long long>(blocks);
  long long failed = std::numeric_limits<long long>::max();
  int failed_code = Z_OK;
#pragma omp parallel for num_threads(team_size(0)) schedule(dynamic, 1) if (count >= 4)
  for (long long b = 0; b < count; ++b) {
    const std::uint64_t want =
        b + 1 == count ? expected - static_cast<std::uint64_t>(b) * block_size : block_size;
    uLongf got = static_cast<uLongf>(want);
    const int code =
        uncompress(reinterpret_cast<Bytef*>(out.data() + static_cast<std::uint64_t>(b) * block_size), &got,
                   reinterpret_cast<const Bytef*>(input + starts[b]), static_cast<uLong>(sizes[b]));
    if (code != Z_OK || got != want) {
#pragma omp critical(brink_zlib_failure)
      if (b < failed) {
        failed = b;
        failed_code = code == Z_OK ? Z_DATA_ERROR : code;
      }
    }
  }
  if (failed != std::numeric_limits<long long>::max())
    source.fail(0, "zlib block {} of {} does not inflate to its size ({})", failed, blocks,
                failed_code == Z_BUF_ERROR ? "more data than declared, or cut short" : zError(failed_code));
  return out;
}

std::vector<std::byte> read_ascii(const std::filesystem::path& path, const DataArrayPlace& place,
                                  AttributeType type, std::size_t values) {
  const std::string_view text = place.text;
  // Every value takes at least one character and a separator.
  if (values > text.size() / 2 + 1)
    throw_input(path, "{}: {} values expected, but its text has only {} characters", place.where, values,
                text.size());
  std::vector<std::byte> out;
  resize_huge(out, values * scalar_size(type));
  std::size_t pos = 0;
  std::size_t found = 0;
  auto space = [](char c) {
    return c == ' ' || c == '\n' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
  };
  while (true) {
    while (pos < text.size() && space(text[pos])) ++pos;
    if (pos == text.size()) break;
    const std::size_t begin = pos;
    while (pos < text.size() && !space(text[pos])) ++pos;
    const std::string_view token = text.substr(begin, pos - begin);
    if (found == values)
      throw_input(path, "{} (byte {}): more than the {} values expected", place.where,
                  place.text_offset + begin, values);
    const ParseStatus status = parse_scalar(token, type, out.data() + found * scalar_size(type));
    if (status != ParseStatus::ok)
      throw_input(path, "{} (byte {}): value {} '{}': {}", place.where, place.text_offset + begin, found,
                  token.substr(0, 40), describe(status));
    ++found;
  }
  if (found != values) throw_input(path, "{}: {} values, expected {}", place.where, found, values);
  return out;
}

}  // namespace

std::vector<std::byte> read_data_array(const std::filesystem::path& path, const VtkXmlEncoding& encoding,
                                       const DataArrayPlace& place, AttributeType type, std::size_t values) {
  std::size_t expected = 0;
  if (__builtin_mul_overflow(values, scalar_size(type), &expected))
    throw_input(path, "{}: {} values are more than any file holds", place.where, values);
  if (place.format == "ascii") return read_ascii(path, place, type, values);

  std::vector<std::byte> out;
  if (place.format == "binary") {
    ByteSource source(path, place, place.text, place.text_offset, true);
    out = encoding.zlib ? read_compressed(source, encoding, expected)
                        : read_uncompressed(source, encoding, expected);
  } else if (place.format == "appended") {
    if (encoding.appended.data() == nullptr)
      throw_input(path, "{}: format=\"appended\", but the file has no AppendedData section", place.where);
    if (place.offset > encoding.appended.size())
      throw_input(path, "{}: offset {} lies beyond the appended data ({} bytes; truncated?)", place.where,
                  place.offset, encoding.appended.size());
    ByteSource source(path, place, encoding.appended.substr(place.offset),
                      encoding.appended_offset + place.offset, encoding.appended_base64);
    out = encoding.zlib ? read_compressed(source, encoding, expected)
                        : read_uncompressed(source, encoding, expected);
  } else {
    throw_input(path, "{}: unknown format \"{}\" (expected ascii, binary or appended)", place.where,
                place.format);
  }
  to_from_host(out.data(), values, scalar_size(type), encoding.byte_order);
  return out;
}

}  // namespace brink::io
