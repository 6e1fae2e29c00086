// The superblock layout is from the HDF5 File Format Specification (version 3.0), Sec. II.A and II.B.
#include "io/formats/hdf5/hdf5_superblock.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "io/core/io_error.hpp"

namespace brink::io {

namespace {

constexpr std::array<unsigned char, 8> kSignature = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};

class FileWindow {
 public:
  explicit FileWindow(const std::filesystem::path& path) : in_(path, std::ios::binary) {
    std::error_code ec;
    size_ = std::filesystem::file_size(path, ec);
    if (ec) size_ = 0;
  }
  std::uintmax_t size() const { return size_; }

  // `count` bytes at `offset`, or nothing when they are not all in the file.
  bool read(std::uintmax_t offset, void* out, std::size_t count) {
    if (offset > size_ || count > size_ - offset) return false;
    in_.seekg(static_cast<std::streamoff>(offset));
    in_.read(static_cast<char*>(out), static_cast<std::streamsize>(count));
    return static_cast<std::size_t>(in_.gcount()) == count;
  }

  // A little-endian unsigned integer of `width` bytes (1..8); nothing past the end or for wider fields.
  std::optional<std::uint64_t> unsigned_at(std::uintmax_t offset, unsigned width) {
    if (width == 0 || width > 8) return std::nullopt;
    std::array<unsigned char, 8> bytes{};
    if (!read(offset, bytes.data(), width)) return std::nullopt;
    std::uint64_t value = 0;
    for (unsigned i = width; i-- > 0;) value = value << 8 | bytes[i];
    return value;
  }

