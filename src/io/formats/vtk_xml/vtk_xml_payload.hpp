// The bytes of one VTK XML DataArray, however the file stores them: ascii numbers, inline base64
// ("binary"), or in the appended section (raw or base64), each binary form optionally split into
// zlib-compressed blocks (vtkZLibDataCompressor), in either byte order, with UInt32 or UInt64 headers.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "io/core/attribute_store.hpp"
#include "io/core/byte_order.hpp"

namespace brink::io {

// zlib cannot inflate to more than about 1032 times its input; a header claiming more is lying.
inline constexpr std::size_t kZlibMaxRatio = 1032;

struct VtkXmlEncoding {
  ByteOrder byte_order = ByteOrder::little;
  std::size_t header_bytes = 4;  // UInt32 (VTK's default) or UInt64 headers
  bool zlib = false;
  std::string_view appended;  // the appended section after its '_', empty when the file has none
  bool appended_base64 = false;
  std::size_t appended_offset = 0;  // byte offset of `appended` in the file, for messages
  std::size_t file_size = 0;        // the whole file's bytes (0: not known), bounding its arrays together
};

struct DataArrayPlace {
  std::string format;           // "ascii", "binary" or "appended"
  std::size_t offset = 0;       // appended: from the start of the appended section
  std::string_view text;        // ascii / binary: the element's content
  std::size_t text_offset = 0;  // its byte offset in the file
  std::string where;            // "line 12: DataArray 'rho'", for messages
};

// Reads exactly `values` values of `type`, in host byte order. Throws InputError naming `path`, the
// array and the byte offset for a bad number or base64 character, a corrupt zlib block, a size in a
// header that does not match `values`, and data that ends early.
std::vector<std::byte> read_data_array(const std::filesystem::path& path, const VtkXmlEncoding& encoding,
                                       const DataArrayPlace& place, AttributeType type, std::size_t values);

}  // namespace brink::io
