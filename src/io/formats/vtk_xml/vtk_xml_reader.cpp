// VTK XML particle files: UnstructuredGrid (.vtu) and PolyData (.vtp). Each Piece's Points are the
// positions and its PointData arrays the attributes (pieces are joined in file order); a FieldData
// array "TimeValue" is the frame's time, one "brink_dimension" = 2 marks brink's 2-D data. Cells, verts and
// cell data are not decoded. expat parses the XML up to <AppendedData> (vtk_xml_head.cpp), whose raw bytes
// are then read by offset, so a large appended file costs one pass over its short XML head.
#include <cmath>
#include <string>
#include <vector>

#include "io/core/ascii_numbers.hpp"
#include "io/core/attribute_store.hpp"
#include "io/core/huge_pages.hpp"
#include "io/core/io_error.hpp"
#include "io/formats.hpp"
#include "io/formats/vtk/vtk_types.hpp"
#include "io/formats/vtk_xml/vtk_xml_head.hpp"
#include "io/formats/vtk_xml/vtk_xml_payload.hpp"

namespace brink::io {

namespace {

class XmlReader {
 public:
  XmlReader(const std::filesystem::path& path, const VtkXmlHead& head, const ReadOptions& options,
            std::size_t first_point)
      : path_(path), head_(head), options_(options), first_point_(first_point) {}

  ParticleData run(bool empty_ok);

 private:
  AttributeType type_of(const DataArrayTag& array) const;
  std::size_t file_dimension() const;
  void read_positions(const PieceTag& piece, std::vector<double>& coordinates) const;
  std::vector<std::byte> read_values(const PieceTag& piece, const DataArrayTag& array,
                                     AttributeType type) const;
  void read_point_data(const PieceTag& piece, bool first, std::vector<Attribute>& out) const;
  void check_declared_total() const;

