// Plain-text particle files: one particle per line, values separated by spaces, tabs, commas or
// semicolons, '#' comments, blank lines, and at most one header line of column names.
#include <cmath>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "io/ascii_numbers.hpp"
#include "io/attribute_store.hpp"
#include "io/formats.hpp"
#include "io/huge_pages.hpp"
#include "io/io_error.hpp"

namespace brink::io {

namespace {

// Each column becomes an attribute with its own name and array, a few hundred bytes apiece: one
// 12 MB line of 3M columns took 900 MB. No particle file has this many.
constexpr std::size_t kMaxColumns = 65536;

constexpr bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}
constexpr bool is_delimiter(char c) {
  return c == ',' || c == ';';
}

// Keeps error messages short when a "token" is a whole binary blob.
std::string shown(std::string_view token) {
  return token.size() <= 40 ? std::string(token) : std::string(token.substr(0, 40)) + "...";
}

// Splits one line (comment already cut off) into its fields. Runs of spaces separate fields, and so does
// one comma or semicolon with optional spaces around it; two delimiters in a row mean an empty field.
void split_fields(const std::filesystem::path& path, std::size_t line, const char* p, const char* end,
                  std::vector<std::string_view>& fields) {
  fields.clear();
  bool delimiter_pending = false;
  while (true) {
    while (p < end && is_space(*p)) ++p;
    if (p == end) break;
    if (is_delimiter(*p)) {
      if (fields.empty() || delimiter_pending) throw_input(path, "line {}: empty field", line);
      delimiter_pending = true;
      ++p;
      continue;
    }
    const char* start = p;
    while (p < end && !is_space(*p) && !is_delimiter(*p)) ++p;
    // Checked while splitting: the fields of a 12 MB line of 3M columns alone took 48 MB.
    if (fields.size() == kMaxColumns)
      throw_input(path, "line {}: more than the {} columns a particle file may have", line, kMaxColumns);
    fields.emplace_back(start, static_cast<std::size_t>(p - start));
    delimiter_pending = false;
  }
}

std::string header_name(std::string_view field) {
  if (field.size() >= 2 && field.front() == '"' && field.back() == '"')
    field = field.substr(1, field.size() - 2);
  return std::string(field);
}

int choose_dim(const std::filesystem::path& path, std::size_t line, std::size_t columns, int forced) {
  const int dim = forced != 0 ? forced : (columns >= 3 ? 3 : 2);
  if (columns < static_cast<std::size_t>(dim))
    throw_input(path, "line {}: {} column{}, but a {}-D particle needs {} coordinates", line, columns,
                columns == 1 ? "" : "s", dim, dim);
  return dim;
}

}  // namespace

ParticleData read_text(const std::filesystem::path& path, std::string_view bytes,
                       const ReadOptions& options) {
  const char* p = bytes.data();
  const char* const end = p + bytes.size();
  if (bytes.starts_with("\xEF\xBB\xBF")) p += 3;  // UTF-8 byte-order mark

  std::vector<double> coordinates;
  std::vector<std::vector<double>> extra;  // the attribute columns
  std::vector<std::string_view> fields;
  std::vector<std::string> header;
  std::size_t header_line = 0;
  std::size_t columns = 0;
  std::size_t first_data_line = 0;
  std::size_t dim = 0;

  for (std::size_t line = 1; p < end; ++line) {
    const char* eol = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
    if (eol == nullptr) eol = end;
    const char* hash = static_cast<const char*>(std::memchr(p, '#', static_cast<std::size_t>(eol - p)));
    split_fields(path, line, p, hash != nullptr ? hash : eol, fields);
    const std::size_t line_bytes = static_cast<std::size_t>(eol - p) + 1;
    p = eol + 1;
    if (fields.empty()) continue;

    if (columns == 0) {
      // The first line with fields is either the header (no field is a number) or fixes the column
      // count; a line mixing names and numbers is data with a bad value.
      double probe = 0;
      bool names_only = true;
      for (std::string_view field : fields)
        names_only = names_only && parse_double(field, probe) == ParseStatus::not_a_number;
      if (names_only && header_line == 0) {
        for (std::string_view field : fields) header.push_back(header_name(field));
        header_line = line;
        continue;
      }
      columns = fields.size();
      first_data_line = line;
      if (header_line != 0 && header.size() != columns)
        throw_input(path, "line {}: {} columns, but the header on line {} names {}", line, columns,
                    header_line, header.size());
      dim = static_cast<std::size_t>(choose_dim(path, line, columns, options.dim));
      // Sized from this line's length, so a large file grows its arrays once or not at all.
      const std::size_t rows = bytes.size() / line_bytes + 16;
      reserve_huge(coordinates, rows * dim);
      extra.resize(columns - dim);
      for (std::vector<double>& column : extra) reserve_huge(column, rows);
    } else if (fields.size() != columns) {
      throw_input(path, "line {}: {} columns, expected {} as on line {}", line, fields.size(), columns,
                  first_data_line);
    }

    for (std::size_t c = 0; c < columns; ++c) {
      double value = 0;
      const ParseStatus status = parse_double(fields[c], value);
      if (status != ParseStatus::ok)
        throw_input(path, "line {}, column {}: '{}' is {}", line, c + 1, shown(fields[c]), describe(status));
      if (c < dim) {
        if (!std::isfinite(value))
          throw_input(path, "line {}, column {}: coordinate is {}", line, c + 1, shown(fields[c]));
        coordinates.push_back(value);
      } else {
        extra[c - dim].push_back(value);
      }
    }
  }
  if (columns == 0) throw_input(path, "no particles (no line holds numbers)");

  ParticleData data;
  data.dim = static_cast<int>(dim);
  data.source = path;
  data.coordinates = std::move(coordinates);
  if (extra.empty()) return data;
  auto store = std::make_shared<AttributeStore>();
  for (std::size_t c = 0; c < extra.size(); ++c) {
    Attribute& attribute = store->items.emplace_back();
    const std::size_t column = dim + c;
    attribute.name =
        header_line != 0 && !header[column].empty() ? header[column] : "column_" + std::to_string(column + 1);
    resize_huge(attribute.bytes, extra[c].size() * sizeof(double));
    std::memcpy(attribute.bytes.data(), extra[c].data(), attribute.bytes.size());
    extra[c] = {};  // release as we go
  }
  data.attributes = std::move(store);
  return data;
}

}  // namespace brink::io
