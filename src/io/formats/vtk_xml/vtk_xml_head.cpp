#include "io/formats/vtk_xml/vtk_xml_head.hpp"

#include <cctype>
#include <charconv>
#include <tuple>

#include "io/core/io_error.hpp"

namespace brink::io {

std::size_t VtkXmlHead::count(const XmlTag& tag, std::string_view key, bool required) const {
  const auto text = tag.attribute(key);
  if (!text) {
    if (required) throw_input(path_, "line {}: <{}> has no {}", tag.line, tag.name, key);
    return 0;
  }
  std::size_t value = 0;
  const auto [end, ec] = std::from_chars(text->data(), text->data() + text->size(), value);
  if (ec != std::errc() || end != text->data() + text->size())
    throw_input(path_, "line {}: <{}> {}=\"{}\" is not a count", tag.line, tag.name, key, *text);
  return value;
}

void VtkXmlHead::read_root(const XmlTag& tag) {
  if (tag.name != "VTKFile")
    throw_input(path_, "line {}: <{}> where <VTKFile> was expected", tag.line, tag.name);
  dataset = std::string(tag.attribute("type").value_or(""));
  if (dataset == "Collection")
    throw_input(path_,
                "a .pvd collection, not a data set: read it as a sequence (brink::io::read_collection)");
  if (dataset != "UnstructuredGrid" && dataset != "PolyData")
    throw_input(path_,
                "line {}: VTKFile type \"{}\" is not supported (UnstructuredGrid .vtu or PolyData .vtp)",
                tag.line, dataset);
  const std::string_view order = tag.attribute("byte_order").value_or("LittleEndian");
  if (order != "LittleEndian" && order != "BigEndian")
    throw_input(path_, "line {}: byte_order \"{}\" (expected LittleEndian or BigEndian)", tag.line, order);
  encoding.byte_order = order == "BigEndian" ? ByteOrder::big : ByteOrder::little;
  const std::string_view header = tag.attribute("header_type").value_or("UInt32");
  if (header != "UInt32" && header != "UInt64")
    throw_input(path_, "line {}: header_type \"{}\" (expected UInt32 or UInt64)", tag.line, header);
  encoding.header_bytes = header == "UInt64" ? 8 : 4;
  if (const auto compressor = tag.attribute("compressor")) {
    if (*compressor != "vtkZLibDataCompressor")
      throw_input(path_,
                  "line {}: compressor \"{}\" is not supported (vtkZLibDataCompressor only; write the file "
                  "with zlib or without compression)",
                  tag.line, *compressor);
    encoding.zlib = true;
  }
}

DataArrayTag VtkXmlHead::data_array(const XmlTag& tag) const {
  DataArrayTag a;
  a.name = std::string(tag.attribute("Name").value_or(""));
  a.type = std::string(tag.attribute("type").value_or(""));
  if (a.type.empty()) throw_input(path_, "line {}: DataArray '{}' has no type", tag.line, a.name);
  if (tag.attribute("NumberOfComponents")) {
    const std::size_t c = count(tag, "NumberOfComponents", true);
    if (c < 1 || c > (std::size_t{1} << 20))
      throw_input(path_, "line {}: DataArray '{}': NumberOfComponents {} (expected 1 to 2^20)", tag.line,
                  a.name, c);
    a.components = static_cast<int>(c);
  }
  if (tag.attribute("NumberOfTuples")) a.tuples = count(tag, "NumberOfTuples", true);
  a.place.format = std::string(tag.attribute("format").value_or("ascii"));
  if (a.place.format == "appended") a.place.offset = count(tag, "offset", true);
  a.place.where = fmt::format("line {}: DataArray '{}'", tag.line, a.name);
  a.content_begin = tag.end;
  a.depth = stack_.size();
  return a;
}

XmlNext VtkXmlHead::start(const XmlTag& tag) {
  stack_.emplace_back(tag.name);
  if (open_array_) {
    if (!open_array_->first_child) open_array_->first_child = tag.begin;
    return XmlNext::go_on;
  }
  const std::string up = parent();
  if (stack_.size() == 1) {
    read_root(tag);
  } else if (stack_.size() == 2 && tag.name == "AppendedData") {
    const std::string_view kind = tag.attribute("encoding").value_or("raw");
    if (kind != "raw" && kind != "base64")
      throw_input(path_, "line {}: AppendedData encoding \"{}\" (expected raw or base64)", tag.line, kind);
    encoding.appended_base64 = kind == "base64";
    std::size_t at = tag.end;
    while (at < bytes_.size() && bytes_[at] != '_') {
      if (!std::isspace(static_cast<unsigned char>(bytes_[at])))
        throw_input(path_, "byte {}: the appended data does not start with '_'", at);
      ++at;
    }
    if (at == bytes_.size()) throw_input(path_, "byte {}: the file ends before its appended data", at);
    encoding.appended = bytes_.substr(at + 1);
    encoding.appended_offset = at + 1;
    return XmlNext::stop;  // raw bytes follow: not for an XML parser
  } else if (stack_.size() == 2) {
    if (tag.name != dataset)
      throw_input(path_, "line {}: <{}> inside a VTKFile of type \"{}\"", tag.line, tag.name, dataset);
  } else if (tag.name == "Piece" && stack_.size() == 3) {
    PieceTag& piece = pieces.emplace_back();
    piece.points = count(tag, "NumberOfPoints", true);
    piece.line = tag.line;
  } else if (tag.name == "PointData" && up == "Piece" && stack_.size() == 4) {
    // Depth checks throughout: only the data set's own Pieces (a fuzzed file nested one deeper).
    for (const auto& [key, role] : {std::pair{"Scalars", AttributeRole::scalars},
                                    {"Vectors", AttributeRole::vectors},
                                    {"Normals", AttributeRole::normals},
                                    {"Tensors", AttributeRole::tensors}})
      if (const auto name = tag.attribute(key)) pieces.back().roles.emplace_back(std::string(*name), role);
  } else if (tag.name == "DataArray") {
    const std::string grand = stack_.size() >= 3 ? stack_[stack_.size() - 3] : "";
    if (up == "PointData" && grand == "Piece" && stack_.size() == 5) {
      open_array_ = &pieces.back().point_data.emplace_back(data_array(tag));
    } else if (up == "Points" && grand == "Piece" && stack_.size() == 5) {
      if (pieces.back().positions)
        throw_input(path_, "line {}: a second Points array in this Piece", tag.line);
      pieces.back().positions = data_array(tag);
      open_array_ = &*pieces.back().positions;
    } else if (up == "FieldData" && stack_.size() == 4 && tag.attribute("Name") == "TimeValue") {
      time_value = data_array(tag);
      open_array_ = &*time_value;
    } else if (up == "FieldData" && stack_.size() == 4 && tag.attribute("Name") == kVtkXmlDimension) {
      dimension = data_array(tag);
      open_array_ = &*dimension;
    }
  }
  return XmlNext::go_on;
}

void VtkXmlHead::end(const XmlTag& tag) {
  const std::size_t depth = stack_.size();
  stack_.pop_back();
  if (!open_array_) return;
  DataArrayTag& array = *open_array_;
  if (depth == array.depth + 1) array.after_children = tag.end;
  if (depth != array.depth) return;
  // An empty-element tag ends where it starts; its content is empty.
  auto span = [this](std::size_t begin, std::size_t end) {
    return std::pair{begin, end > begin ? end - begin : 0};
  };
  auto [begin, size] = span(array.content_begin, array.first_child.value_or(tag.begin));
  const std::string_view before = bytes_.substr(begin, size);
  if (array.first_child && before.find_first_not_of(" \t\r\n") == std::string_view::npos)
    std::tie(begin, size) = span(array.after_children, tag.begin);
  array.place.text = bytes_.substr(begin, size);
  array.place.text_offset = begin;
  open_array_ = nullptr;
}

void VtkXmlHead::parse() {
  const auto stopped = parse_xml(
      path_, bytes_, [this](const XmlTag& tag) { return start(tag); },
      [this](const XmlTag& tag) { end(tag); });
  (void)stopped;
  if (dataset.empty()) throw_input(path_, "no VTKFile element");
}

}  // namespace brink::io