 private:
  std::ifstream in_;
  std::uintmax_t size_ = 0;
};

// The signature sits at byte 0, 512, 1024, 2048, ... (the spec's search rule).
std::optional<std::uintmax_t> signature_offset(FileWindow& file) {
  for (std::uintmax_t offset = 0; offset < file.size(); offset = offset == 0 ? 512 : offset * 2) {
    std::array<unsigned char, 8> bytes{};
    if (file.read(offset, bytes.data(), bytes.size()) && bytes == kSignature) return offset;
  }
  return std::nullopt;
}

std::uint64_t undefined_address(unsigned width) {
  return width == 8 ? ~std::uint64_t{0} : (std::uint64_t{1} << (8 * width)) - 1;
}

void check_driver_block(const std::filesystem::path& path, FileWindow& file, std::uint64_t base,
                        std::optional<std::uint64_t> driver, unsigned width) {
  if (!driver || *driver == undefined_address(width)) return;
  // The block: version (1), reserved (3), information size (4), driver name (8), then the information.
  constexpr std::uint64_t kHeader = 16;
  const std::uint64_t at = base + *driver;
  if (at < base || at > file.size() || file.size() - at < kHeader)
    throw_input(path,
                "HDF5 superblock: the driver information block at byte {} lies past the end of the file "
                "({} bytes)",
                at, file.size());
  const auto declared = file.unsigned_at(at + 4, 4);
  if (declared && *declared > file.size() - at - kHeader)
    throw_input(path,
                "HDF5 superblock: the driver information block at byte {} declares {} bytes, more than "
                "the {} left in the file (damaged file)",
                at, *declared, file.size() - at - kHeader);
}

// What the object headers' addresses need from the superblock: the base they count from and the widths
// of offsets and lengths. Nothing when the file has no superblock brink can read.
struct Layout {
  std::uint64_t base = 0;
  unsigned version = 0;
  unsigned offset_width = 8;
  unsigned length_width = 8;
};

std::optional<Layout> superblock_layout(FileWindow& file) {
  const std::optional<std::uintmax_t> start = signature_offset(file);
  if (!start) return std::nullopt;
  const auto version = file.unsigned_at(*start + 8, 1);
  if (!version || *version > 3) return std::nullopt;
  // Versions 0 and 1 give the widths at bytes 13 and 14, versions 2 and 3 at bytes 9 and 10 (Sec. II.A).
  const std::uintmax_t widths = *start + (*version <= 1 ? 13 : 9);
  const auto offset_width = file.unsigned_at(widths, 1), length_width = file.unsigned_at(widths + 1, 1);
  if (!offset_width || !length_width || *offset_width == 0 || *offset_width > 8 || *length_width == 0 ||
      *length_width > 8)
    return std::nullopt;
  // Addresses count from the signature, whatever base address the superblock stores: libhdf5 1.10
  // replaces a stored base that differs (a fuzzed base of 64 hid a damaged heap from these checks).
  return Layout{*start, static_cast<unsigned>(*version), static_cast<unsigned>(*offset_width),
                static_cast<unsigned>(*length_width)};
}

// One run of header messages: bytes [begin, end) of the file.
struct MessageChunk {
  std::uint64_t begin;
  std::uint64_t end;
};

constexpr unsigned kSymbolTableMessage = 0x0011;
constexpr unsigned kContinuationMessage = 0x0010;
constexpr int kMostChunks = 64;  // a damaged header may chain continuations in a loop

// libhdf5 1.10.8 loads a group's local heap (Sec. III.D: "HEAP", version, 3 reserved bytes, the data
// segment's size, the free list's offset, the data segment's address) and copies its data segment without
// checking that it lies in the file; a size of 2^64 - 1 made it memcpy a size of -1 and corrupt the
// C heap (a fuzz find). Throws when the heap at `heap` (relative to the base) declares a data segment that
// does not end before `end`; a block without the signature is left to libhdf5, which refuses it.
void check_local_heap(const std::filesystem::path& path, FileWindow& file, const Layout& layout,
                      std::uint64_t heap, std::uint64_t end, const std::string& where) {
  const std::uint64_t at = layout.base + heap;
  if (at < layout.base) return;
  std::array<unsigned char, 4> signature{};
  if (!file.read(at, signature.data(), signature.size()) || std::memcmp(signature.data(), "HEAP", 4) != 0)
    return;
  const auto size = file.unsigned_at(at + 8, layout.length_width);
  const auto data = file.unsigned_at(at + 8 + 2 * layout.length_width, layout.offset_width);
  if (!size || !data) return;
  const std::uint64_t data_at = layout.base + *data;
  if (data_at < layout.base || data_at > end || *size > end - data_at)
    throw_input(path,
                "{}: the local heap at byte {} declares a data segment of {} bytes at byte {}, past the end "
                "of the file (damaged file)",
                where, at, *size, data_at);
}

// Walks the messages of the object header at `at` (version 1 or 2, `version_two`) and checks the local
// heap of every symbol table message, following continuation messages.
void check_header_messages(const std::filesystem::path& path, FileWindow& file, const Layout& layout,
                           MessageChunk first, bool version_two, bool creation_order, std::uint64_t end,
                           const std::string& where) {
  std::vector<MessageChunk> chunks{first};
  // Version 1: type (2), size (2), flags (1), reserved (3); version 2: type (1), size (2), flags (1),
  // and a creation order (2) when the header tracks it (Sec. IV.A.1).
  const unsigned header = version_two ? (creation_order ? 6u : 4u) : 8u;
  for (std::size_t c = 0; c < chunks.size() && c < kMostChunks; ++c) {
    for (std::uint64_t at = chunks[c].begin; at + header <= chunks[c].end;) {
      const auto type = file.unsigned_at(at, version_two ? 1 : 2);
      const auto size = file.unsigned_at(at + (version_two ? 1 : 2), 2);
      if (!type || !size) return;
      const std::uint64_t body = at + header;
      if (*size > chunks[c].end - body) break;
      if (*type == kSymbolTableMessage) {
        const auto heap = file.unsigned_at(body + layout.offset_width, layout.offset_width);
        if (heap) check_local_heap(path, file, layout, *heap, end, where);
      } else if (*type == kContinuationMessage) {
        const auto offset = file.unsigned_at(body, layout.offset_width);
        const auto length = file.unsigned_at(body + layout.offset_width, layout.length_width);
        if (offset && length) {
          // A version 2 continuation block is "OCHK", the messages, then a 4-byte checksum.
          const std::uint64_t framing = version_two ? 8 : 0;
          const std::uint64_t start = layout.base + *offset;
          // libhdf5 reads the whole block before it checks it against the file's end: a damaged
          // length of 2 GB cost 4.5 GB and 55 s (a fuzz find).
          if (start < layout.base || start > end || *length > end - start)
            throw_input(path,
                        "{}: an object header continuation at byte {} declares {} bytes, past the end of "
                        "the file (damaged file)",
                        where, start, *length);
          if (*length >= framing) chunks.push_back({start + framing / 2, start + *length - framing / 2});
        }
      }
      at = body + *size;
    }
  }
}

}  // namespace

