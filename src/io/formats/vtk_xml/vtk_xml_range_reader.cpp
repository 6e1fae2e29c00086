// A share of a .vtu or .vtp read by byte offsets. In an uncompressed raw appended section each array
// is a size header followed by its values, point after point, so the points [begin, end) of every
// array lie at offsets the XML head gives. The share copies those bytes, each after a size header of
// its own, and points a copy of the head at them: the serial reader then reads the share as it reads
// the whole file.
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "io/core/file_range.hpp"
#include "io/core/io_error.hpp"
#include "io/formats/vtk/vtk_types.hpp"
#include "io/formats/vtk_xml/vtk_xml_head.hpp"
#include "io/partial_read.hpp"

namespace brink::io {
namespace {

// A head longer than this is no head of an appended file (whose DataArray tags are a line each).
constexpr std::size_t kMaxHead = std::size_t{16} << 20;

// The file up to and including the '_' that opens its appended data; nullopt when there is none
// within kMaxHead bytes.
std::optional<std::string> bytes_to_appended(const RangeFile& file) {
  std::string bytes;
  for (std::size_t want = std::size_t{64} << 10;; want *= 4) {
    const std::size_t have = bytes.size();
    const std::size_t take = std::min({want, file.size(), kMaxHead}) - have;
    bytes.resize(have + take);
    bytes.resize(have + file.read(have, take, bytes.data() + have));
    const std::size_t tag = bytes.find("<AppendedData");
    const std::size_t close = tag == std::string::npos ? tag : bytes.find('>', tag);
    const std::size_t mark =
        close == std::string::npos ? close : bytes.find_first_not_of(" \t\r\n\f\v", close + 1);
    if (mark != std::string::npos) {
      if (bytes[mark] != '_') return std::nullopt;
      bytes.resize(mark + 1);
      return bytes;
    }
    if (bytes.size() == file.size() || bytes.size() == kMaxHead || take == 0) return std::nullopt;
  }
}

// One array a share reads points of: where its size header is in the file and the bytes per point
// (for the time, of its one value).
struct Column {
  std::size_t file_offset = 0;
  std::size_t point_bytes = 0;
};

// The head of a file whose points can be read by ranges, and the arrays to read.
class RawAppended {
 public:
  RawAppended(const std::filesystem::path& path, const RangeFile& file) : path_(path), file_(file) {}

  // Reads and parses the head; false for any file whose points cannot be read by ranges. Throws
  // InputError for a malformed head (the probe turns that into "read it whole").
  bool open();

  // Points [begin, end), read as the serial reader reads them from the whole file.
  ParticleData read(std::size_t begin, std::size_t end, const ReadOptions& options);

  std::size_t points() const { return head_->pieces.front().points; }

 private:
  std::optional<Column> column(const DataArrayTag& tag, int components, std::size_t points) const;
  std::uint64_t size_header(std::size_t at) const;

