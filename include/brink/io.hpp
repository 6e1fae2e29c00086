// Reading particle files and writing per-particle results (text, PLY, legacy and XML VTK, BGEO; PySPH
// HDF5 and .npz and raw float32 input), and ParaView .pvd collections of frames.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace brink::io {

struct ReadOptions {
  // "" chooses by extension: .xyz .txt .dat .csv -> "text", .ply -> "ply", .vtk -> "vtk",
  // .vtu .vtp -> "vtkxml" (VTK XML UnstructuredGrid / PolyData; "vtu" and "vtp" name it too), .pvtu ->
  // "pvtu" (a parallel index of .vtu pieces, read as the pieces joined in order), .h5 .hdf5 ->
  // "hdf5", .bgeo .bgeo.gz -> "bgeo", .npz -> "npz", .raw3f -> "raw3f". Naming one of these reads the
  // file as that format whatever its extension.
  //  - bgeo: Houdini's classic binary geometry as partio writes it (SPlisHSPlasH, splashsurf), plain or
  //    gzip-compressed (recognised by its first bytes): float32 positions, every point attribute
  //    (float and vector as float32, int as int32, index attributes as their int32 indices without the
  //    string table; string attributes are refused).
  //  - npz: a PySPH dump (pysph.solver.utils.dump to .npz, compressed or not; the particle array
  //    `array`, every per-particle property, the time t) or one array per property (x.npy, y.npy
  //    [, z.npy], ..., t.npy), as numpy.savez writes them.
  //  - raw3f: little-endian float32 x y z triples without a header, splashsurf's binary .xyz (which
  //    brink calls .raw3f, so that .xyz stays text).
  std::string format;
  // 0 takes the dimension from the file; 2 or 3 forces it. From the file means: text, 3 when the lines
  // have 3 or more columns; PLY, 3 when there is a z property (except a 2-D file brink wrote, whose
  // z = 0 it marks in a header comment); VTK XML, 3 (its points are 3D) except a 2-D .vtu/.vtp brink
  // wrote, marked by a FieldData array brink_dimension = 2 (a .pvtu: by its pieces); legacy VTK,
  // always 3; HDF5, npz, BGEO and raw3f, 2 when z is absent or all zero. Forcing 2 keeps a text third column
  // or a PLY z as an attribute, and ignores VTK, HDF5, npz, BGEO and raw3f z.
  int dim = 0;
  // HDF5 and npz PySPH dumps: the particle array to read (/particles/<array>/arrays/{x,y,z,...}).
  std::string array = "fluid";
  // Text only: the coordinate columns, x first, as header names ("Pos.x [m]", or the name without its
  // unit, any case) or column numbers counted from 1; 2 or 3 of them give the dimension. Empty: the
  // header's coordinate names (x/X, Pos.x, Points:0 ...; see docs/text_files.md), or the first 2 or 3
  // columns of a file without a header. Every other column becomes an attribute.
  std::vector<std::string> columns;
  // dim = 2 on a file whose particles are 3-D drops the coordinate that is the same for every particle:
  // z (by the rules above), else x or y (the particles become (y, z) or (x, z): DualSPHysics runs 2-D
  // cases in the x-z plane). When none is constant, read_particles throws (a 2-D run would silently
  // flatten the data), unless drop_z: then z is dropped whatever it holds.
  bool drop_z = false;
  // HDF5 only: where libhdf5 runs. child_process (the default) reads in a process forked for the read,
  // so that a crash inside libhdf5 on a damaged file becomes an InputError naming the file; in_process
  // reads in the caller's own (no fork, but such a file then takes the caller down). Set in the
  // environment, BRINK_IN_PROCESS makes the default in_process (the fuzz harnesses, debugging).
  enum class Isolation { child_process, in_process };
  Isolation hdf5_isolation = Isolation::child_process;
};

// Opaque record of every attribute a file came with (names, original types, components), so a writer
// can reproduce them.
struct AttributeStore;

// The particles of one file: positions plus whatever else the file carried.
struct ParticleData {
  int dim = 3;
  std::vector<double> coordinates;                   // interleaved, dim values per particle
  std::shared_ptr<const AttributeStore> attributes;  // may be null (no attributes)
  std::filesystem::path source;
  // The simulation time of this frame when the file says it: PySPH HDF5's /solver_data attribute t,
  // a PySPH .npz's t, or a VTK FieldData array "TimeValue" (legacy and XML). Writers of .vtu/.vtp
  // store it again as TimeValue; .pvd collections list it.
  std::optional<double> time;

