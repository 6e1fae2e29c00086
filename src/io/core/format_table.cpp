#include <algorithm>
#include <cctype>

#include "brink/formats.hpp"

namespace brink::io {

namespace {

// One row per extension. Reading chooses by content where an extension is shared (.vtu/.vtp: VTK XML,
// .bgeo/.bgeo.gz: plain or gzip by the first bytes); writing has one format per extension.
constexpr FileFormat kFormats[] = {
    // extension, reads as, particles as, mesh as, curves as, normals, in a collection, ranges,
    // mesh normals, mesh attributes, what, alias of, also read as EXT.gz
    {".xyz", "text", "xyz", "", "", false, false, false, false, false, "text", "", true},
    {".txt", "text", "text", "", "", false, false, false, false, false, "text", "", true},
    {".dat", "text", "", "", "", false, false, false, false, false, "text", "", true},
    {".csv", "text", "csv", "", "", true, false, false, false, false, "text; written with a header x,y,z,...",
     "", true},
    {".out", "", "text", "", "", false, false, false, false, false, "text, one label per line", "txt"},
    {".ply", "ply", "ply", "ply", "", true, false, true, true, true, "PLY, ascii or binary", "", true},
    {".vtk", "vtk", "vtk", "vtk", "vtk", true, false, false, true, true, "legacy VTK", "", true},
    {".vtu", "vtkxml", "vtu", "", "", true, true, true, false, false, "VTK XML", "", true},
    {".vtp", "vtkxml", "vtp", "vtp", "vtp", true, true, true, true, true, "VTK XML PolyData", "", true},
    {".pvtu", "pvtu", "", "", "", false, false, true, false, false, "an index of .vtu pieces", ""},
    {".pvd", "", "", "", "", false, false, false, false, false,
     "ParaView collection (a time series of frames)", ""},
    {".h5", "hdf5", "", "", "", false, false, true, false, false, "PySPH", ""},
    {".hdf5", "hdf5", "", "", "", false, false, true, false, false, "PySPH", ""},
    {".npz", "npz", "", "", "", false, false, false, false, false, "PySPH, or one array per property", ""},
    {".bgeo", "bgeo", "bgeo", "", "", false, false, false, false, false, "Houdini/partio", ""},
    {".bgeo.gz", "bgeo", "bgeo.gz", "", "", false, false, false, false, false, "Houdini/partio, gzip", ""},
    {".raw3f", "raw3f", "", "", "", false, false, false, false, false,
     "float32 x y z triples, splashsurf's binary .xyz", "", true},
    {".obj", "", "", "obj", "", false, false, false, true, false, "Wavefront OBJ", ""},
    {".stl", "", "", "stl", "", false, false, false, false, false, "binary STL", ""},
    {".svg", "", "", "", "svg", false, false, false, false, false, "SVG drawing", ""},
};

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

}  // namespace

std::span<const FileFormat> file_formats() {
  return kFormats;
}

std::string lower_extension(const std::filesystem::path& path) {
  const std::string name = lower(path.filename().string());
  if (name.ends_with(".bgeo.gz") && name.size() > 8) return ".bgeo.gz";
  const std::size_t dot = name.rfind('.');
  return dot == std::string::npos || dot == 0 ? std::string() : name.substr(dot);
}

const FileFormat* format_of(const std::filesystem::path& path) {
  const std::string ext = lower_extension(path);
  for (const FileFormat& f : kFormats)
    if (f.extension == ext) return &f;
  return nullptr;
}

const FileFormat* gzip_format_of(const std::filesystem::path& path) {
  const std::string name = lower(path.filename().string());
  if (!name.ends_with(kGzipSuffix)) return nullptr;
  const FileFormat* f = format_of(name.substr(0, name.size() - kGzipSuffix.size()));
  return f && f->gzip ? f : nullptr;
}

std::vector<std::string> gzip_extensions() {
  std::vector<std::string> out;
  for (const FileFormat& f : kFormats)
    if (f.gzip) out.push_back(std::string(f.extension) + std::string(kGzipSuffix));
  return out;
}

std::string extensions_for(std::string_view FileFormat::*role, std::string_view separator) {
  std::string out;
  for (const FileFormat& f : kFormats) {
    if ((f.*role).empty()) continue;
    if (!out.empty()) out += separator;
    out += f.extension;
  }
  return out;
}

std::vector<std::string> format_names(std::string_view FileFormat::*role) {
  std::vector<std::string> names;
  for (const FileFormat& f : kFormats)
    if (!(f.*role).empty() && std::find(names.begin(), names.end(), f.*role) == names.end())
      names.emplace_back(f.*role);
  return names;
}

std::vector<std::string> extensions_holding(bool FileFormat::*holds) {
  std::vector<std::string> out;
  for (const FileFormat& f : kFormats)
    if (f.*holds) out.emplace_back(f.extension);
  return out;
}

std::string alternatives(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i)
    out += (i == 0 ? "" : i + 1 == items.size() ? " or " : ", ") + items[i];
  return out;
}

bool is_collection_path(const std::filesystem::path& path) {
  return lower_extension(path) == kCollectionExtension;
}

bool is_pvtu_path(const std::filesystem::path& path) {
  const FileFormat* f = format_of(path);
  return f && f->reads_as == "pvtu";
}

}  // namespace brink::io