  const std::filesystem::path& path_;
  const VtkXmlHead& head_;
  const ReadOptions& options_;
  std::size_t first_point_;
  std::size_t dim_ = 3;     // of the particles read
  bool marked_2d_ = false;  // by brink's FieldData mark: z must be 0
};

AttributeType XmlReader::type_of(const DataArrayTag& array) const {
  const auto type = vtk_xml_type_from_name(array.type);
  if (!type) throw_input(path_, "{}: unsupported type \"{}\"", array.place.where, array.type);
  return *type;
}

// 2 for a file brink marked as 2-D (FieldData kVtkXmlDimension = 2), else 3 (VTK points are 3-D).
std::size_t XmlReader::file_dimension() const {
  if (!head_.dimension) return 3;
  const DataArrayTag& mark = *head_.dimension;
  const AttributeType type = type_of(mark);
  const std::vector<std::byte> value = read_data_array(path_, head_.encoding, mark.place, type, 1);
  const double d = scalar_to_double(type, value.data());
  if (d != 2.0 && d != 3.0)
    throw_input(path_, "{}: the dimension is {} (expected 2 or 3)", mark.place.where, d);
  return static_cast<std::size_t>(d);
}

void XmlReader::read_positions(const PieceTag& piece, std::vector<double>& coordinates) const {
  if (!piece.positions) throw_input(path_, "line {}: Piece without Points", piece.line);
  const DataArrayTag& points = *piece.positions;
  if (points.components != 3)
    throw_input(path_, "{}: Points with {} components (VTK points have 3)", points.place.where,
                points.components);
  const AttributeType type = type_of(points);
  const std::vector<std::byte> raw =
      read_data_array(path_, head_.encoding, points.place, type, piece.points * 3);
  const std::size_t dim = dim_;
  const std::size_t width = scalar_size(type);
  const std::size_t first = coordinates.size() / dim;
  resize_huge(coordinates, (first + piece.points) * dim);
  for (std::size_t i = 0; i < piece.points; ++i) {
    for (std::size_t a = 0; a < dim; ++a) {
      const double value = scalar_to_double(type, raw.data() + (3 * i + a) * width);
      if (!std::isfinite(value))
        throw_input(path_, "{}: point {}: {} is {}", points.place.where, first_point_ + i, "xyz"[a], value);
      coordinates[(first + i) * dim + a] = value;
    }
    if (marked_2d_) {
      const double z = scalar_to_double(type, raw.data() + (3 * i + 2) * width);
      if (z != 0.0)
        throw_input(path_, "{}: point {}: z is {} in a file marked 2-D (FieldData {} = 2)",
                    points.place.where, first_point_ + i, z, kVtkXmlDimension);
    }
  }
}

std::vector<std::byte> XmlReader::read_values(const PieceTag& piece, const DataArrayTag& array,
                                              AttributeType type) const {
  std::size_t values = 0;
  if (__builtin_mul_overflow(piece.points, static_cast<std::size_t>(array.components), &values))
    throw_input(path_, "{}: {} x {} values are more than any file holds", array.place.where, piece.points,
                array.components);
  return read_data_array(path_, head_.encoding, array.place, type, values);
}

// The first Piece says which arrays there are; every later one must have them too, same type and size.
void XmlReader::read_point_data(const PieceTag& piece, bool first, std::vector<Attribute>& out) const {
  if (first) {
    for (const DataArrayTag& array : piece.point_data) {
      if (array.type == "String") continue;  // text per point: not an attribute brink can carry
      Attribute& attribute = out.emplace_back();
      attribute.name = array.name;
      attribute.type = type_of(array);
      attribute.components = array.components;
      attribute.role = default_role(array.components);
      for (const auto& [name, role] : piece.roles)
        if (name == array.name) attribute.role = role;
      attribute.bytes = read_values(piece, array, attribute.type);
    }
    return;
  }
  for (Attribute& attribute : out) {
    const DataArrayTag* match = nullptr;
    for (const DataArrayTag& array : piece.point_data)
      if (array.name == attribute.name) match = &array;
    if (!match || match->type != vtk_xml_type_name(attribute.type) ||
        match->components != attribute.components)
      throw_input(path_, "line {}: this Piece lacks the point array '{}' of the first Piece ({} x {})",
                  piece.line, attribute.name, attribute.components, vtk_xml_type_name(attribute.type));
    const std::vector<std::byte> bytes = read_values(piece, *match, attribute.type);
    attribute.bytes.insert(attribute.bytes.end(), bytes.begin(), bytes.end());
  }
}

// Each compressed array is checked against its own blocks, but arrays may point at one block: 400
// arrays at offset 0 of one block of a 60 KB file declared 9.6 GB. Together the binary arrays cannot
// declare more than zlib can inflate from the whole file.
void XmlReader::check_declared_total() const {
  const VtkXmlEncoding& encoding = head_.encoding;
  if (!encoding.zlib || encoding.file_size == 0) return;
  double total = 0.0;
  std::size_t arrays = 0;
  const auto add = [&](const DataArrayTag& array, std::size_t tuples, int components) {
    const auto type = vtk_xml_type_from_name(array.type);
    if (!type || array.place.format == "ascii") return;
    total += static_cast<double>(tuples) * components * static_cast<double>(scalar_size(*type));
    ++arrays;
  };
  for (const PieceTag& piece : head_.pieces) {
    if (piece.positions) add(*piece.positions, piece.points, 3);
    for (const DataArrayTag& array : piece.point_data) add(array, piece.points, array.components);
  }
  if (head_.time_value) add(*head_.time_value, 1, 1);
  const double most =
      static_cast<double>(kZlibMaxRatio) * (static_cast<double>(encoding.file_size) + 64.0 * arrays);
  if (total > most)
    throw_input(path_,
                "its {} compressed arrays declare {:.0f} bytes in all, more than zlib can inflate from the "
                "file's {} bytes (about {}:1); arrays sharing compressed blocks?",
                arrays, total, encoding.file_size, kZlibMaxRatio);
}

ParticleData XmlReader::run(bool empty_ok) {
  if (head_.pieces.empty()) throw_input(path_, "no Piece element");
  check_declared_total();
  ParticleData data;
  // Forced by options, else the file's mark; a 2-D file read as 3-D keeps its z = 0.
  dim_ = options_.dim == 2 ? 2 : options_.dim == 3 ? 3 : file_dimension();
  marked_2d_ = options_.dim == 0 && dim_ == 2;
  data.dim = static_cast<int>(dim_);
  data.source = path_;
  std::vector<Attribute> attributes;
  for (std::size_t p = 0; p < head_.pieces.size(); ++p) {
    read_positions(head_.pieces[p], data.coordinates);
    read_point_data(head_.pieces[p], p == 0, attributes);
  }
  if (data.coordinates.empty() && !empty_ok) throw_input(path_, "no particles (NumberOfPoints 0)");
  if (!attributes.empty()) {
    auto store = std::make_shared<AttributeStore>();
    store->items = std::move(attributes);
    data.attributes = std::move(store);
  }
  if (head_.time_value) {
    const DataArrayTag& time = *head_.time_value;
    const AttributeType type = type_of(time);
    const std::vector<std::byte> value = read_data_array(path_, head_.encoding, time.place, type, 1);
    data.time = scalar_to_double(type, value.data());
  }
  return data;
}

}  // namespace

ParticleData read_vtk_xml_head(const std::filesystem::path& path, const VtkXmlHead& head,
                               const ReadOptions& options, std::size_t first_point, bool empty_ok) {
  return XmlReader(path, head, options, first_point).run(empty_ok);
}

ParticleData read_vtk_xml(const std::filesystem::path& path, std::string_view bytes,
                          const ReadOptions& options, bool empty_ok) {
  VtkXmlHead head(path, bytes);
  head.parse();
  head.encoding.file_size = bytes.size();
  return read_vtk_xml_head(path, head, options, 0, empty_ok);
}

}  // namespace brink::io