  std::size_t size() const { return dim > 0 ? coordinates.size() / static_cast<std::size_t>(dim) : 0; }
};

// Reads a particle file. Throws InputError naming the file and the line / element / section / byte
// offset for a missing, empty, malformed or truncated file, a file with no particles, and NaN or
// infinite coordinates.
// gzip-compressed files are read too, named NAME.EXT.gz for the formats brink/formats.hpp marks `gzip`
// (text, PLY, VTK, VTK XML, raw3f), bounded against bombs (a damaged, truncated or bomb stream is an
// InputError naming the file).
ParticleData read_particles(const std::filesystem::path& path, const ReadOptions& options = {});

// The same from bytes already in memory (standard input): options.format must name the format (text,
// ply, vtk, vtkxml, bgeo, npz, raw3f; not hdf5 or pvtu, which read files); gzip's magic at the start
// of a text-headed format inflates them first. `name` stands for the file in messages.
ParticleData read_particles_from(std::string_view bytes, const std::filesystem::path& name,
                                 const ReadOptions& options);

// The type of an attribute's values, as the file stored them (readers keep it, writers reproduce it).
enum class AttributeType : std::uint8_t {
  int8,
  uint8,
  int16,
  uint16,
  int32,
  uint32,
  int64,
  uint64,
  float32,
  float64
};
// "int8" "uint8" "int16" "uint16" "int32" "uint32" "int64" "uint64" "float32" "float64" (numpy's
// dtype names); "?" for a value outside the enum.
std::string_view attribute_type_name(AttributeType type);
// Bytes per value (1, 2, 4 or 8; 0 for a value outside the enum).
std::size_t attribute_type_size(AttributeType type);
// The type of that name (attribute_type_name()'s, for bindings that hold types by name, as Python's
// dtypes). Throws InputError naming `attribute` for any other name.
AttributeType parse_attribute_type(std::string_view name, std::string_view attribute);

// What a file carried besides positions, in file order.
struct AttributeInfo {
  std::string name;
  AttributeType type = AttributeType::float64;
  int components = 1;  // values per particle
};
std::vector<AttributeInfo> describe_attributes(const ParticleData& data);

// One attribute's values as stored: host byte order, particle-major (the components of particle 0,
// then of particle 1, ...), data.size() * components values of `info.type`. For bindings (Python)
// that hand the values on without converting them.
struct AttributeValues {
  AttributeInfo info;
  std::span<const std::byte> bytes;  // read: valid while data.attributes lives
};
std::vector<AttributeValues> attribute_values(const ParticleData& data);

// Adds attributes to `data`, copying their bytes; one with the name of an attribute already there
// replaces it. Writers then emit them like attributes read from a file. Throws InputError for an
// empty name, a type outside AttributeType, components < 1, or a byte count other than data.size() *
// components * the type's size.
void set_attributes(ParticleData& data, std::span<const AttributeValues> attributes);

// A named 8-bit per-particle column to add on output (for example "boundary").
struct LabelColumn {
  std::string name;
  std::span<const std::uint8_t> values;  // one per particle of the ParticleData
};

struct WriteOptions {
  // "" chooses by extension: .txt .out -> "text", .xyz -> "xyz", .ply -> "ply", .vtk -> "vtk",
  // .bgeo -> "bgeo", .bgeo.gz -> "bgeo.gz", .vtu -> "vtu", .vtp -> "vtp".
  std::string format;
  // vtu / vtp only: zlib-compress the arrays (vtkZLibDataCompressor); smaller, slower to write.
  bool compress = false;
  // Non-empty: one entry per particle; write only the particles whose entry is non-zero.
  std::span<const std::uint8_t> keep;
  // PLY only: also colour each vertex by its first label (red green blue uchar properties: 0 grey,
  // 1 red, 2 blue, larger values orange), the one form of a label that ParaView's and VTK's PLY
  // reader keep (they drop every other vertex property); Open3D shows the colours too. Input
  // attributes named red, green or blue are replaced.
  bool label_colours = false;
};

