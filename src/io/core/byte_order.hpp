// Byte-order helpers for the binary formats: PLY may be either endianness, legacy VTK is big-endian.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <utility>

namespace brink::io {

enum class ByteOrder : std::uint8_t { little, big };

constexpr ByteOrder host_byte_order() {
  return std::endian::native == std::endian::little ? ByteOrder::little : ByteOrder::big;
}

// Reverses the bytes of each of `count` consecutive `width`-byte values in place.
inline void reverse_each(std::byte* data, std::size_t count, std::size_t width) {
  switch (width) {
    case 1:
      return;
    case 2:
      for (std::size_t i = 0; i < count; ++i) {
        std::uint16_t v;
        std::memcpy(&v, data + 2 * i, 2);
        v = __builtin_bswap16(v);
        std::memcpy(data + 2 * i, &v, 2);
      }
      return;
    case 4:
      for (std::size_t i = 0; i < count; ++i) {
        std::uint32_t v;
        std::memcpy(&v, data + 4 * i, 4);
        v = __builtin_bswap32(v);
        std::memcpy(data + 4 * i, &v, 4);
      }
      return;
    case 8:
      for (std::size_t i = 0; i < count; ++i) {
        std::uint64_t v;
        std::memcpy(&v, data + 8 * i, 8);
        v = __builtin_bswap64(v);
        std::memcpy(data + 8 * i, &v, 8);
      }
      return;
    default:
      for (std::size_t i = 0; i < count; ++i) {
        std::byte* p = data + width * i;
        for (std::size_t a = 0, b = width - 1; a < b; ++a, --b) std::swap(p[a], p[b]);
      }
  }
}

// Converts `count` values between host order and `order`, in place (the operation is its own inverse).
inline void to_from_host(std::byte* data, std::size_t count, std::size_t width, ByteOrder order) {
  if (order != host_byte_order()) reverse_each(data, count, width);
}

// An unsigned integer of 4 or 8 bytes stored in `order` (VTK XML's UInt32 / UInt64 size headers).
inline std::uint64_t unsigned_word(std::byte word[8], std::size_t width, ByteOrder order) {
  to_from_host(word, 1, width, order);
  if (width == 4) {
    std::uint32_t v;
    std::memcpy(&v, word, 4);
    return v;
  }
  std::uint64_t v;
  std::memcpy(&v, word, 8);
  return v;
}

}  // namespace brink::io
