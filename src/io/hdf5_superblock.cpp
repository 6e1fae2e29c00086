// The superblock layout is from the HDF5 File Format Specification (version 3.0), Sec. II.A and II.B.
#include "io/hdf5_superblock.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <optional>
#include <string>

#include "io/io_error.hpp"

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
    throw_input(path, "HDF5 superblock: the driver information block at byte {} lies past the end of the file "
                      "({} bytes)", at, file.size());
  const auto declared = file.unsigned_at(at + 4, 4);
  if (declared && *declared > file.size() - at - kHeader)
    throw_input(path, "HDF5 superblock: the driver information block at byte {} declares {} bytes, more than "
                      "the {} left in the file (damaged file)", at, *declared, file.size() - at - kHeader);
}

}  // namespace

void check_object_header(const std::filesystem::path& path, std::uint64_t at, std::uint64_t end_of_address,
                         const std::string& where) {
  FileWindow file(path);
  const std::uint64_t end = std::min<std::uint64_t>(end_of_address, file.size());
  std::array<unsigned char, 4> signature{};
  std::uint64_t prefix = 0;
  std::optional<std::uint64_t> declared;
  if (file.read(at, signature.data(), signature.size()) && std::memcmp(signature.data(), "OHDR", 4) == 0) {
    // Version 2: "OHDR", version, flags, [4 times if flags bit 5], [2 attribute limits if bit 4],
    // chunk 0's size in 1 << (flags & 3) bytes, the chunk, a 4-byte checksum (Sec. IV.A.1.b).
    const auto flags = file.unsigned_at(at + 5, 1);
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
    throw_input(path, "{}: the object header at byte {} declares {} bytes, more than the file holds (damaged file)",
                where, at, *declared);
}

void check_hdf5_superblock(const std::filesystem::path& path) {
  FileWindow file(path);
  const std::optional<std::uintmax_t> start = signature_offset(file);
  if (!start) return;
  const auto version = file.unsigned_at(*start + 8, 1);
  if (!version || *version > 1) return;  // versions 2 and 3 lay out neither field this way
  const auto offset_width = file.unsigned_at(*start + 13, 1);
  if (!offset_width || *offset_width > 8) return;
  const unsigned width = static_cast<unsigned>(*offset_width);
  // Version 0 has 24 bytes before the addresses, version 1 two more fields of 2 bytes each.
  const std::uintmax_t addresses = *start + (*version == 0 ? 24 : 28);
  const auto base = file.unsigned_at(addresses, width);
  if (!base) return;
  check_driver_block(path, file, *base, file.unsigned_at(addresses + 3 * width, width), width);
  // The root group's symbol table entry follows the four addresses: link name offset, object header.
  // The root group's object header must lie within the end of file address that libhdf5 holds to.
  const auto eoa = file.unsigned_at(addresses + 2 * width, width);
  const auto root = file.unsigned_at(addresses + 5 * width, width);
  if (eoa && root && *base + *root >= *base)
    check_object_header(path, *base + *root, *base + *eoa < *base ? ~std::uint64_t{0} : *base + *eoa,
                        "HDF5 superblock: the root group");
}

}  // namespace brink::io
