// Text output: one line per written particle with its label values, the authors' .out format when
// the only label is "boundary".
#include <string>

#include "io/core/atomic_file.hpp"
#include "io/core/io_error.hpp"
#include "io/core/write_plan.hpp"
#include "io/formats.hpp"
#include "io/formats/text/text_rows.hpp"

namespace brink::io {

void write_text(AtomicFile& out, const WritePlan& plan) {
  if (plan.labels.empty())
    throw_input(out.target(), "text output holds label columns only, and none was given");
  write_lines(out, plan, 4, {}, [&](std::string& line, std::size_t row) {
    const std::size_t start = line.size();
    append_labels(line, plan, row, ' ');
    line.erase(start, 1);  // no separator before the first column
  });
}

// Positions and labels, "x y z label..." per line: a text file brink (and any plotting tool) reads
// back as particles, the labels becoming attributes. Shortest round-trip decimal for the coordinates.
// 2-D data gets z = 0: x y z readers (Open3D's .xyz) would take the first label for z otherwise.
void write_xyz(AtomicFile& out, const WritePlan& plan) {
  write_lines(out, plan, 64, {}, [&](std::string& line, std::size_t row) {
    append_coordinates(line, *plan.data, row, ' ');
    if (plan.data->dim == 2) line += " 0";
    append_labels(line, plan, row, ' ');
  });
}

}  // namespace brink::io
