// The row loop of the line-per-particle writers (labels-only text, .xyz, .csv): each written particle
// becomes one line, appended to the file in chunks of about `rows_per_chunk` lines so that memory stays
// bounded; and the two parts of a line they share, the coordinates and the label values.
#pragma once

#include <charconv>
#include <string>

#include "io/core/atomic_file.hpp"
#include "io/core/write_plan.hpp"

namespace brink::io {

// `line(chunk, row)` appends one particle's line without its line break. `chunk` may already hold a
// header, written with the first chunk.
template <typename Line>
void write_lines(AtomicFile& out, const WritePlan& plan, std::size_t bytes_per_line, std::string chunk,
                 Line&& line) {
  chunk.reserve(chunk.size() + rows_per_chunk * bytes_per_line);
  for (const std::size_t row : plan.rows) {
    line(chunk, row);
    chunk.push_back('\n');
    if (chunk.size() >= rows_per_chunk * bytes_per_line) {
      out.append(chunk);
      chunk.clear();
    }
  }
  out.append(chunk);
}

// The particle's coordinates, shortest round-trip decimals, `separator` between them.
inline void append_coordinates(std::string& chunk, const ParticleData& data, std::size_t row,
                               char separator) {
  const auto dim = static_cast<std::size_t>(data.dim);
  char number[32];
  for (std::size_t k = 0; k < dim; ++k) {
    if (k != 0) chunk.push_back(separator);
    chunk.append(number, std::to_chars(number, number + sizeof number, data.coordinates[row * dim + k]).ptr);
  }
}

// The particle's label values (0 to 255), each after a `separator`.
inline void append_labels(std::string& chunk, const WritePlan& plan, std::size_t row, char separator) {
  for (const auto& label : plan.labels) {
    chunk.push_back(separator);
    const unsigned value = label.values[row];
    if (value >= 100) chunk.push_back(static_cast<char>('0' + value / 100));
    if (value >= 10) chunk.push_back(static_cast<char>('0' + value / 10 % 10));
    chunk.push_back(static_cast<char>('0' + value % 10));
  }
}

}  // namespace brink::io
