// The catalogue of hostile inputs and flags (issue 15), run through the brink binary. Each row says
// the exit code, the start of the first stderr line, and where it fails, that no output and no
// temporary is left; every row is held to a peak-memory ceiling and must end by exit, never by a
// signal or a hang. New formats add their rows here; an optional part's rows are kept apart, with the
// rows that replace them when the part is left out.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "brink/features.hpp"
#include "catalogue/child.hpp"
#include "catalogue/inputs.hpp"

namespace brink::test {
namespace {

namespace fs = std::filesystem;

struct Row {
  const char* name;
  std::vector<std::string> args;
  int exit_code;
  const char* first_line;  // the first stderr line starts with it ("" when exit 0)
  long ceiling_mib = 96;   // peak RSS
  long file_size_bytes = -1;
};

const std::vector<std::string> d(std::initializer_list<std::string> extra, const char* input = "valid.xyz") {
  std::vector<std::string> a = {"detect", input, "-o", "out.ply", "-q"};
  a.insert(a.end(), extra);
  return a;
}

// clang-format off
const std::vector<Row> kRows = {
  // Text reader.
  {"text empty", d({"--rho", "1"}, "empty.xyz"), 1, "brink: error: empty.xyz: empty file"},
  {"text comments only", d({"--rho", "1"}, "comments.xyz"), 1, "brink: error: comments.xyz: no particles"},
  {"text header only", d({"--rho", "1"}, "header_only.csv"), 1, "brink: error: header_only.csv: no particles"},
  {"text NaN", d({"--rho", "1"}, "nan.xyz"), 1, "brink: error: nan.xyz: line 2, column 1"},
  {"text -inf", d({"--rho", "1"}, "inf.xyz"), 1, "brink: error: inf.xyz: line 2, column 2"},
  {"text 1e309", d({"--rho", "1"}, "e309.xyz"), 1, "brink: error: e309.xyz: line 2, column 1"},
  {"text ragged", d({"--rho", "1"}, "ragged.xyz"), 1, "brink: error: ragged.xyz: line 2: 2 columns"},
  {"text word", d({"--rho", "1"}, "word.xyz"), 1, "brink: error: word.xyz: line 2, column 2"},
  {"text binary blob", d({"--rho", "1"}, "binary.xyz"), 1, "brink: error: binary.xyz: no particles"},
  {"text 70000 columns", d({"--rho", "1"}, "wide.xyz"), 1, "brink: error: wide.xyz: line 1: more than the 65536 columns", 32},
  {"text 70000 names", d({"--rho", "1"}, "wide_header.xyz"), 1, "brink: error: wide_header.xyz: line 1: more than the 65536 columns", 32},
  {"text 5000 columns to ply", d({"--rho", "1"}, "cols5000.xyz"), 0, "", 64},
  // Denormal, tiny, huge and far-apart coordinates against rho.
  {"denormal rho 1e-311", d({"--rho", "1e-311"}, "denormal.xyz"), 1, "brink: error: denormal.xyz: hpr: rho must be between"},
  {"denormal rho 1", d({"--rho", "1"}, "denormal.xyz"), 0, ""},
  {"denormal exact", d({"--rho", "1", "--method", "exact"}, "denormal.xyz"), 1, "brink: error: denormal.xyz: exact: particle"},
  {"tiny hpr", d({"--rho", "1"}, "tiny.xyz"), 0, ""},
  {"tiny rho matched", d({"--rho", "1e-262"}, "tiny.xyz"), 1, "brink: error: tiny.xyz: hpr: rho must be between"},
  {"exact octahedron 1e-262", d({"--rho", "1", "--method", "exact"}, "oct_tiny.xyz"), 1, "brink: error: oct_tiny.xyz: exact: particle 0 lies 1e-262"},
  {"huge spacing rho 1", d({"--rho", "1"}, "huge.xyz"), 1, "brink: error: huge.xyz: rho is too small for the data"},
  {"huge spacing exact", d({"--rho", "1", "--method", "exact"}, "huge.xyz"), 1, "brink: error: huge.xyz: rho is too small for the data"},
  {"extent overflows", d({"--rho", "1e60"}, "span.xyz"), 1, "brink: error: span.xyz: hpr: rho * visibility_radius must be between"},
  {"shifted 1e15", d({"--rho", "1"}, "shifted.xyz"), 0, ""},
  {"muller tiny h", d({"--rho", "1e-70", "--method", "muller"}), 1, "brink: error: valid.xyz: muller: h must be between"},
  {"marrone huge h", d({"--rho", "1e61", "--method", "marrone"}), 1, "brink: error: valid.xyz: marrone: h must be between"},
  // rho, gamma, spherical radius and thread extremes.
  {"rho 0", d({"--rho", "0"}), 1, "brink: error: valid.xyz: hpr: rho must be between"},
  {"rho -1", d({"--rho", "-1"}), 1, "brink: error: valid.xyz: hpr: rho must be between"},
  {"rho nan", d({"--rho", "nan"}), 1, "brink: error: valid.xyz: hpr: rho must be between"},
  {"rho inf", d({"--rho", "inf"}), 1, "brink: error: valid.xyz: hpr: rho must be between"},
  {"rho 1e300", d({"--rho", "1e300"}), 1, "brink: error: valid.xyz: hpr: rho must be between"},
  {"rho text", d({"--rho", "one"}), 1, "brink: error: Could not convert: --rho = one"},
  {"gamma 1e308", d({"--rho", "1", "--gamma", "1e308"}), 1, "brink: error: valid.xyz: hpr: gamma must be <="},
  {"gamma 1", d({"--rho", "1", "--gamma", "1"}), 1, "brink: error: valid.xyz: hpr: gamma must be a finite number > 1"},
  {"gamma nan", d({"--rho", "1", "--gamma", "nan"}), 1, "brink: error: valid.xyz: hpr: gamma must be a finite number > 1"},
  {"gamma 100", d({"--rho", "1", "--gamma", "100"}), 0, ""},
  {"gamma 100 denormal", d({"--rho", "1", "--gamma", "100"}, "denormal.xyz"), 0, ""},
  {"spherical 1e308", d({"--rho", "1", "--flip", "spherical", "--spherical-radius", "1e308"}), 1, "brink: error: valid.xyz: hpr: spherical_radius must be <="},
  {"spherical 1e6 denormal", d({"--rho", "1", "--flip", "spherical", "--spherical-radius", "1e6"}, "denormal.xyz"), 0, ""},
  {"threads 100000", d({"--rho", "1", "--threads", "100000"}), 1, "brink: error: valid.xyz: hpr: threads must be 0 (all cores) to 1024"},
  {"threads 50000", d({"--rho", "1", "--threads", "50000"}), 1, "brink: error: valid.xyz: hpr: threads must be 0 (all cores) to 1024"},
  {"threads -1", d({"--rho", "1", "--threads", "-1"}), 1, "brink: error: valid.xyz: hpr: threads must be 0 (all cores) to 1024"},
  {"threads 2^31", d({"--rho", "1", "--threads", "2147483648"}), 1, "brink: error: Could not convert: --threads = 2147483648"},
  {"threads exact", d({"--rho", "1", "--threads", "5000", "--method", "exact"}), 1, "brink: error: valid.xyz: exact: threads must be"},
  {"threads he", d({"--rho", "1", "--threads", "5000", "--method", "he"}), 1, "brink: error: valid.xyz: he: threads must be"},
  {"threads 1024", d({"--rho", "1", "--threads", "1024"}), 0, "", 256},
  {"param bogus", d({"--rho", "1", "--param", "bogus.x=1"}), 1, "brink: error: --param 'bogus.x=1'"},
  // NaN meant "not given" and -1 wrapped to 2^64 - 1 (issue 27): refused, naming the option and value.
  {"offset nan", {"reconstruct", "valid.xyz", "-o", "out.ply", "--rho", "1", "--offset", "nan"}, 1, "brink: error: --offset: 'nan' is not a finite number"},
  {"curve-kernel nan", {"reconstruct", "valid.xyz", "-o", "out.ply", "--rho", "1", "--curve-kernel", "nan"}, 1, "brink: error: --kernel: 'nan' is not a finite number"},
  {"min-component -1", {"reconstruct", "valid.xyz", "-o", "out.ply", "--rho", "1", "--min-component", "-1"}, 1, "brink: error: --min-component: -1 is outside [0, 4294967295]"},
  {"min-component 2^32", {"reconstruct", "valid.xyz", "-o", "out.ply", "--rho", "1", "--min-component", "4294967296"}, 1, "brink: error: --min-component: 4294967296 is outside [0, 4294967295]"},
  // PLY reader.
  {"ply no end_header", d({"--rho", "1"}, "no_end.ply"), 1, "brink: error: no_end.ply:"},
  {"ply bad magic", d({"--rho", "1"}, "not_ply.ply"), 1, "brink: error: not_ply.ply:"},
  {"ply no vertex", d({"--rho", "1"}, "no_vertex.ply"), 1, "brink: error: no_vertex.ply: header: no 'vertex' element"},
  {"ply truncated", d({"--rho", "1"}, "truncated.ply"), 1, "brink: error: truncated.ply: vertex 1: unexpected end of file"},
  {"ply count 2^64-1", d({"--rho", "1"}, "count_max.ply"), 1, "brink: error: count_max.ply: vertex 1: unexpected end of file"},
  {"ply count 2^64", d({"--rho", "1"}, "count_over.ply"), 1, "brink: error: count_over.ply:"},
  {"ply ascii count 2^64-1", d({"--rho", "1"}, "ascii_count_max.ply"), 1, "brink: error: ascii_count_max.ply: vertex 2: unexpected end of file"},
  {"ply empty element 2^64-1", d({"--rho", "1"}, "empty_element.ply"), 0, ""},
  {"ply list 2^32-1", d({"--rho", "1"}, "list_huge.ply"), 1, "brink: error: list_huge.ply: vertex 0: unexpected end of file"},
  {"ply 2-D, z a list", d({"--rho", "1"}, "list_z_2d.ply"), 1, "brink: error: list_z_2d.ply: header: vertex property 'z' is a list"},
  {"ply NaN", d({"--rho", "1"}, "nan.ply"), 1, "brink: error: nan.ply: vertex 1: x is nan"},
  {"ply denormal", d({"--rho", "1"}, "denormal.ply"), 0, ""},
  {"ply 10003 properties", d({"--rho", "1"}, "wide.ply"), 0, "", 64},
  // Legacy VTK reader.
  {"vtk truncated", d({"--rho", "1"}, "truncated.vtk"), 1, "brink: error: truncated.vtk:"},
  {"vtk count 2^63-1", d({"--rho", "1"}, "count_huge.vtk"), 1, "brink: error: count_huge.vtk:"},
  {"vtk zero points", d({"--rho", "1"}, "zero_points.vtk"), 1, "brink: error: zero_points.vtk:"},
  {"vtk bad type", d({"--rho", "1"}, "bad_type.vtk"), 1, "brink: error: bad_type.vtk:"},
  {"vtk NaN", d({"--rho", "1"}, "nan.vtk"), 1, "brink: error: nan.vtk:"},
  {"vtk no dataset", d({"--rho", "1"}, "no_dataset.vtk"), 1, "brink: error: no_dataset.vtk:"},
  // VTK XML reader (.vtu; .vtp shares it) and .pvd collections.
  {"vtu truncated appended", d({"--rho", "1"}, "truncated.vtu"), 1, "brink: error: truncated.vtu: line 6: DataArray '' (byte"},
  {"vtu XML cut short", d({"--rho", "1"}, "cut_xml.vtu"), 1, "brink: error: cut_xml.vtu: line"},
  {"vtu NumberOfPoints 2^62/0.75", d({"--rho", "1"}, "count_huge.vtu"), 1, "brink: error: count_huge.vtu: line 6: DataArray"},
  {"vtu UInt64 header 2^62", d({"--rho", "1"}, "header_huge.vtu"), 1, "brink: error: header_huge.vtu: line 6: DataArray"},
  {"vtu 4e9 zlib blocks", d({"--rho", "1"}, "zlib_blocks_huge.vtu"), 1, "brink: error: zlib_blocks_huge.vtu: line 6: DataArray '' (byte"},
  {"vtu bad zlib", d({"--rho", "1"}, "bad_zlib.vtu"), 1, "brink: error: bad_zlib.vtu: line 6: DataArray '' (byte"},
  {"vtu bad base64", d({"--rho", "1"}, "bad_base64.vtu"), 1, "brink: error: bad_base64.vtu: line 6: DataArray '' (byte"},
  {"vtu size mismatch", d({"--rho", "1"}, "size_mismatch.vtu"), 1, "brink: error: size_mismatch.vtu: line 6: DataArray '' (byte"},
  {"vtu NaN", d({"--rho", "1"}, "nan.vtu"), 1, "brink: error: nan.vtu: line 6: DataArray '': point 1: y is nan"},
  {"vtu zero points", d({"--rho", "1"}, "zero_points.vtu"), 1, "brink: error: zero_points.vtu: no particles"},
  {"vtu mismatched tag", d({"--rho", "1"}, "mismatched_tag.vtu"), 1, "brink: error: mismatched_tag.vtu: line 6, column"},
  {"vtu billion laughs", d({"--rho", "1"}, "laughs.vtu"), 1, "brink: error: laughs.vtu: line 2: a DOCTYPE declaration"},
  {"pvd missing frame", d({"--rho", "1"}, "missing_frame.pvd"), 1, "brink: error: "},
  {"pvd bad timestep", d({"--rho", "1"}, "bad_time.pvd"), 1, "brink: error: bad_time.pvd: line 1: DataSet timestep"},
  {"pvtu missing piece", d({"--rho", "1"}, "missing_piece.pvtu"), 1, "brink: error: gone_0.vtu: cannot open"},
  {"pvtu piece not a vtu", d({"--rho", "1"}, "garbage_piece.pvtu"), 1, "brink: error: empty.xyz: empty file"},
  {"pvtu without pieces", d({"--rho", "1"}, "no_pieces.pvtu"), 1, "brink: error: no_pieces.pvtu: the index lists no Piece"},
  {"pvtu pieces' arrays differ", d({"--rho", "1"}, "mixed_arrays.pvtu"), 1, "brink: error: mixed_arrays.pvtu: piece piece_rho.vtu: its point arrays differ"},
  {"pvtu output under a file", {"detect", "valid.xyz", "-o", "regular.pvtu", "--rho", "1"}, 1, "brink: error: regular: cannot create the output folder"},
  // BGEO reader and writer.
  {"bgeo valid", d({"--rho", "1"}, "valid.bgeo"), 0, ""},
  {"bgeo written gzip", {"detect", "valid.bgeo", "-o", "out.bgeo.gz", "--rho", "1", "-q"}, 0, ""},
  {"bgeo truncated", d({"--rho", "1"}, "truncated.bgeo"), 1, "brink: error: truncated.bgeo: byte 41: 125 points of 16 bytes cannot fit"},
  {"bgeo count 2^31-1", d({"--rho", "1"}, "count_huge.bgeo"), 1, "brink: error: count_huge.bgeo: byte 41: 2147483647 points"},
  {"bgeo string attribute", d({"--rho", "1"}, "string_attribute.bgeo"), 1, "brink: error: string_attribute.bgeo: byte 41: point attribute 'name' has the string type"},
  {"bgeo NaN", d({"--rho", "1"}, "nan.bgeo"), 1, "brink: error: nan.bgeo: byte 61: point 1: y is nan"},
  {"bgeo JSON", d({"--rho", "1"}, "json.bgeo"), 1, "brink: error: json.bgeo: byte 0: a binary JSON geometry"},
  {"bgeo.gz truncated", d({"--rho", "1"}, "cut.bgeo.gz"), 1, "brink: error: cut.bgeo.gz: gzip stream: ends early"},
  {"bgeo.gz 32 MiB of zeros", d({"--rho", "1"}, "bomb.bgeo.gz"), 1, "brink: error: bomb.bgeo.gz: inflated byte 0: not a BGEO file", 96},
  {"vtu 400 arrays in one zlib block", d({"--rho", "1"}, "shared_block.vtu"), 1, "brink: error: shared_block.vtu: its 401 compressed arrays declare"},
  {"bgeo.gz 1 GiB of zeros", d({"--rho", "1"}, "bomb_1g.bgeo.gz"), 1, "brink: error: bomb_1g.bgeo.gz: inflated byte 0: not a BGEO file", 32},
  // Raw float32 triples.
  {"raw3f valid", d({"--rho", "1"}, "valid.raw3f"), 0, ""},
  {"raw3f odd size", d({"--rho", "1"}, "odd.raw3f"), 1, "brink: error: odd.raw3f: byte 24: 29 bytes are not a whole number"},
  {"raw3f inf", d({"--rho", "1"}, "inf.raw3f"), 1, "brink: error: inf.raw3f: byte 8: particle 0: z is inf"},
  // Inputs that are not regular files.
  {"fifo", d({"--rho", "1"}, "fifo.xyz"), 1, "brink: error: fifo.xyz: is a FIFO"},
  {"fifo as hdf5", d({"--rho", "1", "--format", "hdf5"}, "fifo.xyz"), 1, "brink: error: fifo.xyz: is a FIFO"},
  {"folder", d({"--rho", "1"}, "folder.xyz"), 1, "brink: error: folder.xyz: is a directory"},
  {"/dev/zero", d({"--rho", "1", "--format", "text"}, "/dev/zero"), 1, "brink: error: /dev/zero: is not a regular file"},
  {"missing", d({"--rho", "1"}, "missing.xyz"), 1, "brink: error: missing.xyz: cannot open"},
  // Outputs.
  {"output folder missing", {"detect", "valid.xyz", "-o", "no/out.ply", "--rho", "1"}, 1, "brink: error: no/out.ply: cannot write: directory 'no' does not exist"},
  {"output under a file", {"detect", "valid.xyz", "-o", "regular/out.ply", "--rho", "1"}, 1, "brink: error: regular/out.ply: cannot write: directory 'regular' is not a directory"},
  {"output dir under a file", {"detect", "valid.xyz", "--output-dir", "regular/sub", "--rho", "1"}, 1, "brink: error: regular/sub: cannot create the output folder"},
  {"output is a folder", {"detect", "valid.xyz", "-o", "folder.xyz", "--rho", "1"}, 1, "brink: error: folder.xyz: cannot write: it is a directory"},
  {"viewpoints unwritable", {"detect", "valid.xyz", "-o", "out.ply", "--viewpoints", "no/v.ply", "--rho", "1"}, 1, "brink: error: no/v.ply: cannot write"},
  {"file size limit", d({"--rho", "1"}), 1, "brink: error: out.ply: byte ", 96, 1000},
  {"file size limit, viewpoints", {"detect", "valid.xyz", "-o", "out.txt", "--viewpoints", "v.ply", "--rho", "1"}, 1, "brink: error: v.ply: byte ", 96, 1000},
  {"file size limit, pvtu pieces", {"detect", "valid.xyz", "-o", "p.pvtu", "--rho", "1"}, 1, "brink: error: ", 96, 1000},
  {"output is a FIFO", {"detect", "valid.xyz", "-o", "fifo.xyz", "--rho", "1"}, 1, "brink: error: fifo.xyz: not a regular file (a FIFO): brink writes only regular files"},
  {"output is a socket", {"detect", "valid.xyz", "-o", "socket.ply", "--rho", "1"}, 1, "brink: error: socket.ply: not a regular file (a socket): brink writes only regular files"},
  {"250-character name", {"detect", "valid.xyz", "-o", std::string(246, 'n') + ".ply", "--rho", "1", "-q"}, 0, ""},
  {"overwrite input", {"detect", "valid.xyz", "-o", "valid.xyz", "--rho", "1"}, 1, "brink: error: valid.xyz: refusing to overwrite an input file (the input valid.xyz)"},
  {"overwrite a .pvtu's piece", {"detect", "lattice.pvtu", "-o", "lattice_0.vtu", "--rho", "1"}, 1, "brink: error: lattice_0.vtu: refusing to overwrite an input file (piece lattice_0.vtu of lattice.pvtu)"},
  {"viewpoints over a .pvtu's piece", {"detect", "lattice.pvtu", "-o", "out.vtu", "--viewpoints", "lattice_0.vtu", "--rho", "1"}, 1, "brink: error: lattice_0.vtu: refusing to overwrite an input file (piece lattice_0.vtu of lattice.pvtu)"},
  {"eval over a .pvtu's piece", {"eval", "lattice.pvtu", "-o", "lattice_0.vtu", "--rho", "1"}, 1, "brink: error: lattice_0.vtu: refusing to overwrite an input file (piece lattice_0.vtu of lattice.pvtu)"},
  {"overwrite the --times file", {"detect", "valid.xyz", "--times", "valid.txt", "--output-dir", ".", "--output-format", "txt", "--rho", "1"}, 1, "brink: error: ./valid.txt: refusing to overwrite an input file (the --times file valid.txt)"},
  {".pvtu valid", d({"--rho", "1"}, "lattice.pvtu"), 0, ""},
  // Names an index lists and a lone particle (issue 27 #15).
  {"newline in a .pvtu output name", {"detect", "valid.xyz", "-o", "n\nl.pvtu", "--rho", "1"}, 1, "brink: error: n\\x0Al.pvtu: cannot list 'n\\x0Al/n\\x0Al_0.vtu' in the index"},
  {"newline in a .pvd frame name", {"detect", "nl\n0.xyz", "--output-dir", "series", "--output-format", "vtu", "--rho", "1"}, 1, "brink: error: series/nl\\x0A.pvd: cannot list 'nl\\x0A0.vtu' in the index"},
  {"1-vertex binary PLY", d({"--rho", "1"}, "one_vertex.ply"), 0, ""},
  {"exact, 125 sites x 500 copies", d({"--rho", "1", "--method", "exact"}, "sites_x500.xyz"), 0, ""},
  // Text columns, dimensions and rho auto (issue 13).
  {"text header names no coordinates", d({"--rho", "1"}, "no_coords.csv"), 1, "brink: error: no_coords.csv: line 1: the header names no x column"},
  {"text header names x twice", d({"--rho", "1"}, "x_twice.csv"), 1, "brink: error: x_twice.csv: line 1: the header names coordinate x twice"},
  {"--columns unknown name", d({"--rho", "1", "--columns", "X,Q,Z"}, "id_xyz.csv"), 1, "brink: error: id_xyz.csv: --columns: no column named 'Q'"},
  {"--columns number too big", d({"--rho", "1", "--columns", "1,9"}, "id_xyz.csv"), 1, "brink: error: id_xyz.csv: --columns: column 9 asked for"},
  {"--columns on PLY", d({"--rho", "1", "--columns", "x,y"}, "wide.ply"), 1, "brink: error: wide.ply: --columns applies to text files only"},
  {"--columns id,x,y,z", d({"--rho", "1"}, "id_xyz.csv"), 0, ""},
  {"DualSPHysics preamble", d({"--rho", "1"}, "dualsphysics.csv"), 0, ""},
  {"--dim 2 on a varying z", d({"--rho", "1", "--dim", "2"}), 1, "brink: error: valid.xyz: --dim 2 would drop z"},
  {"--dim 2 --drop-z", d({"--rho", "1", "--dim", "2", "--drop-z"}), 0, ""},
  {"planar 3-D", d({"--rho", "1"}, "planar.xyz"), 1, "brink: error: planar.xyz: planar: every particle has z = 0"},
  {"rho auto", d({"--rho", "auto"}), 0, ""},
  {"rho auto, 3 particles", d({"--rho", "auto"}, "span.xyz"), 1, "brink: error: span.xyz: estimate_rho: 3 particles"},
  {"rho auto, one place", d({"--rho", "auto"}, "same_place.xyz"), 1, "brink: error: same_place.xyz: estimate_rho: every particle is at the same place"},
  {"rho auto, huge spacing", d({"--rho", "auto"}, "huge.xyz"), 1, "brink: error: huge.xyz: estimate_rho: most particles have no near neighbours"},
  // Batches and names (issue 13).
  {"pattern without frames", {"detect", "none_{}.xyz", "-o", "o_{}.ply", "--rho", "1"}, 1, "brink: error: none_{}.xyz: no file in . matches none_{}.xyz"},
  {"--frames malformed", {"detect", "v_{}.xyz", "--frames", "9..1", "-o", "o_{}.ply", "--rho", "1"}, 1, "brink: error: --frames '9..1'"},
  {"pattern -o, plain input", {"detect", "valid.xyz", "-o", "o_{}.ply", "--rho", "1"}, 1, "brink: error: -o o_{}.ply: a pattern output needs pattern inputs"},
  {"output format conflicts", {"detect", "valid.xyz", "-o", "out.ply", "--output-format", "vtk", "--rho", "1"}, 1, "brink: error: --output-format vtk conflicts with -o out.ply"},
  {"mistyped option", {"detect", "valid.xyz", "-o", "out.ply", "--roh", "1"}, 1, "brink: error: detect: unknown option '--roh' (did you mean --rho?)"},
  // Usage.
  {"mistyped subcommand", {"detetc", "valid.xyz"}, 1, "brink: error: unknown subcommand 'detetc' (did you mean detect?)"},
  {"unknown subcommand", {"frobnicate"}, 1, "brink: error: unknown subcommand 'frobnicate'"},
  {"no subcommand", {}, 1, "brink: error: A subcommand is required"},
};
// The readers of the optional parts (brink/features.hpp), or with a part left out the refusal that
// names the file.
// HDF5 reader.
const std::vector<Row> kHdf5Rows = {
  {"hdf5 garbage", d({"--rho", "1"}, "garbage.h5"), 1, "brink: error: garbage.h5:"},
  {"hdf5 cut in half", d({"--rho", "1"}, "cut.h5"), 1, "brink: error: cut.h5:"},
  {"hdf5 sparse 2^40", d({"--rho", "1"}, "sparse.h5"), 1, "brink: error: sparse.h5: /particles/fluid/arrays/x: declares 1099511627776 values"},
  {"hdf5 unwritten 2e8", d({"--rho", "1"}, "unwritten.h5"), 1, "brink: error: unwritten.h5: /particles/fluid/arrays/x: declares 200000000 values"},
  {"hdf5 driver block 2 GB", d({"--rho", "1"}, "driver_info.h5"), 1, "brink: error: driver_info.h5: HDF5 superblock: the driver information block at byte"},
  {"hdf5 local heap 2^64 - 1", d({"--rho", "1"}, "local_heap.h5"), 1, "brink: error: local_heap.h5: HDF5 superblock: the root group: the local heap at byte"},
  {"hdf5 header past the end", d({"--rho", "1"}, "header_past_end.h5"), 1, "brink: error: header_past_end.h5: HDF5 superblock: the root group: the object header at byte"},
  {"hdf5 libhdf5 reads null", d({"--rho", "1"}, "fuzz_hdf5_contiguous_read.h5"), 1, "brink: error: fuzz_hdf5_contiguous_read.h5: libhdf5 crashed reading it (Segmentation fault): a damaged file"},
  {"hdf5 libhdf5 divides by 0", d({"--rho", "1"}, "fuzz_hdf5_chunk_divide_by_zero.h5"), 1, "brink: error: fuzz_hdf5_chunk_divide_by_zero.h5: libhdf5 crashed reading it (Floating point exception): a damaged file"},
  {"hdf5 stored base, 2.3 GB heap", d({"--rho", "1"}, "fuzz_hdf5_stored_base.h5"), 1, "brink: error: fuzz_hdf5_stored_base.h5: HDF5 superblock: the root group: the local heap at byte 680"},
  {"hdf5 missing array", d({"--rho", "1", "--array", "solid"}, "valid.h5"), 1, "brink: error: valid.h5: /particles/solid: no such particle array"},
  {"hdf5 external storage on a FIFO", d({"--rho", "1"}, "external_storage.h5"), 1, "brink: error: external_storage.h5: /particles/fluid/arrays/x: its values are stored in 1 external file(s) (HDF5 external storage, '"},
  {"hdf5 external link to a FIFO", d({"--rho", "1"}, "external_link.h5"), 1, "brink: error: external_link.h5: /particles/fluid/arrays/x: an external link (to file '"},
  {"hdf5 virtual dataset on a FIFO", d({"--rho", "1"}, "virtual.h5"), 1, "brink: error: virtual.h5: /particles/fluid/arrays/x: a virtual dataset"},
  {"hdf5 valid", d({"--rho", "1"}, "valid.h5"), 0, ""},
};
const std::vector<Row> kHdf5OffRows = {
  {"hdf5 without HDF5", d({"--rho", "1"}, "garbage.h5"), 1, "brink: error: garbage.h5: this brink was built without HDF5 (.h5 .hdf5 input, PySPH): rebuild with libhdf5-dev installed (BRINK_WITH_HDF5=ON)"},
  {"hdf5 by name without HDF5", d({"--rho", "1", "--format", "hdf5"}, "valid.xyz"), 1, "brink: error: valid.xyz: this brink was built without HDF5"},
};
// npz reader.
const std::vector<Row> kNpzRows = {
  {"npz valid", d({"--rho", "1"}, "valid.npz"), 0, ""},
  {"npz junk", d({"--rho", "1"}, "junk.npz"), 1, "brink: error: junk.npz: not a readable zip archive"},
  {"npz truncated", d({"--rho", "1"}, "cut.npz"), 1, "brink: error: cut.npz: not a readable zip archive"},
  {"npz bad npy", d({"--rho", "1"}, "bad_npy.npz"), 1, "brink: error: bad_npy.npz: x.npy: byte 0: not a .npy array"},
  {"npz shape 2^40", d({"--rho", "1"}, "shape.npz"), 1, "brink: error: shape.npz: x.npy: byte 128: 8 bytes of values"},
  {"npz bad pickle", d({"--rho", "1"}, "pickle.npz"), 1, "brink: error: pickle.npz: particles.npy: pickle byte 2: opcode 0x50"},
  {"npz no particles", d({"--rho", "1"}, "no_particles.npz"), 1, "brink: error: no_particles.npz: neither particles.npy"},
  {"npz 4000 keys aliasing one array", d({"--rho", "1"}, "aliased.npz"), 1, "brink: error: aliased.npz: particles.npy['fluid']['arrays']: 'alias0' is the same array as 'x'"},
  // Time is linear, and memory within the README's .npz ceiling (this 8 MB file, 900K pickle values,
  // peaked at 270 MB, 73 MiB now: the values are 40 bytes each, small integers made once, only the
  // arrays' strides kept).
  {"npz 300000 properties keys", d({"--rho", "1.5"}, "many_keys.npz"), 0, "", 80},
};
const std::vector<Row> kNpzOffRows = {
  {"npz without libzip", d({"--rho", "1"}, "valid.npz"), 1, "brink: error: valid.npz: this brink was built without libzip (.npz input, numpy and PySPH): rebuild with libzip-dev installed (BRINK_WITH_NPZ=ON)"},
  {"npz junk without libzip", d({"--rho", "1"}, "junk.npz"), 1, "brink: error: junk.npz: this brink was built without libzip"},
};
// clang-format on

// Every row this build answers: the common ones, then each optional part's or its refusals.
std::vector<Row> rows() {
  std::vector<Row> all = kRows;
  const auto add = [&](const std::vector<Row>& more) { all.insert(all.end(), more.begin(), more.end()); };
  add(has_feature("hdf5") ? kHdf5Rows : kHdf5OffRows);
  add(has_feature("npz") ? kNpzRows : kNpzOffRows);
  return all;
}

class Catalogue : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::random_device rd;
    dir_ = new fs::path(fs::temp_directory_path() / ("brink-catalogue-" + std::to_string(rd())));
    fs::create_directories(*dir_);
    make_catalogue_inputs(*dir_);
    for (const auto& e : fs::directory_iterator(*dir_)) inputs_->push_back(e.path().filename().string());
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
  }
  // What a row left beside the inputs: outputs and temporaries.
  static std::vector<std::string> left_over() {
    std::vector<std::string> extra;
    for (const auto& e : fs::recursive_directory_iterator(*dir_)) {
      const std::string name = e.path().lexically_relative(*dir_).string();
      if (std::find(inputs_->begin(), inputs_->end(), name) == inputs_->end()) extra.push_back(name);
    }
    return extra;
  }
  static void clean() {
    for (const std::string& name : left_over()) fs::remove_all(*dir_ / name);
  }
  static inline fs::path* dir_ = nullptr;
  static inline std::vector<std::string>* inputs_ = new std::vector<std::string>;
};

