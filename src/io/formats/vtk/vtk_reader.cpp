// Legacy VTK particle files (DATASET POLYDATA or UNSTRUCTURED_GRID, ASCII or BINARY): POINTS are the
// positions, POINT_DATA arrays the attributes, a data-set FIELD array TimeValue the frame's time;
// cells and CELL_DATA are parsed only to be skipped.
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "io/core/ascii_numbers.hpp"
#include "io/core/attribute_store.hpp"
#include "io/core/huge_pages.hpp"
#include "io/formats.hpp"
#include "io/formats/vtk/vtk_cursor.hpp"

namespace brink::io {

namespace {

std::string lower(std::string_view word) {
  std::string out(word);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// The legacy writer encodes spaces and other awkward characters in names as %XX.
std::string decode_name(std::string_view name) {
  std::string out;
  for (std::size_t i = 0; i < name.size(); ++i) {
    unsigned value = 0;
    if (name[i] == '%' && i + 2 < name.size() &&
        std::from_chars(name.data() + i + 1, name.data() + i + 3, value, 16).ptr == name.data() + i + 3) {
      out.push_back(static_cast<char>(value));
      i += 2;
    } else {
      out.push_back(name[i]);
    }
  }
  return out;
}

enum class Section { geometry, point_data, cell_data };

class VtkReader {
 public:
  VtkReader(const std::filesystem::path& path, std::string_view bytes, const ReadOptions& options)
      : path_(path), cursor_(path, bytes), options_(options) {}

  ParticleData run();

 private:
  void read_header();
  void read_points();
  void skip_cells(std::string_view keyword);
  void read_array(const std::string& keyword);
  void read_field();
  void skip_metadata_if_present();
  void keep_or_skip(std::string name, const VtkType& type, int components, AttributeRole role,
                    std::size_t tuples, std::string_view place);
  std::size_t count(std::size_t index, std::string_view what) const;
  std::size_t product(std::size_t a, std::size_t b) const;
  int components(std::size_t index, std::string_view what) const;
  VtkType type(std::size_t index) const;
  void expect_words(std::size_t at_least, std::string_view form) const;

  const std::filesystem::path& path_;
  VtkCursor cursor_;
  const ReadOptions& options_;
  std::vector<std::string_view> words_;
  Section section_ = Section::geometry;
  bool have_points_ = false;
  std::size_t points_ = 0;
  std::size_t cell_tuples_ = 0;
  std::vector<double> coordinates_;
  std::vector<Attribute> attributes_;
  std::optional<double> time_;
};

void VtkReader::expect_words(std::size_t at_least, std::string_view form) const {
  if (words_.size() < at_least) cursor_.fail(cursor_.line_start(), "expected '{}'", form);
}

std::size_t VtkReader::count(std::size_t index, std::string_view what) const {
  std::size_t value = 0;
  const std::string_view word = words_[index];
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (ec != std::errc() || end != word.data() + word.size())
    cursor_.fail(cursor_.line_start(), "{}: bad {} '{}'", words_[0], what, word);
  return value;
}

// Values per tuple: at least one, and few enough to be an int (no real array has more than a handful).
int VtkReader::components(std::size_t index, std::string_view what) const {
  const std::size_t value = count(index, what);
  if (value < 1 || value > (std::size_t{1} << 20))
    cursor_.fail(cursor_.line_start(), "{}: bad {} {}", words_[0], what, value);
  return static_cast<int>(value);
}

// a * b for value counts, refusing sizes no file can hold rather than wrapping around.
std::size_t VtkReader::product(std::size_t a, std::size_t b) const {
  std::size_t result = 0;
  if (__builtin_mul_overflow(a, b, &result))
    cursor_.fail(cursor_.line_start(), "{}: {} x {} values is more than any file holds", words_[0], a, b);
  return result;
}

VtkType VtkReader::type(std::size_t index) const {
  const auto known = vtk_type_from_name(words_[index]);
  if (!known) cursor_.fail(cursor_.line_start(), "{}: unsupported data type '{}'", words_[0], words_[index]);
  return *known;
}

void VtkReader::read_header() {
  std::string_view line;
  if (!cursor_.raw_line(line) || !lower(line).starts_with("# vtk datafile version"))
    cursor_.fail(0, "not a legacy VTK file (no '# vtk DataFile Version' line)");
  if (!cursor_.raw_line(line)) cursor_.fail(cursor_.offset(), "unexpected end of file in the header");
  if (!cursor_.words(words_) || words_.size() != 1)
    cursor_.fail(cursor_.offset(), "expected ASCII or BINARY");
  const std::string encoding = lower(words_[0]);
  if (encoding != "ascii" && encoding != "binary")
    cursor_.fail(cursor_.line_start(), "expected ASCII or BINARY, found '{}'", words_[0]);
  if (!cursor_.words(words_) || words_.size() != 2 || lower(words_[0]) != "dataset")
    cursor_.fail(cursor_.line_start(), "expected 'DATASET POLYDATA' or 'DATASET UNSTRUCTURED_GRID'");
  const std::string dataset = lower(words_[1]);
  if (dataset != "polydata" && dataset != "unstructured_grid")
    cursor_.fail(cursor_.line_start(), "DATASET {} is not supported (POLYDATA or UNSTRUCTURED_GRID)",
                 words_[1]);
  cursor_.set_binary(encoding == "binary");
}

void VtkReader::read_points() {
  expect_words(3, "POINTS n type");
  if (have_points_) cursor_.fail(cursor_.line_start(), "a second POINTS section");
  points_ = count(1, "point count");
  const VtkType value_type = type(2);
  const std::vector<std::byte> raw = cursor_.read(value_type, product(points_, 3), "POINTS");
  const std::size_t width = scalar_size(value_type.type);
  const std::size_t dim = options_.dim == 2 ? 2 : 3;
  resize_huge(coordinates_, points_ * dim);
  for (std::size_t i = 0; i < points_; ++i) {
    for (std::size_t a = 0; a < dim; ++a) {
      const double value = scalar_to_double(value_type.type, raw.data() + (3 * i + a) * width);
      if (!std::isfinite(value)) throw_input(path_, "POINTS point {}: {} is {}", i, "xyz"[a], value);
      coordinates_[i * dim + a] = value;
    }
  }
  have_points_ = true;
}

void VtkReader::skip_cells(std::string_view keyword) {
  const bool types_only = lower(keyword) == "cell_types";
  expect_words(types_only ? 2 : 3, types_only ? "CELL_TYPES n" : "<cells> n size");
  const std::size_t first = count(1, "count");
  const VtkType int32{AttributeType::int32};
  if (types_only) return cursor_.skip(int32, first, "CELL_TYPES");
  const std::size_t size = count(2, "size");
  const std::string place(keyword);
  // Files of version 5.1 hold two typed arrays instead of one run of ints.
  const std::size_t mark = cursor_.offset();
  if (cursor_.words(words_) && words_.size() == 2 && lower(words_[0]) == "offsets") {
    cursor_.skip(type(1), first, place + " OFFSETS");
    if (!cursor_.words(words_) || words_.size() != 2 || lower(words_[0]) != "connectivity")
      cursor_.fail(cursor_.line_start(), "{}: expected 'CONNECTIVITY type' after OFFSETS", place);
    cursor_.skip(type(1), size, place + " CONNECTIVITY");
    return;
  }
  cursor_.seek(mark);
  cursor_.skip(int32, size, place);
}

void VtkReader::skip_metadata_if_present() {
  const std::size_t mark = cursor_.offset();
  if (!cursor_.words(words_) || words_.empty() || lower(words_[0]) != "metadata") {
    cursor_.seek(mark);
    return;
  }
  // Information keys and component names, up to the next blank line.
  std::string_view line;
  while (cursor_.raw_line(line)) {
    if (line.find_first_not_of(" \t") == std::string_view::npos) return;
  }
}

void VtkReader::keep_or_skip(std::string name, const VtkType& value_type, int components, AttributeRole role,
                             std::size_t tuples, std::string_view place) {
  const std::size_t values = product(tuples, static_cast<std::size_t>(components));
  if (section_ == Section::point_data) {
    Attribute& attribute = attributes_.emplace_back();
    attribute.name = std::move(name);
    attribute.type = value_type.type;
    attribute.components = components;
    attribute.role = role;
    attribute.bytes = cursor_.read(value_type, values, place);
  } else {
    cursor_.skip(value_type, values, place);
  }
  skip_metadata_if_present();
}

void VtkReader::read_array(const std::string& keyword) {
  if (section_ == Section::geometry)
    cursor_.fail(cursor_.line_start(), "{} before POINT_DATA or CELL_DATA", words_[0]);
  const std::size_t tuples = section_ == Section::point_data ? points_ : cell_tuples_;
  if (keyword == "lookup_table") {  // a colour table of its own, not per point
    expect_words(3, "LOOKUP_TABLE name size");
    const std::size_t entries = count(2, "size");
    const VtkType entry = cursor_.binary() ? VtkType{AttributeType::uint8} : VtkType{AttributeType::float32};
    return cursor_.skip(entry, product(entries, 4), "LOOKUP_TABLE");
  }
  expect_words(3, keyword == "scalars" ? "SCALARS name type [components]" : "<ARRAY> name type");
  std::string name = decode_name(words_[1]);
  const std::string place = fmt::format("{} '{}'", words_[0], name);
  if (keyword == "scalars") {
    const VtkType value_type = type(2);
    const int components = words_.size() >= 4 ? this->components(3, "component count") : 1;
    const std::size_t mark = cursor_.offset();
    if (!(cursor_.words(words_) && words_.size() == 2 && lower(words_[0]) == "lookup_table"))
      cursor_.seek(mark);
    return keep_or_skip(std::move(name), value_type, components, default_role(components), tuples, place);
  }
  if (keyword == "color_scalars") {  // unsigned bytes in BINARY files, floats in 0..1 in ASCII ones
    const int components = this->components(2, "component count");
    const VtkType value_type =
        cursor_.binary() ? VtkType{AttributeType::uint8} : VtkType{AttributeType::float32};
    return keep_or_skip(std::move(name), value_type, components, default_role(components), tuples, place);
  }
  if (keyword == "texture_coordinates") {
    expect_words(4, "TEXTURE_COORDINATES name dim type");
    const int components = this->components(2, "dimension");
    return keep_or_skip(std::move(name), type(3), components, default_role(components), tuples, place);
  }
  const VtkType value_type = type(2);
  if (keyword == "vectors")
    return keep_or_skip(std::move(name), value_type, 3, AttributeRole::vectors, tuples, place);
  if (keyword == "normals")
    return keep_or_skip(std::move(name), value_type, 3, AttributeRole::normals, tuples, place);
  if (keyword == "tensors")
    return keep_or_skip(std::move(name), value_type, 9, AttributeRole::tensors, tuples, place);
  keep_or_skip(std::move(name), value_type, 6, AttributeRole::field, tuples, place);  // tensors6
}

void VtkReader::read_field() {
  expect_words(3, "FIELD name arrays");
  const std::string field = decode_name(words_[1]);
  const std::size_t arrays = count(2, "array count");
  for (std::size_t a = 0; a < arrays; ++a) {
    if (!cursor_.words(words_)) throw_input(path_, "FIELD '{}' array {}: unexpected end of file", field, a);
    if (words_.size() == 1 && lower(words_[0]) == "null_array") continue;
    if (words_.size() != 4)
      cursor_.fail(cursor_.line_start(), "FIELD '{}' array {}: expected 'name components tuples type'", field,
                   a);
    std::string name = decode_name(words_[0]);
    const int components = this->components(1, "component count");
    const std::size_t tuples = count(2, "tuple count");
    const VtkType value_type = type(3);
    const std::string place = fmt::format("FIELD '{}' array '{}'", field, name);
    if (section_ == Section::geometry && name == "TimeValue" && tuples >= 1) {  // the frame's time
      const std::vector<std::byte> values = cursor_.read(value_type, product(tuples, components), place);
      time_ = scalar_to_double(value_type.type, values.data());
      skip_metadata_if_present();
      continue;
    }
    if (section_ == Section::point_data && tuples != points_)
      cursor_.fail(cursor_.line_start(), "{} has {} tuples for {} points", place, tuples, points_);
    keep_or_skip(std::move(name), value_type, components, default_role(components), tuples, place);
  }
}

ParticleData VtkReader::run() {
  read_header();
  while (cursor_.words(words_)) {
    if (words_.empty()) continue;
    const std::string keyword = lower(words_[0]);
    if (keyword == "points") {
      read_points();
      skip_metadata_if_present();
    } else if (keyword == "vertices" || keyword == "lines" || keyword == "polygons" ||
               keyword == "triangle_strips" || keyword == "cells" || keyword == "cell_types") {
      skip_cells(words_[0]);
    } else if (keyword == "point_data" || keyword == "cell_data") {
      expect_words(2, "POINT_DATA n");
      const std::size_t n = count(1, "count");
      if (keyword == "point_data") {
        if (!have_points_) cursor_.fail(cursor_.line_start(), "POINT_DATA before POINTS");
        if (n != points_) cursor_.fail(cursor_.line_start(), "POINT_DATA {} for {} points", n, points_);
        section_ = Section::point_data;
      } else {
        cell_tuples_ = n;
        section_ = Section::cell_data;
      }
    } else if (keyword == "field") {
      read_field();
    } else if (keyword == "scalars" || keyword == "vectors" || keyword == "normals" || keyword == "tensors" ||
               keyword == "tensors6" || keyword == "texture_coordinates" || keyword == "color_scalars" ||
               keyword == "lookup_table") {
      read_array(keyword);
    } else if (keyword == "metadata") {
      cursor_.seek(cursor_.line_start());
      skip_metadata_if_present();
    } else {
      cursor_.fail(cursor_.line_start(), "unknown keyword '{}'", words_[0]);
    }
  }
  if (!have_points_) throw_input(path_, "no POINTS section");
  if (points_ == 0) throw_input(path_, "no particles (POINTS 0)");

  ParticleData data;
  data.dim = options_.dim == 2 ? 2 : 3;
  data.coordinates = std::move(coordinates_);
  data.source = path_;
  data.time = time_;
  if (!attributes_.empty()) {
    auto store = std::make_shared<AttributeStore>();
    store->items = std::move(attributes_);
    data.attributes = std::move(store);
  }
  return data;
}

}  // namespace

ParticleData read_vtk(const std::filesystem::path& path, std::string_view bytes, const ReadOptions& options) {
  return VtkReader(path, bytes, options).run();
}

}  // namespace brink::io