  const std::filesystem::path& path_;
  const RangeFile& file_;
  std::string bytes_;
  std::unique_ptr<VtkXmlHead> head_;  // views bytes_
  std::optional<Column> positions_, time_;
  std::vector<std::optional<Column>> point_data_;  // nullopt: an array the reader skips
};

std::uint64_t RawAppended::size_header(std::size_t at) const {
  const VtkXmlEncoding& encoding = head_->encoding;
  std::byte word[8] = {};
  if (file_.read(at, encoding.header_bytes, reinterpret_cast<char*>(word)) != encoding.header_bytes)
    return ~std::uint64_t{0};
  return unsigned_word(word, encoding.header_bytes, encoding.byte_order);
}

// An appended array of `points` x `components` values whose size header says so and whose values
// lie inside the file.
std::optional<Column> RawAppended::column(const DataArrayTag& tag, int components, std::size_t points) const {
  const auto type = vtk_xml_type_from_name(tag.type);
  if (!type || tag.place.format != "appended") return std::nullopt;
  std::size_t point_bytes = 0, bytes = 0, end = 0;
  if (__builtin_mul_overflow(scalar_size(*type), static_cast<std::size_t>(components), &point_bytes) ||
      __builtin_mul_overflow(point_bytes, points, &bytes))
    return std::nullopt;
  const VtkXmlEncoding& encoding = head_->encoding;
  std::size_t at = 0;
  if (__builtin_add_overflow(encoding.appended_offset, tag.place.offset, &at) ||
      __builtin_add_overflow(at, encoding.header_bytes + bytes, &end) || end > file_.size())
    return std::nullopt;
  if (size_header(at) != bytes) return std::nullopt;
  return Column{at, point_bytes};
}

bool RawAppended::open() {
  std::optional<std::string> bytes = bytes_to_appended(file_);
  if (!bytes) return false;
  bytes_ = std::move(*bytes);
  head_ = std::make_unique<VtkXmlHead>(path_, bytes_);
  head_->parse();
  const VtkXmlEncoding& encoding = head_->encoding;
  if (encoding.appended.data() == nullptr || encoding.appended_base64 || encoding.zlib) return false;
  if (head_->pieces.size() != 1) return false;
  PieceTag& piece = head_->pieces.front();
  if (piece.points == 0 || !piece.positions || piece.positions->components != 3) return false;
  positions_ = column(*piece.positions, 3, piece.points);
  if (!positions_) return false;
  for (const DataArrayTag& array : piece.point_data) {
    if (array.type == "String") {  // text per point, which the reader skips
      point_data_.emplace_back();
      continue;
    }
    point_data_.push_back(column(array, array.components, piece.points));
    if (!point_data_.back()) return false;
  }
  // brink writes its 2-D mark as text in the head: one elsewhere is read whole.
  if (head_->dimension && head_->dimension->place.format != "ascii") return false;
  // The time: inline text in the head, or one appended value.
  if (head_->time_value && head_->time_value->place.format == "appended") {
    time_ = column(*head_->time_value, 1, 1);
    if (!time_) return false;
  }
  return true;
}

ParticleData RawAppended::read(std::size_t begin, std::size_t end, const ReadOptions& options) {
  const std::size_t count = end - begin, width = head_->encoding.header_bytes;
  std::size_t total = width + count * positions_->point_bytes;
  for (const auto& c : point_data_)
    if (c) total += width + count * c->point_bytes;
  if (time_) total += width + time_->point_bytes;
  const PageBuffer share(total);
  VtkXmlHead head = *head_;
  std::size_t at = 0;
  // `points` values from `first` on after a size header of their own, in the file's byte order; the
  // tag then points at them.
  const auto copy = [&](const Column& column, std::size_t first, std::size_t points, DataArrayTag& tag) {
    const std::uint64_t size = points * column.point_bytes;
    std::byte word[8] = {};
    if (width == 4) {
      const auto v = static_cast<std::uint32_t>(size);
      std::memcpy(word, &v, 4);
    } else {
      std::memcpy(word, &size, 8);
    }
    to_from_host(word, 1, width, head.encoding.byte_order);
    std::memcpy(share.data() + at, word, width);
    if (file_.read(column.file_offset + width + first * column.point_bytes, size,
                   share.data() + at + width) != size)
      throw_input(path_, "point {}: unexpected end of file (the file shrank while being read)", begin);
    tag.place.offset = at;
    at += width + size;
  };
  PieceTag& piece = head.pieces.front();
  piece.points = count;
  copy(*positions_, begin, count, *piece.positions);
  for (std::size_t a = 0; a < point_data_.size(); ++a)
    if (point_data_[a]) copy(*point_data_[a], begin, count, piece.point_data[a]);
  if (time_) copy(*time_, 0, 1, *head.time_value);
  head.encoding.appended = std::string_view(share.data(), total);
  return read_vtk_xml_head(path_, head, options, begin);
}

}  // namespace

std::optional<std::size_t> vtk_xml_point_range_count(const std::filesystem::path& path,
                                                     const ReadOptions& options) {
  try {
    const RangeFile file(path);
    RawAppended raw(path, file);
    if (!raw.open()) return std::nullopt;
    raw.read(0, 1, options);  // what the serial reader checks of the arrays beyond their sizes
    return raw.points();
  } catch (const InputError&) {
    return std::nullopt;  // read whole, the file gets the serial reader's message
  }
}

ParticleData read_vtk_xml_point_range(const std::filesystem::path& path, std::size_t begin, std::size_t end,
                                      const ReadOptions& options) {
  const RangeFile file(path);
  RawAppended raw(path, file);
  if (!raw.open()) throw_internal(path, "not a VTK XML file that can be read by point ranges");
  if (begin >= end || end > raw.points())
    throw_internal(path, "point range {}..{} outside the file's {} points", begin, end, raw.points());
  return raw.read(begin, end, options);
}

}  // namespace brink::io
