// The XML head of a VTK XML particle file (.vtu, .vtp), apart from its values: the serial reader
// reads the values the head points to, and a rank reading its share of a file (vtk_xml_range_reader.cpp)
// points the same head at its own bytes.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "brink/io.hpp"
#include "io/core/attribute_store.hpp"
#include "io/core/xml_events.hpp"
#include "io/formats/vtk_xml/vtk_xml_payload.hpp"

namespace brink::io {

// The FieldData array by which brink marks a .vtu/.vtp of 2-D particles (its value 2): VTK points have
// three coordinates, so without it a 2-D file reads back as 3-D with z = 0 (as a 2-D .ply would
// without its header comment). A file without the array reads as before.
inline constexpr std::string_view kVtkXmlDimension = "brink_dimension";

struct DataArrayTag {
  std::string name;
  std::string type;
  int components = 1;
  std::optional<std::size_t> tuples;  // NumberOfTuples, when given
  DataArrayPlace place;
  std::size_t content_begin = 0;
  std::size_t depth = 0;  // of the DataArray element
  // Child elements (InformationKey, after the values in VTK's files): the text before the first and
  // the text after the last.
  std::optional<std::size_t> first_child;
  std::size_t after_children = 0;
};

struct PieceTag {
  std::size_t points = 0;
  unsigned long line = 0;
  std::optional<DataArrayTag> positions;
  std::vector<DataArrayTag> point_data;
  std::vector<std::pair<std::string, AttributeRole>> roles;  // PointData Scalars="..." Vectors="..."
};

// The XML head of a VTK XML file, read in one expat pass that stops at <AppendedData>: the pieces,
// their arrays and where each array's values are. `bytes` must hold the file up to the appended
// section's '_' at least (the encoding's `appended` then views the rest of `bytes`).
class VtkXmlHead {
 public:
  VtkXmlHead(const std::filesystem::path& path, std::string_view bytes) : path_(path), bytes_(bytes) {}

  // Throws InputError naming the file and line for malformed XML and for a file that is not a VTK XML
  // UnstructuredGrid or PolyData brink can read.
  void parse();

  std::string dataset;
  VtkXmlEncoding encoding;
  std::vector<PieceTag> pieces;
  std::optional<DataArrayTag> time_value;
  std::optional<DataArrayTag> dimension;  // FieldData kVtkXmlDimension: brink's mark of 2-D data

 private:
  XmlNext start(const XmlTag& tag);
  void end(const XmlTag& tag);
  void read_root(const XmlTag& tag);
  DataArrayTag data_array(const XmlTag& tag) const;
  std::size_t count(const XmlTag& tag, std::string_view key, bool required) const;
  std::string parent() const { return stack_.size() >= 2 ? stack_[stack_.size() - 2] : ""; }

  const std::filesystem::path& path_;
  std::string_view bytes_;
  std::vector<std::string> stack_;
  DataArrayTag* open_array_ = nullptr;
};

// The particles `head` describes (its pieces joined in file order), its values read from wherever
// it says they are. first_point: the file index of the first point, for messages (a share of a file
// starts further in); empty_ok: a head of no particles gives an empty set instead of an InputError
// (a .pvtu piece, when another piece has particles). Throws InputError naming the file and the array
// for a value that cannot be read, or a coordinate that is not finite.
ParticleData read_vtk_xml_head(const std::filesystem::path& path, const VtkXmlHead& head,
                               const ReadOptions& options, std::size_t first_point = 0,
                               bool empty_ok = false);

}  // namespace brink::io