// Under AddressSanitizer (make sanitize builds brink_cli with it too) the child's runtime, shadow memory
// and freed-memory quarantine add tens of MiB to every row: the ceilings then allow 2x + 64 MiB.
#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAsan = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAsan = true;
#else
constexpr bool kAsan = false;
#endif
#else
constexpr bool kAsan = false;
#endif

long ceiling_kib(long ceiling_mib) {
  return (kAsan ? 2 * ceiling_mib + 64 : ceiling_mib) * 1024;
}

std::string first_line(const std::string& text) {
  return text.substr(0, text.find('\n'));
}

TEST_F(Catalogue, EveryRowEndsAsListed) {
  long most = 0;
  std::string most_row;
  const std::vector<Row> all = rows();
  for (const Row& row : all) {
    SCOPED_TRACE(row.name);
    ChildLimits limits;
    limits.file_size_bytes = row.file_size_bytes;
    const ChildResult r = run_child(BRINK_BIN, row.args, dir_->string(), limits);
    EXPECT_FALSE(r.hung);
    EXPECT_EQ(r.signal, 0);
    EXPECT_EQ(r.exit_code, row.exit_code) << r.err;
    EXPECT_EQ(first_line(r.err).rfind(row.first_line, 0), 0u) << "stderr: " << first_line(r.err);
    EXPECT_LE(r.peak_rss_kib, ceiling_kib(row.ceiling_mib));
    if (row.file_size_bytes >= 0 && row.exit_code != 0) {  // EFBIG said as the limit, not strerror's words
      EXPECT_NE(r.err.find("file size limit exceeded (ulimit -f)"), std::string::npos) << r.err;
    }
    if (r.peak_rss_kib > most) {
      most = r.peak_rss_kib;
      most_row = row.name;
    }
    if (row.exit_code != 0) {
      EXPECT_EQ(left_over(), std::vector<std::string>{});  // no output, no temporary
    } else {
      EXPECT_EQ(left_over().size(), 1u);  // just the output
    }
    clean();
  }
  std::printf("%zu rows; highest peak RSS %ld KiB (%s)\n", all.size(), most, most_row.c_str());
}

}  // namespace
}  // namespace brink::test
