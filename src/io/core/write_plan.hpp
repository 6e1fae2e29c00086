// What a writer emits, worked out once for every format: which particles, which attributes under
// which (unique) names, and the label columns.
#pragma once

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "brink/io.hpp"
#include "io/core/attribute_store.hpp"

namespace brink::io {

struct PlannedAttribute {
  const Attribute* attribute;
  std::string name;  // unique among positions, attributes and labels
};

struct WritePlan {
  const ParticleData* data = nullptr;
  std::vector<std::size_t> rows;  // indices of the particles to write, ascending
  std::vector<PlannedAttribute> attributes;
  std::span<const LabelColumn> labels;
};

// Checks label and keep sizes against the data (InputError naming `target` otherwise). A label
// replaces an attribute of the same name; other clashes get a numeric suffix.
WritePlan make_write_plan(const std::filesystem::path& target, const ParticleData& data,
                          std::span<const LabelColumn> labels, std::span<const std::uint8_t> keep);

}  // namespace brink::io

namespace brink::io {

// Copies the values of `attribute` for `rows`, one after another, to `out` (host byte order).
void gather_rows(const Attribute& attribute, std::span<const std::size_t> rows, std::byte* out);

// Up to this many particles are staged in memory at a time by the binary writers.
inline constexpr std::size_t rows_per_chunk = 16384;
// ... and at most about this many bytes of them: with 10,003 attributes a 16,384-row chunk took
// 640 MB for a 3-particle file.
inline constexpr std::size_t chunk_bytes = std::size_t{1} << 20;

// Rows per chunk for records of `record_bytes`, never more than the `rows` there are, at least 1.
inline std::size_t chunk_rows(std::size_t record_bytes, std::size_t rows) {
  const std::size_t by_bytes = record_bytes == 0 ? rows_per_chunk : chunk_bytes / record_bytes;
  const std::size_t cap = by_bytes < rows_per_chunk ? by_bytes : rows_per_chunk;
  const std::size_t wanted = cap < rows ? cap : rows;
  return wanted > 0 ? wanted : 1;
}

}  // namespace brink::io
