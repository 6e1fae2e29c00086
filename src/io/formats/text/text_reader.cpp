// Plain-text particle files: one particle per line, values separated by spaces, tabs, commas or
// semicolons, '#' comments, blank lines, a preamble, and at most one header line of column names, which
// says where the coordinates are (text_columns.hpp).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "io/core/ascii_numbers.hpp"
#include "io/core/attribute_store.hpp"
#include "io/core/huge_pages.hpp"
#include "io/core/io_error.hpp"
#include "io/core/text_columns.hpp"
#include "io/formats.hpp"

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

// Splits one line (comment already cut off) into its fields. A line holding a comma or a semicolon is
// split at those only (fields trimmed; "Pos.x [m]" stays one field; two delimiters in a row are an
// empty field, one at the end is allowed, as DualSPHysics writes); any other line at runs of spaces.
void split_fields(const std::filesystem::path& path, std::size_t line, const char* p, const char* end,
                  std::vector<std::string_view>& fields) {
  fields.clear();
  const bool delimited = std::find_if(p, end, is_delimiter) != end;
  auto add = [&](const char* start, const char* stop) {
    // Checked while splitting: the fields of a 12 MB line of 3M columns alone took 48 MB.
    if (fields.size() == kMaxColumns)
      throw_input(path, "line {}: more than the {} columns a particle file may have", line, kMaxColumns);
    fields.emplace_back(start, static_cast<std::size_t>(stop - start));
  };
  if (!delimited) {
    while (true) {
      while (p < end && is_space(*p)) ++p;
      if (p == end) return;
      const char* start = p;
      while (p < end && !is_space(*p)) ++p;
      add(start, p);
    }
  }
  while (true) {
    while (p < end && is_space(*p)) ++p;
    const char* start = p;
    while (p < end && !is_delimiter(*p)) ++p;
    const char* stop = p;
    while (stop > start && is_space(stop[-1])) --stop;
    const bool last = p == end;
    if (stop == start) {
      if (last && !fields.empty()) return;  // a trailing delimiter
      throw_input(path, "line {}: empty field", line);
    }
    add(start, stop);
    if (last) return;
    ++p;
  }
}

// The end of the line at p: its '\n', or a lone '\r' (old Mac line endings, which read as one line
// of every particle before, issue 27); a "\r\n" line ends at the '\n', its '\r' is a space.
const char* line_end(const char* p, const char* end) {
  const char* eol = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
  if (eol == nullptr) eol = end;
  const char* cr = static_cast<const char*>(std::memchr(p, '\r', static_cast<std::size_t>(eol - p)));
  return cr != nullptr && cr + 1 != eol ? cr : eol;
}

// Walks the lines of the file: fields of each in `fields`, blank and comment-only lines skipped.
class LineWalker {
 public:
  LineWalker(const std::filesystem::path& path, const char* p, const char* end)
      : path_(path), p_(p), end_(end) {}
  // The next line with fields, or false at the end.
  bool next(std::vector<std::string_view>& fields, std::size_t& line_bytes) {
    while (p_ < end_) {
      ++line_;
      const char* eol = line_end(p_, end_);
      const char* hash = static_cast<const char*>(std::memchr(p_, '#', static_cast<std::size_t>(eol - p_)));
      split_fields(path_, line_, p_, hash != nullptr ? hash : eol, fields);
      line_bytes = static_cast<std::size_t>(eol - p_) + 1;
      p_ = eol < end_ ? eol + 1 : end_;
      if (!fields.empty()) return true;
    }
    return false;
  }
  // After next() threw: steps over the line it could not split.
  void skip_line() {
    const char* eol = line_end(p_, end_);
    p_ = eol < end_ ? eol + 1 : end_;
  }
  std::size_t line() const { return line_; }
  const char* position() const { return p_; }
  void rewind(const char* p, std::size_t line) {
    p_ = p;
    line_ = line;
  }

 private:
  const std::filesystem::path& path_;
  const char* p_;
  const char* end_;
  std::size_t line_ = 0;
};

std::string header_name(std::string_view field) {
  if (field.size() >= 2 && field.front() == '"' && field.back() == '"')
    field = field.substr(1, field.size() - 2);
  return std::string(field);
}

bool all_numbers(const std::vector<std::string_view>& fields) {
  double probe = 0;
  for (std::string_view field : fields)
    if (parse_double(field, probe) != ParseStatus::ok) return false;
  return true;
}

bool names_only(const std::vector<std::string_view>& fields) {
  double probe = 0;
  for (std::string_view field : fields)
    if (parse_double(field, probe) != ParseStatus::not_a_number) return false;
  return true;
}

// The preamble rule: among the first kHeaderSearch lines with fields, the header is the first line of
// names only that names the coordinates (x and y) or holds every --columns name, provided no line
// before it is data as wide as it (then it is a stray line in the data, reported as such); the lines
// before it are a preamble and are skipped (DualSPHysics writes a few). Without such a line, a first
// line of names only is the header (and choose_columns says what it lacks); else there is none.
constexpr std::size_t kHeaderSearch = 64;

struct HeaderPlace {
  std::size_t line = 0;  // 0: none
  std::vector<std::string> names;
  const char* after = nullptr;
};

