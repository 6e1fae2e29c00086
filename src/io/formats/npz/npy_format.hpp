// numpy's .npy arrays (format versions 1 to 3): the header's dtype, shape and order, and a view of the
// values; shared by the .npz reader for plain arrays and for the arrays pickled inside PySPH's dumps.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/core/attribute_store.hpp"
#include "io/core/byte_order.hpp"

namespace brink::io {

// A dtype string such as "<f8", "|u1", ">i4" or "b1": a numeric type brink keeps (bool as uint8) and
// its byte order; nullopt for objects, strings, complex, dates and structured types.
struct NumpyType {
  AttributeType type;
  ByteOrder order;
};
std::optional<NumpyType> numpy_type(std::string_view descr);

// An array's values as stored: `data` is exactly product(shape) values of `type`.
struct NumpyArray {
  NumpyType type{AttributeType::float64, ByteOrder::little};
  std::vector<std::size_t> shape;
  bool fortran_order = false;
  std::string_view data;
  std::size_t count() const;  // product of the shape (1 for a 0-d array)
};

// The parsed header of a .npy file: `descr` as written, and where the values start.
struct NpyHeader {
  std::string descr;
  std::vector<std::size_t> shape;
  bool fortran_order = false;
  std::size_t data_offset = 0;
};

// Throws InputError naming `path`, the `entry` (the array's name in the archive) and the byte for a
// bad magic, version, length or dictionary.
NpyHeader parse_npy_header(const std::filesystem::path& path, std::string_view entry, std::string_view bytes);

// The product of `shape`, or nullopt when it overflows.
std::optional<std::size_t> element_count(const std::vector<std::size_t>& shape);

}  // namespace brink::io
