// Positions stored as float32 x y z at the start of fixed-size records: BGEO's points, raw3f's triples.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string_view>

#include "brink/io.hpp"
#include "io/core/byte_order.hpp"

namespace brink::io {

struct FloatRecords {
  const char* first;   // the first record's x
  std::size_t count;   // records
  std::size_t stride;  // bytes from one record to the next (12 or more)
  ByteOrder order;
};

// How a bad value is named: "<prefix>byte <offset>: <noun> <index>: y is nan", the offset counted from
// `first_byte`, the file offset of the first record.
struct RecordNaming {
  std::string_view prefix;
  std::size_t first_byte;
  std::string_view noun;
};

// The positions as brink's coordinates: `dim` 2 or 3 as asked, or 0 for 3-D unless every z is zero
// (a 2-D set written with z = 0; -0 counts as zero). Throws InputError at the first NaN or infinity.
ParticleData positions_from_float_records(const std::filesystem::path& path, const FloatRecords& records,
                                          int dim, const RecordNaming& naming);

}  // namespace brink::io
