// Reading a share of a particle file without the rest, for readers that split one frame between them
// (brink's MPI ranks): the vertices [begin, end) of a binary PLY and the points of a raw appended
// .vtu by byte offsets, the particles of a PySPH HDF5 file by hyperslabs, and the pieces of a .pvtu. Each
// share is exactly what read_particles() gives for those particles of the whole file.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "brink/io.hpp"

namespace brink::io {

// The vertex count of a PLY whose vertices can be read by byte range: binary, fixed-size vertex
// records, only fixed-size elements before the vertices. nullopt for any other PLY: it has to be
// read whole. Throws InputError naming the file for a missing or unreadable file, a malformed header,
// no vertices, and a body shorter than the header says.
std::optional<std::size_t> ply_vertex_range_count(const std::filesystem::path& path);

// The vertices [begin, end) of such a PLY (begin < end <= count), as read_particles() reads them
// from the whole file: the same coordinates and attributes, and messages that give a vertex's index
// in the whole file. Reads the header and those vertices' bytes only. options.dim = 2 on a file with
// a z reads the range as the whole-file reader reads it once it has chosen to drop z (z becomes an
// attribute); that choice needs every particle (mpi/two_dimensional.hpp makes it over the ranks).
ParticleData read_ply_vertex_range(const std::filesystem::path& path, std::size_t begin, std::size_t end,
                                   const ReadOptions& options);

// The point count of a .vtu or .vtp whose points can be read by byte range: one Piece, whose
// Points and every PointData array lie in an uncompressed raw <AppendedData> section, each array's
// size header matching NumberOfPoints and its values inside the file. nullopt for any other file,
// a broken one included: read whole, it gets the serial reader's message.
std::optional<std::size_t> vtk_xml_point_range_count(const std::filesystem::path& path,
                                                     const ReadOptions& options);

// The points [begin, end) of such a file (begin < end <= count), as read_particles() reads them from
// the whole file (with options.dim 2 or 0: a VTK file's points are 3-D unless 2 is asked for), with
// messages that give a point's index in the file. Reads the XML head and those points' bytes of
// each array only.
ParticleData read_vtk_xml_point_range(const std::filesystem::path& path, std::size_t begin, std::size_t end,
                                      const ReadOptions& options);

// A PySPH HDF5 file's particle array (ReadOptions::array): its particle count (x's length) and whether
// it has z. Throws InputError as read_particles() does for a file that is not one, a missing array or
// datasets of the wrong shape, and no particles.
struct Hdf5Shape {
  std::size_t count = 0;
  bool has_z = false;
};
Hdf5Shape hdf5_shape(const std::filesystem::path& path, const ReadOptions& options);

// Particles [begin, end) of such a file (begin < end <= count), read as hyperslabs of every dataset:
// the whole-file reader's particles for that range when options.dim is 2 or 3 (with 0 the range's own
// z decides whether it is 2-D, which only every particle's z can decide for the file; the MPI reader
// forces 3 and drops an all-zero z over all ranks), messages naming a particle's index in the file.
ParticleData read_hdf5_range(const std::filesystem::path& path, std::size_t begin, std::size_t end,
                             const ReadOptions& options);

// A .pvtu's pieces, in file order, each resolved against the .pvtu's folder. Throws InputError naming
// the file and line for malformed XML, a VTKFile that is not a PUnstructuredGrid, a Piece without
// Source, and no pieces.
std::vector<std::filesystem::path> pvtu_pieces(const std::filesystem::path& path);

// One piece of a .pvtu as read_particles() reads it in the .pvtu: a .vtu (or .vtp) that may hold no
// particles (another piece must). Throws InputError naming the piece as for a .vtu.
ParticleData read_pvtu_piece(const std::filesystem::path& piece, const ReadOptions& options);

// The pieces of `whole` (for messages) joined in order, in time linear in their total size: each
// piece must have the first one's dimension and attributes (names, types and components, in the same
// order), or InputError naming the piece. The attributes grow in a store the joiner owns: a
// ParticleData's store is shared and const, and appending to it copied it whole for every piece
// (quadratic in the piece count).
class PieceJoiner {
 public:
  explicit PieceJoiner(std::filesystem::path whole) : whole_(std::move(whole)) {}
  void add(ParticleData piece);
  // The joined particles (source: the first piece's, unless the caller sets it); empty when no piece.
  ParticleData finish();

 private:
  std::filesystem::path whole_;
  ParticleData data_;
  std::shared_ptr<AttributeStore> store_;  // null until a piece with attributes comes
  bool first_ = true;
};

// One PointData array of the pieces, as the .pvtu index declares it.
struct PieceArray {
  std::string name;
  std::string type;  // VTK XML's name: Int8 ... Float64
  int components = 1;
};

// The arrays a .vtu written by write_particles() holds for `data` and `labels`, as the .pvtu index
// declares them.
std::vector<PieceArray> piece_arrays(const std::filesystem::path& target, const ParticleData& data,
                                     std::span<const LabelColumn> labels);

// Writes a .pvtu index (atomically) over `pieces` (.vtu files; written relative to the index's folder)
// whose point data are `arrays`. Throws InputError as write_particles does.
void write_pvtu_index(const std::filesystem::path& path, std::span<const std::filesystem::path> pieces,
                      std::span<const PieceArray> arrays);

}  // namespace brink::io
