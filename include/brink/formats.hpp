// Every file format brink knows, in one table (implemented in src/io/core/format_table.cpp): by extension,
// what it is read as, what brink writes there (particles, a mesh, curves) and what the file can hold.
// Every extension check, format list in a message or help text, and the docs' format table ask it.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace brink::io {

struct FileFormat {
  std::string_view extension;  // lower case, with its dot; ".bgeo.gz" is one extension
  // The format name each writer or reader takes for it ("" where brink does not do that here):
  std::string_view reads_as;      // read_particles (ReadOptions::format)
  std::string_view particles_as;  // write_particles (WriteOptions::format)
  std::string_view mesh_as;       // write_mesh
  std::string_view curves_as;     // write_curves
  // What a particle file of this kind carries, as brink writes it.
  bool normals = false;        // --normals' nx ny nz beside the flags
  bool in_collection = false;  // an --output-dir run of these also writes a .pvd time series
  bool ranges = false;         // read in per-rank shares under mpirun (binary/raw layouts of it)
  // What a mesh written there (mesh_as set) carries besides its triangles.
  bool mesh_normals = false;     // vertex normals
  bool mesh_attributes = false;  // per-vertex attributes
  std::string_view what;         // for help texts and docs: "PLY, ascii or binary"
  // Set where the extension is a second name for another's output ("txt" for .out, the authors' name
  // for label files): listed once in choices, and not a file of positions (--viewpoints refuses it).
  std::string_view alias_of;
  // Also read gzip-compressed, as NAME.EXT.gz (kGzipSuffix): the formats read from one file's bytes.
  bool gzip = false;
};

// The names the CLI gives files itself: a .pvtu output's pieces, and a .pvd time series.
inline constexpr std::string_view kPieceExtension = ".vtu";
inline constexpr std::string_view kCollectionExtension = ".pvd";

// The suffix of a gzip-compressed input of a format whose row says `gzip` ("frame.vtk.gz").
inline constexpr std::string_view kGzipSuffix = ".gz";

// The table, in the order help texts list it.
std::span<const FileFormat> file_formats();

// A path's extension in lower case, ".bgeo.gz" as one; "" when it has none (".hidden" has none).
std::string lower_extension(const std::filesystem::path& path);

// The row for a path's extension (any case), or nullptr when brink knows none.
const FileFormat* format_of(const std::filesystem::path& path);

// The row a gzip-compressed name stands for: "f.csv.gz" -> the .csv row when that row says `gzip`;
// nullptr for any other name (".bgeo.gz" has a row of its own: format_of gives it).
const FileFormat* gzip_format_of(const std::filesystem::path& path);

// The gzip-compressed names the readers take, in table order (".xyz.gz", ".csv.gz" ...).
std::vector<std::string> gzip_extensions();

// The extensions whose `role` (&FileFormat::reads_as, ::particles_as, ::mesh_as, ::curves_as) is set,
// in table order, joined by `separator`: for messages and help.
std::string extensions_for(std::string_view FileFormat::*role, std::string_view separator = " ");
// The distinct names `role` gives, in table order ("text ply vtk vtkxml ...").
std::vector<std::string> format_names(std::string_view FileFormat::*role);
// The extensions whose `holds` flag (&FileFormat::normals, ::mesh_normals, ::mesh_attributes) is set.
std::vector<std::string> extensions_holding(bool FileFormat::*holds);
// "a, b or c": a list of alternatives for a message.
std::string alternatives(const std::vector<std::string>& items);

// The two container formats the CLI expands itself.
bool is_collection_path(const std::filesystem::path& path);  // .pvd
bool is_pvtu_path(const std::filesystem::path& path);        // .pvtu

}  // namespace brink::io