HeaderPlace find_header(const std::filesystem::path& path, const char* begin, const char* end,
                        const ReadOptions& options) {
  LineWalker walker(path, begin, end);
  std::vector<std::string_view> fields;
  std::vector<std::size_t> data_widths;  // field counts of the all-number lines seen so far
  std::size_t bytes = 0;
  HeaderPlace first;
  for (std::size_t seen = 0; seen < kHeaderSearch; ++seen) {
    try {
      if (!walker.next(fields, bytes)) break;
    } catch (const InputError&) {  // a preamble line such as " ;Part:;1" (an empty first field)
      walker.skip_line();
      continue;
    }
    if (!names_only(fields)) {
      if (all_numbers(fields)) data_widths.push_back(fields.size());
      continue;
    }
    HeaderPlace here;
    here.line = walker.line();
    here.after = walker.position();
    for (std::string_view f : fields) here.names.push_back(header_name(f));
    const bool names_ours = names_coordinates(here.names) ||
                            (!options.columns.empty() && holds_named_columns(here.names, options.columns));
    if (names_ours) {
      if (std::find(data_widths.begin(), data_widths.end(), fields.size()) != data_widths.end()) return {};
      return here;
    }
    if (seen == 0) first = std::move(here);
  }
  return first;
}

}  // namespace

ParticleData read_text(const std::filesystem::path& path, std::string_view bytes,
                       const ReadOptions& options) {
  const char* p = bytes.data();
  const char* const end = p + bytes.size();
  if (bytes.starts_with("\xEF\xBB\xBF")) p += 3;  // UTF-8 byte-order mark

  const HeaderPlace header = find_header(path, p, end, options);
  LineWalker walker(path, p, end);
  if (header.line != 0) walker.rewind(header.after, header.line);

  std::vector<double> coordinates;
  std::vector<std::vector<double>> extra;  // the attribute columns
  std::vector<int> role;                   // per column: the axis, or -1 - the attribute's index
  std::vector<std::string_view> fields;
  std::vector<double> point;
  std::size_t columns = 0;
  std::size_t first_data_line = 0;
  ColumnChoice choice;
  std::size_t line_bytes = 0;

  while (walker.next(fields, line_bytes)) {
    const std::size_t line = walker.line();
    if (columns == 0) {
      columns = fields.size();
      first_data_line = line;
      if (header.line != 0 && header.names.size() != columns)
        throw_input(path, "line {}: {} columns, but the header on line {} names {}", line, columns,
                    header.line, header.names.size());
      choice = choose_columns(path, header.names, header.line, line, columns, options);
      role.assign(columns, 0);
      int attributes = 0;
      for (std::size_t c = 0; c < columns; ++c) {
        const auto axis = std::find(choice.coordinate.begin(), choice.coordinate.end(), c);
        role[c] = axis != choice.coordinate.end() ? static_cast<int>(axis - choice.coordinate.begin())
                                                  : -1 - attributes++;
      }
      // Sized from this line's length, so a large file grows its arrays once or not at all.
      const std::size_t rows = bytes.size() / line_bytes + 16;
      reserve_huge(coordinates, rows * static_cast<std::size_t>(choice.dim));
      extra.resize(static_cast<std::size_t>(attributes));
      for (std::vector<double>& column : extra) reserve_huge(column, rows);
      point.resize(static_cast<std::size_t>(choice.dim));
    } else if (fields.size() != columns) {
      throw_input(path, "line {}: {} columns, expected {} as on line {}", line, fields.size(), columns,
                  first_data_line);
    }

    for (std::size_t c = 0; c < columns; ++c) {
      double value = 0;
      const ParseStatus status = parse_double(fields[c], value);
      if (status != ParseStatus::ok)
        throw_input(path, "line {}, column {}: '{}' is {}", line, c + 1, shown(fields[c]), describe(status));
      if (role[c] >= 0) {
        if (!std::isfinite(value))
          throw_input(path, "line {}, column {}: coordinate is {}", line, c + 1, shown(fields[c]));
        point[static_cast<std::size_t>(role[c])] = value;
      } else {
        extra[static_cast<std::size_t>(-1 - role[c])].push_back(value);
      }
    }
    coordinates.insert(coordinates.end(), point.begin(), point.end());
  }
  if (columns == 0) throw_input(path, "no particles (no line holds numbers)");

  ParticleData data;
  data.dim = choice.dim;
  data.source = path;
  data.coordinates = std::move(coordinates);
  if (extra.empty()) return data;
  auto store = std::make_shared<AttributeStore>();
  for (std::size_t column = 0; column < columns; ++column) {
    if (role[column] >= 0) continue;
    std::vector<double>& values = extra[static_cast<std::size_t>(-1 - role[column])];
    Attribute& attribute = store->items.emplace_back();
    const std::string name = header.line != 0 ? bare_column_name(header.names[column]) : std::string();
    attribute.name = !name.empty() ? name : "column_" + std::to_string(column + 1);
    resize_huge(attribute.bytes, values.size() * sizeof(double));
    std::memcpy(attribute.bytes.data(), values.data(), attribute.bytes.size());
    values = {};  // release as we go
  }
  data.attributes = std::move(store);
  return data;
}

}  // namespace brink::io
