#include "io/core/text_columns.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>

#include "io/core/io_error.hpp"

namespace brink::io {

namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

// A --columns item that is a column number (1-based), or 0 when it is a name.
std::size_t column_number(std::string_view item) {
  std::size_t n = 0;
  const auto [end, ec] = std::from_chars(item.data(), item.data() + item.size(), n);
  return ec == std::errc() && end == item.data() + item.size() ? n : 0;
}

// The header column a --columns name refers to: the exact name first, then the bare name ignoring case.
std::size_t find_named(const std::vector<std::string>& header, std::string_view name) {
  for (std::size_t c = 0; c < header.size(); ++c)
    if (header[c] == name) return c;
  const std::string wanted = lower(bare_column_name(name));
  for (std::size_t c = 0; c < header.size(); ++c)
    if (lower(bare_column_name(header[c])) == wanted) return c;
  return header.size();
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

ColumnChoice from_columns_option(const std::filesystem::path& path, const std::vector<std::string>& header,
                                 std::size_t header_line, std::size_t columns, const ReadOptions& options) {
  const std::vector<std::string>& items = options.columns;
  if (items.size() != 2 && items.size() != 3)
    throw_input(path, "`columns` names {} column{}; give 2 (x,y) or 3 (x,y,z)", items.size(),
                items.size() == 1 ? "" : "s");
  if (options.dim != 0 && static_cast<std::size_t>(options.dim) != items.size())
    throw_input(path, "`columns` names {} coordinates but `dim` is {}", items.size(), options.dim);
  ColumnChoice choice;
  choice.dim = static_cast<int>(items.size());
  for (const std::string& item : items) {
    std::size_t c = column_number(item);
    if (c != 0) {
      if (c > columns) throw_input(path, "`columns`: column {} asked for, but the lines have {}", c, columns);
      --c;
    } else if (header.empty()) {
      throw_input(path, "`columns`: '{}' is a name, but the file has no header line (give column numbers)",
                  item);
    } else {
      c = find_named(header, item);
      if (c == header.size())
        throw_input(path, "`columns`: no column named '{}' (the header on line {} names {})", item,
                    header_line, joined(header));
    }
    if (std::find(choice.coordinate.begin(), choice.coordinate.end(), c) != choice.coordinate.end())
      throw_input(path, "`columns`: column {} given twice", c + 1);
    choice.coordinate.push_back(c);
  }
  return choice;
}

}  // namespace

std::string bare_column_name(std::string_view field) {
  field = trimmed(field);
  if (field.size() >= 2 && field.front() == '"' && field.back() == '"')
    field = trimmed(field.substr(1, field.size() - 2));
  if (!field.empty() && (field.back() == ']' || field.back() == ')')) {
    const char open = field.back() == ']' ? '[' : '(';
    const auto at = field.rfind(open);
    if (at != std::string_view::npos && at > 0) field = trimmed(field.substr(0, at));
  }
  return std::string(field);
}

int coordinate_axis(std::string_view name) {
  const std::string n = lower(bare_column_name(name));
  static constexpr std::array<const char*, 3> letter = {"x", "y", "z"};
  static constexpr std::array<const char*, 3> digit = {"0", "1", "2"};
  for (int a = 0; a < 3; ++a) {
    const std::string l = letter[static_cast<std::size_t>(a)];
    const std::string d = digit[static_cast<std::size_t>(a)];
    for (const std::string& form : {l, "pos." + l, "pos_" + l, "position." + l, "position_" + l,
                                    "points:" + d, "points_" + d, "point:" + d, "coordinates:" + d})
      if (n == form) return a;
  }
  return -1;
}

bool names_coordinates(const std::vector<std::string>& header) {
  bool x = false, y = false;
  for (const auto& name : header) {
    const int axis = coordinate_axis(name);
    x = x || axis == 0;
    y = y || axis == 1;
  }
  return x && y;
}

bool holds_named_columns(const std::vector<std::string>& header, const std::vector<std::string>& columns) {
  bool any_name = false;
  for (const auto& item : columns) {
    if (column_number(item) != 0) continue;
    any_name = true;
    if (find_named(header, item) == header.size()) return false;
  }
  return any_name;
}

ColumnChoice choose_columns(const std::filesystem::path& path, const std::vector<std::string>& header,
                            std::size_t header_line, std::size_t data_line, std::size_t columns,
                            const ReadOptions& options) {
  if (!options.columns.empty()) return from_columns_option(path, header, header_line, columns, options);
  ColumnChoice choice;
  if (header.empty()) {  // by position: the first 2 or 3 columns
    choice.dim = options.dim != 0 ? options.dim : (columns >= 3 ? 3 : 2);
    if (columns < static_cast<std::size_t>(choice.dim))
      throw_input(path, "line {}: {} column{}, but a {}-D particle needs {} coordinates", data_line, columns,
                  columns == 1 ? "" : "s", choice.dim, choice.dim);
    for (int a = 0; a < choice.dim; ++a) choice.coordinate.push_back(static_cast<std::size_t>(a));
    return choice;
  }
  std::array<std::size_t, 3> at = {columns, columns, columns};
  for (std::size_t c = 0; c < header.size(); ++c) {
    const int axis = coordinate_axis(header[c]);
    if (axis < 0) continue;
    std::size_t& slot = at[static_cast<std::size_t>(axis)];
    if (slot != columns)
      throw_input(path,
                  "line {}: the header names coordinate {} twice ('{}' and '{}'); choose with `columns`",
                  header_line, "xyz"[axis], header[slot], header[c]);
    slot = c;
  }
  if (at[0] == columns || at[1] == columns)
    throw_input(
        path,
        "line {}: the header names no {} column (it names {}); brink knows x, X, Pos.x, Points:0 and the "
        "like, with or without a [unit]: name the coordinate columns with `columns`",
        header_line, at[0] == columns ? "x" : "y", joined(header));
  const bool has_z = at[2] != columns;
  if (options.dim == 3 && !has_z)
    throw_input(path, "line {}: `dim` 3, but the header names no z column", header_line);
  choice.dim = options.dim != 0 ? options.dim : (has_z ? 3 : 2);
  for (int a = 0; a < choice.dim; ++a) choice.coordinate.push_back(at[static_cast<std::size_t>(a)]);
  return choice;
}

}  // namespace brink::io