struct Hdf5MetadataCheck::File {
  explicit File(const std::filesystem::path& p) : path(p), window(p), layout(superblock_layout(window)) {}
  std::filesystem::path path;
  FileWindow window;
  std::optional<Layout> layout;  // nothing when the file has no superblock brink can read
};

Hdf5MetadataCheck::Hdf5MetadataCheck(const std::filesystem::path& path)
    : file_(std::make_unique<File>(path)) {}
Hdf5MetadataCheck::~Hdf5MetadataCheck() = default;

void Hdf5MetadataCheck::object_header(std::uint64_t at, std::uint64_t end_of_address,
                                      const std::string& where) {
  const std::filesystem::path& path = file_->path;
  FileWindow& file = file_->window;
  const std::uint64_t end = std::min<std::uint64_t>(end_of_address, file.size());
  std::array<unsigned char, 4> signature{};
  std::uint64_t prefix = 0;
  std::optional<std::uint64_t> declared;
  const bool version_two =
      file.read(at, signature.data(), signature.size()) && std::memcmp(signature.data(), "OHDR", 4) == 0;
  const auto flags = version_two ? file.unsigned_at(at + 5, 1) : std::nullopt;
  if (version_two) {
    // Version 2: "OHDR", version, flags, [4 times if flags bit 5], [2 attribute limits if bit 4],
    // chunk 0's size in 1 << (flags & 3) bytes, the chunk, a 4-byte checksum (Sec. IV.A.1.b).
    if (!flags) return;
    const unsigned width = 1u << (*flags & 3);
    prefix = 6 + ((*flags & 0x20) ? 16 : 0) + ((*flags & 0x10) ? 4 : 0);
    declared = file.unsigned_at(at + prefix, width);
    prefix += width + 4;
  } else if (file.unsigned_at(at, 1) == std::optional<std::uint64_t>{1}) {
    // Version 1: version, reserved, message count (2), reference count (4), header size (4),
    // padding (4), then that many bytes of messages (Sec. IV.A.1.a).
    prefix = 16;
    declared = file.unsigned_at(at + 8, 4);
  }
  if (!declared) return;  // not an object header brink knows: libhdf5 judges it
  if (at > end || end - at < prefix || *declared > end - at - prefix)
    throw_input(path,
                "{}: the object header at byte {} declares {} bytes, more than the file holds (damaged file)",
                where, at, *declared);
  if (!file_->layout) return;
  // Version 1's messages start at byte 16; version 2's chunk 0 follows its size field, before the checksum.
  const std::uint64_t begin = version_two ? at + prefix - 4 : at + prefix;
  check_header_messages(path, file, *file_->layout, {begin, begin + *declared}, version_two,
                        version_two && (*flags & 0x04) != 0, end, where);
}

void Hdf5MetadataCheck::superblock() {
  const std::optional<Layout>& layout = file_->layout;
  if (!layout || layout->version > 1) return;  // versions 2 and 3 lay out neither field this way
  FileWindow& file = file_->window;
  const unsigned width = layout->offset_width;
  const std::uint64_t base = layout->base;
  // Version 0 has 24 bytes before the addresses, version 1 two more fields of 2 bytes each.
  const std::uintmax_t addresses = base + (layout->version == 0 ? 24 : 28);
  check_driver_block(file_->path, file, base, file.unsigned_at(addresses + 3 * width, width), width);
  // The root group's symbol table entry follows the four addresses: link name offset, object header.
  // The root group's object header must lie within the end of file address that libhdf5 holds to.
  const auto eoa = file.unsigned_at(addresses + 2 * width, width);
  const auto root = file.unsigned_at(addresses + 5 * width, width);
  if (eoa && root && base + *root >= base)
    object_header(base + *root, base + *eoa < base ? ~std::uint64_t{0} : base + *eoa,
                  "HDF5 superblock: the root group");
}

}  // namespace brink::io