// Writes particles with every attribute they came with plus the label columns.
//  - text: one line per particle holding the label values only, separated by a space (one column
//    "boundary" gives the authors' .out format of "0"/"1" lines); needs at least one label.
//  - xyz: one line per particle, "x y z" (shortest round-trip decimals; z = 0 for 2-D data, so that
//    Open3D and other x y z readers never take a label for z) then the label values; brink reads it
//    back as particles with the labels as attributes (2-D data with dim = 2, the 0 column then being
//    an attribute too).
//  - ply: binary little endian; x y z as double (z = 0 for 2-D data, marked by the header comment
//    "brink: 2-D data, z = 0", which brink's reader honours), every attribute in its own type (64-bit
//    integers as double; a k-component attribute "a" as properties a_0 ... a_{k-1}, which the reader
//    joins again), each label as a uchar property. ParaView and VTK's vtkPLYReader keep only
//    positions, normals, colours and texture coordinates: use vtk (or label_colours) for them.
//  - bgeo, bgeo.gz: classic BGEO (gzip-compressed for bgeo.gz) as partio writes it: float32 x y z w
//    (z = 0 for 2-D data, w = 1), float attributes as float32 (3-component vectors and normals as
//    vector; values beyond float32's range become infinite), integers as int32 (uint32 and 64-bit
//    integers as float32 when a value exceeds int32), each label as an int attribute. Throws for a
//    coordinate beyond float32's range.
//  - vtk: legacy BINARY UNSTRUCTURED_GRID (which meshio reads as well as VTK and ParaView), POINTS
//    double (z = 0 for 2D), one VERTEX cell per point, POINT_DATA with every attribute (SCALARS,
//    VECTORS/NORMALS/TENSORS as read, else FIELD; 64-bit integers as long / unsigned_long) and each
//    label as SCALARS unsigned_char.
//  - vtu / vtp: VTK XML UnstructuredGrid (one VERTEX cell per point) / PolyData (one vert per point),
//    read by ParaView, VTK and meshio (.vtu): points Float64 (z = 0 for 2D), every attribute in its
//    own type and components and each label as UInt8, in a raw appended section (header_type UInt64,
//    host byte order; zlib blocks with `compress`), and the time as FieldData TimeValue.
// A label replaces an attribute of the same name. The file is written to a temporary name beside the
// target (".NAME.tmp-PID-N"), synced to disk and renamed, so a failure never leaves a partial file;
// temporaries that a killed process left are removed by the next write to the same target. Throws
// InputError naming the file for an unknown format, a missing directory, label / keep sizes that do
// not match the data, and a failed write (disk full, quota, read-only file system).
void write_particles(const std::filesystem::path& path, const ParticleData& data,
                     std::span<const LabelColumn> labels, const WriteOptions& options = {});

// The format write_particles chooses by the extension of `path` (any case; ".bgeo.gz" counts as one)
// when WriteOptions::format is empty, as WriteOptions lists them; "" for an extension it does not write.
// For callers that check their outputs before any work starts.
std::string output_format(const std::filesystem::path& path);
// The extensions output_format knows, in the format table's order (brink/formats.hpp): ".xyz", ".txt" ...
std::vector<std::string> output_extensions();

// One frame of a ParaView collection (.pvd): its time and its data file.
struct CollectionEntry {
  double time = 0.0;
  std::filesystem::path file;
};

// The DataSet entries of a .pvd file, in file order, each file resolved against the .pvd's folder.
// Throws InputError naming the file and line for malformed XML, a VTKFile that is not a Collection,
// a DataSet without file or with a timestep that is not a finite number, and an empty collection.
std::vector<CollectionEntry> read_collection(const std::filesystem::path& path);

// Writes a .pvd listing `entries` (files inside the .pvd's folder are written relative to it, so
// the folder can move), atomically like write_particles. Throws InputError as write_particles does.
void write_collection(const std::filesystem::path& path, std::span<const CollectionEntry> entries);

class AtomicFile;

// Several outputs written all or none: write() writes each completely to its temporary (synced to
// disk); commit() renames them onto their targets only once every one was written. Destroyed without
// commit(), it removes the temporaries and leaves every target as it was.
class OutputSet {
 public:
  OutputSet();
  ~OutputSet();
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  // As write_particles, up to the rename; throws as it does.
  void write(const std::filesystem::path& path, const ParticleData& data, std::span<const LabelColumn> labels,
             const WriteOptions& options = {});
  void commit();

 private:
  std::vector<std::unique_ptr<AtomicFile>> files_;
};

}  // namespace brink::io
