// Parallel VTK XML unstructured grids (.pvtu): an index of .vtu pieces, as parallel solvers and
// brink's MPI ranks write them. Read serially as the pieces joined in order (a piece may hold no
// particles, as a solver's rank may own none, as long as another piece has some); written as the index
// over pieces that write_particles() wrote.
#include <string>

#include "io/core/atomic_file.hpp"
#include "io/core/attribute_store.hpp"
#include "io/core/file_bytes.hpp"
#include "io/core/index_names.hpp"
#include "io/core/io_error.hpp"
#include "io/core/write_plan.hpp"
#include "io/core/xml_events.hpp"
#include "io/formats.hpp"
#include "io/formats/vtk/vtk_types.hpp"
#include "io/formats/vtk_xml/vtk_xml_writer.hpp"
#include "io/partial_read.hpp"

namespace brink::io {

std::vector<std::filesystem::path> pvtu_pieces(const std::filesystem::path& path) {
  const FileBytes file(path);
  if (file.size() == 0) throw_input(path, "empty file");
  std::vector<std::filesystem::path> pieces;
  std::size_t depth = 0;
  auto start = [&](const XmlTag& tag) {
    ++depth;
    if (depth == 1 && (tag.name != "VTKFile" || tag.attribute("type") != "PUnstructuredGrid"))
      throw_input(path, "line {}: not a .pvtu (expected <VTKFile type=\"PUnstructuredGrid\">)", tag.line);
    if (depth == 3 && tag.name == "Piece") {
      const auto source = tag.attribute("Source");
      if (!source || source->empty()) throw_input(path, "line {}: Piece without a Source", tag.line);
      pieces.push_back(path.parent_path() / std::filesystem::path(std::string(*source)));
    }
    return XmlNext::go_on;
  };
  parse_xml(path, file.view(), start, [&](const XmlTag&) { --depth; });
  if (pieces.empty()) throw_input(path, "the index lists no Piece");
  return pieces;
}

void PieceJoiner::add(ParticleData piece) {
  if (first_) {
    data_ = std::move(piece);
    if (data_.attributes) store_ = std::make_shared<AttributeStore>(*data_.attributes);  // once
    first_ = false;
    return;
  }
  const std::string name = piece.source.string();
  if (piece.dim != data_.dim)
    throw_input(whole_, "piece {}: {}-D particles after {}-D ones", name, piece.dim, data_.dim);
  const std::vector<Attribute> none;
  const auto& have = store_ ? store_->items : none;
  const auto& add = piece.attributes ? piece.attributes->items : none;
  bool same = have.size() == add.size();
  for (std::size_t a = 0; same && a < have.size(); ++a)
    same =
        have[a].name == add[a].name && have[a].type == add[a].type && have[a].components == add[a].components;
  if (!same) throw_input(whole_, "piece {}: its point arrays differ from the first piece's", name);
  data_.coordinates.insert(data_.coordinates.end(), piece.coordinates.begin(), piece.coordinates.end());
  for (std::size_t a = 0; a < add.size(); ++a)
    store_->items[a].bytes.insert(store_->items[a].bytes.end(), add[a].bytes.begin(), add[a].bytes.end());
}

ParticleData PieceJoiner::finish() {
  if (store_) data_.attributes = std::move(store_);
  first_ = true;
  return std::move(data_);
}

ParticleData read_pvtu_piece(const std::filesystem::path& piece, const ReadOptions& options) {
  const FileBytes file(piece);
  if (file.size() == 0) throw_input(piece, "empty file");
  return read_vtk_xml(piece, file.view(), options, true);
}

ParticleData read_pvtu(const std::filesystem::path& path, const ReadOptions& options) {
  PieceJoiner joiner(path);
  for (const std::filesystem::path& piece_path : pvtu_pieces(path))
    joiner.add(read_pvtu_piece(piece_path, options));
  ParticleData whole = joiner.finish();
  whole.source = path;
  if (whole.size() == 0) throw_input(path, "no particles in any piece");
  return whole;
}

std::vector<PieceArray> piece_arrays(const std::filesystem::path& target, const ParticleData& data,
                                     std::span<const LabelColumn> labels) {
  std::vector<PieceArray> arrays;
  for (const VtkXmlArray& a : vtk_xml_point_arrays(make_write_plan(target, data, labels, {})))
    arrays.push_back({a.name, std::string(vtk_xml_type_name(a.type)), a.components});
  return arrays;
}

void write_pvtu_index(const std::filesystem::path& path, std::span<const std::filesystem::path> pieces,
                      std::span<const PieceArray> arrays) {
  AtomicFile out(path);
  const std::filesystem::path folder = std::filesystem::absolute(path).parent_path().lexically_normal();
  std::string s =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"PUnstructuredGrid\" version=\"1.0\" "
      "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n  <PUnstructuredGrid GhostLevel=\"0\">\n"
      "    <PPointData>\n";
  for (const PieceArray& a : arrays) {
    s += fmt::format("      <PDataArray type=\"{}\" Name=\"{}\"", a.type, xml_escape(a.name));
    if (a.components != 1) s += fmt::format(" NumberOfComponents=\"{}\"", a.components);
    s += "/>\n";
  }
  s += "    </PPointData>\n    <PPoints>\n      <PDataArray type=\"Float64\" NumberOfComponents=\"3\"/>\n"
       "    </PPoints>\n";
  for (const std::filesystem::path& piece : pieces) {
    const std::filesystem::path file = std::filesystem::absolute(piece).lexically_normal();
    const std::filesystem::path relative = file.lexically_relative(folder);
    const bool inside = !relative.empty() && *relative.begin() != "..";
    refuse_unlistable_name(path, inside ? relative : file);
    s += fmt::format("    <Piece Source=\"{}\"/>\n", xml_escape((inside ? relative : file).generic_string()));
  }
  s += "  </PUnstructuredGrid>\n</VTKFile>\n";
  out.append(s);
  out.commit();
}

}  // namespace brink::io
