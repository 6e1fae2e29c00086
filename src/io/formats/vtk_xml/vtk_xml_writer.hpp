// The VTK XML writer's pieces, for writers of several files at once (a .pvtu over per-rank .vtu
// pieces needs each piece's array names and types exactly as the piece files have them).
#pragma once

#include <string>
#include <vector>

#include "io/core/attribute_store.hpp"
#include "io/core/write_plan.hpp"

namespace brink::io {

class AtomicFile;

enum class VtkXmlKind { unstructured_grid, poly_data };

// Writes the particles of `plan` as one VTK XML Piece: .vtu (UnstructuredGrid, one VERTEX cell per
// point) or .vtp (PolyData, one vert per point), so ParaView draws them; points Float64 (z = 0 for
// 2-D data); every attribute in its own type and components, each label UInt8; a FieldData
// "TimeValue" when the data has a time. The arrays sit in an appended section, raw (the fastest to
// read) or, with `zlib`, as vtkZLibDataCompressor blocks; header_type UInt64, host byte order.
void write_vtk_xml(AtomicFile& out, const WritePlan& plan, VtkXmlKind kind, bool zlib);

// One PointData array as write_vtk_xml writes it.
struct VtkXmlArray {
  std::string name;  // as written (unique)
  AttributeType type;
  int components;
};
std::vector<VtkXmlArray> vtk_xml_point_arrays(const WritePlan& plan);

// `text` escaped for an XML attribute value.
std::string xml_escape(std::string_view text);

}  // namespace brink::io
