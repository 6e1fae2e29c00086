// Text output: one line per written particle with its label values, the authors' .out format when
// the only label is "boundary".
#include <charconv>
#include <string>

#include "io/core/atomic_file.hpp"
#include "io/core/io_error.hpp"
#include "io/core/write_plan.hpp"
#include "io/formats.hpp"

namespace brink::io {

void write_text(AtomicFile& out, const WritePlan& plan) {
  if (plan.labels.empty())
    throw_input(out.target(), "text output holds label columns only, and none was given");
  std::string chunk;
  chunk.reserve(rows_per_chunk * plan.labels.size() * 4);
  for (std::size_t r = 0; r < plan.rows.size(); ++r) {
    const std::size_t row = plan.rows[r];
    for (std::size_t l = 0; l < plan.labels.size(); ++l) {
      if (l != 0) chunk.push_back(' ');
      const unsigned value = plan.labels[l].values[row];
      if (value >= 100) chunk.push_back(static_cast<char>('0' + value / 100));
      if (value >= 10) chunk.push_back(static_cast<char>('0' + value / 10 % 10));
      chunk.push_back(static_cast<char>('0' + value % 10));
    }
    chunk.push_back('\n');
    if (chunk.size() >= rows_per_chunk * 4) {
      out.append(chunk);
      chunk.clear();
    }
  }
  out.append(chunk);
}

}  // namespace brink::io

namespace brink::io {

// Positions and labels, "x y z label..." per line: a text file brink (and any plotting tool) reads
// back as particles, the labels becoming attributes. Shortest round-trip decimal for the coordinates.
// 2-D data gets z = 0: x y z readers (Open3D's .xyz) would take the first label for z otherwise.
void write_xyz(AtomicFile& out, const WritePlan& plan) {
  const ParticleData& data = *plan.data;
  const std::size_t dim = static_cast<std::size_t>(data.dim);
  std::string chunk;
  chunk.reserve(rows_per_chunk * 80);
  char number[32];
  for (const std::size_t row : plan.rows) {
    for (std::size_t k = 0; k < dim; ++k) {
      if (k != 0) chunk.push_back(' ');
      const auto end = std::to_chars(number, number + sizeof number, data.coordinates[row * dim + k]).ptr;
      chunk.append(number, end);
    }
    if (dim == 2) chunk += " 0";
    for (const auto& label : plan.labels) {
      chunk.push_back(' ');
      chunk += std::to_string(static_cast<unsigned>(label.values[row]));
    }
    chunk.push_back('\n');
    if (chunk.size() >= rows_per_chunk * 64) {
      out.append(chunk);
      chunk.clear();
    }
  }
  out.append(chunk);
}

}  // namespace brink::io
