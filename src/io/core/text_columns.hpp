// Which columns of a text particle file hold the coordinates: by the header's names (x, X, Pos.x,
// Points:0 ..., units in brackets allowed), by --columns, or by position in a file without a header.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "brink/io.hpp"

namespace brink::io {

// "Pos.x [m]" -> "Pos.x", "\"Points:0\"" -> "Points:0": the name without quotes, surrounding spaces
// and a trailing unit in [brackets] or (parentheses).
std::string bare_column_name(std::string_view field);

// The axis a header name stands for (0 x, 1 y, 2 z), or -1. Recognised, ignoring case, after
// bare_column_name: x; pos.x pos_x position.x position_x; points:0 points_0 point:0 coordinates:0
// (ParaView's CSV export writes "Points:0"), and the same for y / 1 and z / 2.
int coordinate_axis(std::string_view name);

// True when the header line's names say where x and y are.
bool names_coordinates(const std::vector<std::string>& header);

// True when the --columns items include names (not only column numbers) and every one is in the header.
bool holds_named_columns(const std::vector<std::string>& header, const std::vector<std::string>& columns);

struct ColumnChoice {
  int dim = 0;
  std::vector<std::size_t> coordinate;  // dim column indices (0-based), x first
};

// Chooses the coordinate columns of a file with `columns` columns per line. `header` is empty when the
// file has none (then the first 2 or 3 columns, as before); `header_line` names it in messages.
// Throws InputError naming the file and the line for a header that names no coordinates, a --columns
// item that is no column, and a dimension the columns cannot give.
ColumnChoice choose_columns(const std::filesystem::path& path, const std::vector<std::string>& header,
                            std::size_t header_line, std::size_t data_line, std::size_t columns,
                            const ReadOptions& options);

}  // namespace brink::io
