#include "inputs.hpp"

#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>
#include <zlib.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

namespace brink::test {
namespace {

void put(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

template <typename T>
std::string raw(T value) {
  std::string s(sizeof value, '\0');
  std::memcpy(s.data(), &value, sizeof value);
  return s;
}

// A 5x5x5 lattice of unit spacing, scaled: a valid input at any scale.
std::string lattice(double scale, double shift = 0.0) {
  std::string text;
  char line[160];
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < 5; ++k) {
        std::snprintf(line, sizeof line, "%.17g %.17g %.17g\n", shift + i * scale, shift + j * scale,
                      shift + k * scale);
        text += line;
      }
  return text;
}

// Big-endian bytes of a value (BGEO).
template <typename T>
std::string be(T value) {
  std::string s = raw(value);
  return std::string(s.rbegin(), s.rend());
}

// A BGEO file of float32 positions (x y z w = 1), no attributes, with its end marker.
std::string bgeo(const std::vector<float>& xyz, std::int32_t declared_points = -1) {
  const auto points = static_cast<std::int32_t>(xyz.size() / 3);
  std::string b = "BgeoV" + be(std::int32_t{5}) + be(declared_points >= 0 ? declared_points : points);
  for (int c = 0; c < 7; ++c) b += be(std::int32_t{0});
  for (std::size_t i = 0; i < xyz.size(); i += 3)
    b += be(xyz[i]) + be(xyz[i + 1]) + be(xyz[i + 2]) + be(1.0f);
  return b + std::string("\x00\xff", 2);
}

std::vector<float> lattice_floats() {
  std::vector<float> xyz;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < 5; ++k) xyz.insert(xyz.end(), {float(i), float(j), float(k)});
  return xyz;
}

std::string gzipped(const std::string& bytes) {
  std::string out(compressBound(static_cast<uLong>(bytes.size())) + 64, '\0');
  z_stream z{};
  deflateInit2(&z, 9, Z_DEFLATED, 16 + MAX_WBITS, 9, Z_DEFAULT_STRATEGY);
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
  z.avail_in = static_cast<uInt>(bytes.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(out.size());
  deflate(&z, Z_FINISH);
  out.resize(z.total_out);
  deflateEnd(&z);
  return out;
}

// `size` zero bytes gzipped (zlib's own format with window_bits 15), deflated a mebibyte at a time
// (a 1 GiB string would be 1 GiB here).
std::string gzipped_zeros(std::size_t size, int window_bits = 16 + MAX_WBITS) {
  const std::string chunk(std::size_t{1} << 20, '\0');
  std::string out;
  std::string buffer(std::size_t{1} << 16, '\0');
  z_stream z{};
  deflateInit2(&z, 9, Z_DEFLATED, window_bits, 9, Z_DEFAULT_STRATEGY);
  for (std::size_t done = 0; done < size || z.avail_in > 0;) {
    if (z.avail_in == 0) {
      const std::size_t now = std::min(chunk.size(), size - done);
      z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(chunk.data()));
      z.avail_in = static_cast<uInt>(now);
      done += now;
    }
    z.next_out = reinterpret_cast<Bytef*>(buffer.data());
    z.avail_out = static_cast<uInt>(buffer.size());
    deflate(&z, Z_NO_FLUSH);
    out.append(buffer.data(), buffer.size() - z.avail_out);
  }
  int status = Z_OK;
  while (status != Z_STREAM_END) {
    z.next_out = reinterpret_cast<Bytef*>(buffer.data());
    z.avail_out = static_cast<uInt>(buffer.size());
    status = deflate(&z, Z_FINISH);
    out.append(buffer.data(), buffer.size() - z.avail_out);
  }
  deflateEnd(&z);
  return out;
}

// A PySPH dump's particles.npy pickle (protocol 3) as brink's restricted reader takes it: one set
// 'fluid' with the lattice as float64 arrays x, y, z, `aliases` more keys that name the array x again
// through the pickle's memo, and `properties` keys of {'stride': 1}.
std::string pysph_pickle(int aliases, int properties) {
  std::string p = "\x80\x03";
  const auto text = [&](const std::string& s) { p += 'X' + raw(static_cast<std::uint32_t>(s.size())) + s; };
  const auto small = [&](int v) { p += 'K' + std::string(1, static_cast<char>(v)); };
  const auto global = [&](const std::string& module, const std::string& name) {
    p += 'c' + module + '\n' + name + '\n';
  };
  const auto float64_array = [&](int axis) {
    std::string values;
    for (int i = 0; i < 125; ++i)
      values += raw(static_cast<double>(axis == 0 ? i / 25 : axis == 1 ? (i / 5) % 5 : i % 5));
    global("numpy.core.multiarray", "_reconstruct");
    p += '(';
    global("numpy", "ndarray");
    p += '(';
    small(0);
    p += "tC\x01"
         "btR(";
    small(1);
    p += '(';
    small(125);
    p += 't';
    global("numpy", "dtype");
    p += '(';
    text("f8");
    small(0);
    small(1);
    p += "tR(";
    small(3);
    text("<");
    p += "NNNJ" + raw(std::int32_t{-1}) + "J" + raw(std::int32_t{-1});
    small(0);
    p += std::string(
             "tb\x89"
             "B") +
         raw(static_cast<std::uint32_t>(values.size())) + values + "tb";
  };
  p += "}(";
  text("fluid");
  p += "}(";
  text("arrays");
  p += "}(";
  for (int axis = 0; axis < 3; ++axis) {
    text(std::string(1, "xyz"[axis]));
    float64_array(axis);
    if (axis == 0) p += std::string("q\0", 2);  // BINPUT 0: the memo entry the aliases name
  }
  for (int a = 0; a < aliases; ++a) {
    text("alias" + std::to_string(a));
    p += std::string("h\0", 2);  // BINGET 0
  }
  p += "u";
  text("properties");
  p += "}(";
  for (int k = 0; k < properties; ++k) {
    std::string name = "p";  // appended: GCC 12's -Wrestrict misreads "p" + std::string
    name += std::to_string(k);
    text(name);
    p += "}";
    text("stride");
    small(1);
    p += "s";
  }
  p += "uuu.";
  return p;
}

// A .npy of `descr` and `shape` (Python tuple text) holding `data`.
std::string npy(const std::string& descr, const std::string& shape, const std::string& data) {
  std::string header = "{'descr': '" + descr + "', 'fortran_order': False, 'shape': " + shape + ", }";
  header.append(63 - (10 + header.size()) % 64, ' ');
  header += '\n';
  return std::string("\x93NUMPY\x01\x00", 8) + raw(static_cast<std::uint16_t>(header.size())) + header + data;
}

// A zip archive of stored (uncompressed) entries, as numpy.savez writes them, without zip64 fields.
std::string stored_zip(const std::vector<std::pair<std::string, std::string>>& entries) {
  std::string body, directory;
  for (const auto& [name, data] : entries) {
    const auto crc = static_cast<std::uint32_t>(
        crc32(0, reinterpret_cast<const Bytef*>(data.data()), static_cast<uInt>(data.size())));
    const auto size = static_cast<std::uint32_t>(data.size());
    const auto offset = static_cast<std::uint32_t>(body.size());
    const std::string common = raw(std::uint16_t{20}) + raw(std::uint16_t{0}) + raw(std::uint16_t{0}) +
                               raw(std::uint16_t{0}) + raw(std::uint16_t{33}) + raw(crc) + raw(size) +
                               raw(size) + raw(static_cast<std::uint16_t>(name.size())) +
                               raw(std::uint16_t{0});
    body += raw(std::uint32_t{0x04034b50}) + common + name + data;
    directory += raw(std::uint32_t{0x02014b50}) + raw(std::uint16_t{20}) + common + raw(std::uint16_t{0}) +
                 raw(std::uint16_t{0}) + raw(std::uint16_t{0}) + raw(std::uint32_t{0}) + raw(offset) + name;
  }
  const auto count = static_cast<std::uint16_t>(entries.size());
  return body + directory + raw(std::uint32_t{0x06054b50}) + raw(std::uint16_t{0}) + raw(std::uint16_t{0}) +
         raw(count) + raw(count) + raw(static_cast<std::uint32_t>(directory.size())) +
         raw(static_cast<std::uint32_t>(body.size())) + raw(std::uint16_t{0});
}

}  // namespace

void make_catalogue_inputs(const std::filesystem::path& dir) {
  const auto at = [&](const char* name) { return dir / name; };
  // Text.
  put(at("valid.xyz"), lattice(1.0));
  put(at("nl\n0.xyz"), lattice(1.0));
  {
    // The 125 sites, each 500 times (issue 27 #10: the exact method grew as k^3, > 117 s here).
    std::string copies;
    const std::string sites = lattice(1.0);
    for (int k = 0; k < 500; ++k) copies += sites;
    put(at("sites_x500.xyz"), copies);
  }  // a frame name a .pvd cannot list (issue 27 #15)
  put(at("empty.xyz"), "");
  put(at("comments.xyz"), "# x y z\n\n# nothing else\n");
  put(at("header_only.csv"), "x,y,z\n");
  put(at("nan.xyz"), "0 0 0\nnan 1 1\n");
  put(at("inf.xyz"), "0 0 0\n1 -inf 1\n");
  put(at("e309.xyz"), "0 0 0\n1e309 1 1\n");
  put(at("ragged.xyz"), "0 0 0\n1 1\n");
  put(at("word.xyz"), "0 0 0\n1 one 1\n");
  put(at("binary.xyz"), std::string("\x7f"
                                    "ELF\x02\x01\x01\0\0\0\0\0\0\0\0\0",
                                    16) +
                            "\xff\xfe\x00\x01\n");
  put(at("denormal.xyz"), lattice(1e-310));
  put(at("tiny.xyz"), lattice(1e-262));
  put(at("huge.xyz"), lattice(1e307));
  put(at("span.xyz"), "-1e308 -1e308 -1e308\n1e308 1e308 1e308\n0 0 0\n");
  put(at("shifted.xyz"), lattice(1.0, 1e15));
  {
    std::string wide;
    for (int c = 0; c < 70000; ++c) wide += c == 0 ? "1" : " 1";
    put(at("wide.xyz"), wide + "\n");
    std::string header;
    for (int c = 0; c < 70000; ++c) header += " h" + std::to_string(c);
    put(at("wide_header.xyz"), header + "\n");
    std::string cols;
    for (int r = 0; r < 20; ++r) {
      for (int c = 0; c < 5000; ++c) cols += std::to_string(r + c) + (c + 1 < 5000 ? " " : "\n");
    }
    put(at("cols5000.xyz"), cols);
  }
  {
    std::string oct;  // exact's underflow case: the centre and six neighbours 1e-262 away
    for (const char* p :
         {"0 0 0", "1e-262 0 0", "-1e-262 0 0", "0 1e-262 0", "0 -1e-262 0", "0 0 1e-262", "0 0 -1e-262"})
      oct += std::string(p) + "\n";
    put(at("oct_tiny.xyz"), oct);
  }
  // Text whose header says where the coordinates are (issue 13).
  put(at("no_coords.csv"), "a,b,c\n1,2,3\n4,5,6\n");
  put(at("x_twice.csv"), "x,X,y\n1,2,3\n");
  {
    std::string id_xyz = "ID,X,Y,Z\n",
                dual = "DualSPHysics\n ;Part:;1;\nPos.x [m];Pos.y [m];Pos.z [m];Idp;\n", planar;
    const std::string rows = lattice(1.0);
    std::size_t id = 0;
    for (std::size_t at_line = 0; at_line < rows.size();) {
      const std::size_t eol = rows.find('\n', at_line);
      std::string line = rows.substr(at_line, eol - at_line);
      at_line = eol + 1;
      std::string commas = line, semis = line;
      for (char& c : commas) c = c == ' ' ? ',' : c;
      for (char& c : semis) c = c == ' ' ? ';' : c;
      id_xyz += std::to_string(id) + "," + commas + "\n";
      dual += semis + ";" + std::to_string(id++) + ";\n";
      planar += line.substr(0, line.rfind(' ')) + " 0\n";
    }
    put(at("id_xyz.csv"), id_xyz);
    put(at("dualsphysics.csv"), dual);
    put(at("planar.xyz"), planar);
  }
  {
    std::string same;
    for (int i = 0; i < 10; ++i) same += "0.5 0.5\n";
    put(at("same_place.xyz"), same);
  }
  put(at("v_1.xyz"), lattice(1.0));
  // PLY.
  const std::string ply_head = "ply\nformat binary_little_endian 1.0\n";
  put(at("no_end.ply"), "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n");
  put(at("not_ply.ply"), "plx\nformat ascii 1.0\nend_header\n");
  put(at("no_vertex.ply"), "ply\nformat ascii 1.0\nelement face 0\nend_header\n");
  put(at("truncated.ply"), ply_head + "element vertex 4\nproperty double x\nproperty double y\nend_header\n" +
                               raw(1.0) + raw(2.0) + raw(3.0));
  put(at("count_max.ply"), ply_head +
                               "element vertex 18446744073709551615\nproperty double x\nproperty double y\n"
                               "end_header\n" +
                               raw(1.0) + raw(2.0));
  put(at("count_over.ply"), ply_head +
                                "element vertex 18446744073709551616\nproperty double x\nproperty double y\n"
                                "end_header\n");
  put(at("ascii_count_max.ply"),
      "ply\nformat ascii 1.0\nelement vertex 18446744073709551615\nproperty float x\nproperty float y\n"
      "end_header\n0 0\n1 1\n");
  put(at("empty_element.ply"),
      "ply\nformat ascii 1.0\nelement junk 18446744073709551615\nelement vertex 3\nproperty float x\n"
      "property float y\nend_header\n0 0\n1 0\n0 1\n");
  put(at("list_huge.ply"),
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
      "property list uint int l\nend_header\n0 0 4294967295 1 2\n");
  put(at("list_z_2d.ply"),  // a brink 2-D file whose z is a list (fuzz find)
      "ply\nformat ascii 1.0\ncomment brink: 2-D data, z = 0\nelement vertex 2\nproperty float x\n"
      "property float y\nproperty list uchar int z\nend_header\n0 0 1 0\n1 1 1 0\n");
  // One vertex (issue 27 #15: exit 0 serially, "planar" under mpirun -np 2; the catalogue runs it serially).
  put(at("one_vertex.ply"),
      ply_head + "element vertex 1\nproperty double x\nproperty double y\nproperty double z\nend_header\n" +
          raw(1.0) + raw(2.0) + raw(3.0));
  put(at("nan.ply"), ply_head + "element vertex 2\nproperty double x\nproperty double y\nend_header\n" +
                         raw(1.0) + raw(2.0) + raw(std::nan("")) + raw(2.0));
  put(at("denormal.ply"), ply_head + "element vertex 2\nproperty double x\nproperty double y\nend_header\n" +
                              raw(5e-324) + raw(0.0) + raw(0.0) + raw(5e-324));
  {
    std::string wide =
        "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty double x\n"
        "property double y\nproperty double z\n";
    for (int p = 0; p < 10000; ++p) wide += "property double a" + std::to_string(p) + "\n";
    wide += "end_header\n";
    std::string values(3 * 10003 * 8, '\0');
    for (int v = 1; v < 3; ++v)  // three distinct, non-planar particles; every other value 0
      for (int a = 0; a < 3; ++a) {
        const double c = v * (a + 1) + a * v * v;
        std::memcpy(values.data() + (v * 10003 + a) * 8, &c, 8);
      }
    wide += values;
    put(at("wide.ply"), wide);
  }
  // Legacy VTK.
  const std::string vtk_head = "# vtk DataFile Version 4.2\nbrink\n";
  put(at("truncated.vtk"), vtk_head + "ASCII\nDATASET POLYDATA\nPOINTS 3 double\n0 0 0\n1 1 1\n");
  put(at("count_huge.vtk"), vtk_head + "BINARY\nDATASET POLYDATA\nPOINTS 9223372036854775807 double\n");
  put(at("zero_points.vtk"), vtk_head + "BINARY\nDATASET POLYDATA\nPOINTS 0 double\n\n");
  put(at("bad_type.vtk"), vtk_head + "ASCII\nDATASET POLYDATA\nPOINTS 1 quaternion\n0 0 0\n");
  put(at("nan.vtk"), vtk_head + "ASCII\nDATASET POLYDATA\nPOINTS 2 double\n0 0 0\nnan 1 1\n");
  put(at("no_dataset.vtk"), vtk_head + "ASCII\n");
  // VTK XML: one Points array, given inline or by offset into an appended section.
  auto vtu = [](const std::string& piece_attributes, const std::string& points,
                const std::string& appended = "", const std::string& file_attributes = "") {
    std::string s =
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" byte_order=\"LittleEndian\"" +
        file_attributes + ">\n<UnstructuredGrid>\n<Piece " + piece_attributes + ">\n<Points>\n" + points +
        "\n</Points>\n</Piece>\n</UnstructuredGrid>\n";
    if (!appended.empty()) s += "<AppendedData encoding=\"raw\">\n_" + appended + "\n</AppendedData>\n";
    return s + "</VTKFile>\n";
  };
  const std::string appended_points =
      "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"appended\" offset=\"0\"/>";
  const std::string ascii_points = "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">";
  put(at("truncated.vtu"),
      vtu("NumberOfPoints=\"2\"", appended_points, raw(std::uint32_t{48}) + raw(1.0) + raw(2.0)));
  put(at("cut_xml.vtu"), vtu("NumberOfPoints=\"1\"", ascii_points + "0 0 0</DataArray>").substr(0, 120));
  put(at("count_huge.vtu"),
      vtu("NumberOfPoints=\"6148914691236517205\"", appended_points, raw(std::uint32_t{48}) + raw(1.0)));
  put(at("header_huge.vtu"),
      vtu("NumberOfPoints=\"192153584101141162\"", appended_points,
          raw(std::uint64_t{4611686018427387888}) + raw(1.0), " header_type=\"UInt64\""));
  put(at("zlib_blocks_huge.vtu"), vtu("NumberOfPoints=\"1\"", appended_points,
                                      raw(std::uint32_t{4000000000}) + raw(std::uint32_t{32768}) +
                                          raw(std::uint32_t{24}) + std::string(64, 'x'),
                                      " compressor=\"vtkZLibDataCompressor\""));
  {
    // 400 point arrays at offset 0 of one zlib block (issue 27 #9): each passes the 1032:1 check of
    // its own block, together they declare 800 MiB from 60 KB.
    constexpr std::size_t points = std::size_t{1} << 18;
    const std::string positions = gzipped_zeros(points * 24, MAX_WBITS),
                      values = gzipped_zeros(points * 8, MAX_WBITS);
    const auto block = [](std::size_t size, const std::string& packed) {
      return raw(std::uint64_t{1}) + raw(std::uint64_t{size}) + raw(std::uint64_t{size}) +
             raw(std::uint64_t{packed.size()}) + packed;
    };
    const std::string appended = block(points * 8, values) + block(points * 24, positions);
    std::string arrays;
    for (int a = 0; a < 400; ++a)
      arrays += "<DataArray type=\"Float64\" Name=\"a" + std::to_string(a) +
                "\" format=\"appended\" offset=\"0\"/>\n";
    put(at("shared_block.vtu"),
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" byte_order=\"LittleEndian\" "
        "header_type=\"UInt64\" compressor=\"vtkZLibDataCompressor\">\n<UnstructuredGrid>\n<Piece "
        "NumberOfPoints=\"" +
            std::to_string(points) + "\">\n<PointData>\n" + arrays +
            "</PointData>\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" "
            "format=\"appended\" "
            "offset=\"" +
            std::to_string(block(points * 8, values).size()) +
            "\"/>\n</Points>\n</Piece>\n</UnstructuredGrid>\n<AppendedData encoding=\"raw\">\n_" + appended +
            "\n</AppendedData>\n</VTKFile>\n");
  }
  put(at("bad_zlib.vtu"), vtu("NumberOfPoints=\"1\"", appended_points,
                              raw(std::uint32_t{1}) + raw(std::uint32_t{24}) + raw(std::uint32_t{24}) +
                                  raw(std::uint32_t{12}) + "not deflated",
                              " compressor=\"vtkZLibDataCompressor\""));
  put(at("bad_base64.vtu"), vtu("NumberOfPoints=\"1\"",
                                "<DataArray type=\"Float64\" NumberOfComponents=\"3\" "
                                "format=\"binary\">GAAAAA==AAAAAAAAAAAAAAAAAAAA$AAAAAAAAAAA</DataArray>"));
  put(at("size_mismatch.vtu"),
      vtu("NumberOfPoints=\"1\"", appended_points, raw(std::uint32_t{16}) + raw(1.0) + raw(2.0)));
  put(at("nan.vtu"), vtu("NumberOfPoints=\"2\"", ascii_points + "0 0 0 1 nan 1</DataArray>"));
  put(at("zero_points.vtu"), vtu("NumberOfPoints=\"0\"", ascii_points + "</DataArray>"));
  put(at("mismatched_tag.vtu"), vtu("NumberOfPoints=\"1\"", ascii_points + "0 0 0</DataAray>"));
  {
    // Entities that expand to 10^9 characters; a DOCTYPE is refused before any of them is.
    std::string entities = "<?xml version=\"1.0\"?>\n<!DOCTYPE VTKFile [<!ENTITY a0 \"lol\">";
    for (int level = 1; level < 10; ++level) {
      entities += "<!ENTITY a" + std::to_string(level) + " \"";
      for (int k = 0; k < 10; ++k) entities += "&a" + std::to_string(level - 1) + ";";
      entities += "\">";
    }
    entities += "]>\n<VTKFile type=\"UnstructuredGrid\">&a9;</VTKFile>\n";
    put(at("laughs.vtu"), entities);
  }
  put(at("missing_frame.pvd"),
      "<VTKFile type=\"Collection\"><Collection><DataSet timestep=\"0\" "
      "file=\"gone.vtu\"/></Collection></VTKFile>");
  put(at("bad_time.pvd"),
      "<VTKFile type=\"Collection\"><Collection><DataSet timestep=\"soon\" "
      "file=\"x.vtu\"/></Collection></VTKFile>");
  // .pvtu indexes (issue 14): a piece that is missing, one that is not a .vtu, an index without pieces,
  // and pieces whose point arrays differ.
  const auto pvtu = [](const std::string& pieces) {
    return "<VTKFile type=\"PUnstructuredGrid\"><PUnstructuredGrid><PPoints><PDataArray type=\"Float64\" "
           "NumberOfComponents=\"3\"/></PPoints>" +
           pieces + "</PUnstructuredGrid></VTKFile>";
  };
  put(at("missing_piece.pvtu"), pvtu("<Piece Source=\"gone_0.vtu\"/>"));
  put(at("garbage_piece.pvtu"), pvtu("<Piece Source=\"empty.xyz\"/>"));
  put(at("no_pieces.pvtu"), pvtu(""));
  put(at("piece_plain.vtu"), vtu("NumberOfPoints=\"1\"", ascii_points + "0 0 1</DataArray>"));
  put(at("piece_rho.vtu"), vtu("NumberOfPoints=\"1\"><PointData><DataArray type=\"Float64\" Name=\"rho\" "
                               "format=\"ascii\">1</DataArray></PointData",
                               ascii_points + "1 0 1</DataArray>"));
  put(at("mixed_arrays.pvtu"), pvtu("<Piece Source=\"piece_plain.vtu\"/><Piece Source=\"piece_rho.vtu\"/>"));
  // A valid .pvtu over one piece and a --times file, for the overwrite rows (issue 27).
  put(at("lattice_0.vtu"), vtu("NumberOfPoints=\"125\"", ascii_points + lattice(1.0) + "</DataArray>"));
  put(at("lattice.pvtu"), pvtu("<Piece Source=\"lattice_0.vtu\"/>"));
  put(at("valid.txt"), "0.5\n");
  make_hdf5_inputs(dir);  // hdf5_inputs.cpp, or hdf5_inputs_off.cpp without libhdf5
  // BGEO.
  const std::vector<float> grid = lattice_floats();
  put(at("valid.bgeo"), bgeo(grid));
  put(at("truncated.bgeo"), bgeo(grid).substr(0, 1000));
  put(at("count_huge.bgeo"), bgeo({0, 0, 0}, 2147483647));
  {
    std::string text = bgeo({0, 0, 0});
    // One string attribute (type 2): 'name', size 1, spliced in after the header.
    text = text.substr(0, 25) + be(std::int32_t{1}) + text.substr(29, 12) + be(std::uint16_t{4}) + "name" +
           be(std::uint16_t{1}) + be(std::int32_t{2}) + text.substr(41);
    put(at("string_attribute.bgeo"), text);
  }
  put(at("nan.bgeo"), bgeo({0, 0, 0, 1, std::nanf(""), 1}));
  put(at("json.bgeo"), std::string("\x7fNSJ", 4) + bgeo(grid).substr(4));
  {
    const std::string gz = gzipped(bgeo(grid));
    put(at("cut.bgeo.gz"), gz.substr(0, gz.size() / 2));
  }
  put(at("bomb.bgeo.gz"), gzipped(std::string(std::size_t{32} << 20, '\0')));
  // 1 GiB of zeros from about 1 MB (issue 27 #9: inflated whole, 1.07 GB, before the magic check).
  put(at("bomb_1g.bgeo.gz"), gzipped_zeros(std::size_t{1} << 30));
  // npz.
  std::string xs, ys, zs;
  for (std::size_t i = 0; i < grid.size(); i += 3) {
    xs += raw(double{grid[i]});
    ys += raw(double{grid[i + 1]});
    zs += raw(double{grid[i + 2]});
  }
  const std::string valid_npz = stored_zip({{"x.npy", npy("<f8", "(125,)", xs)},
                                            {"y.npy", npy("<f8", "(125,)", ys)},
                                            {"z.npy", npy("<f8", "(125,)", zs)}});
  put(at("valid.npz"), valid_npz);
  put(at("junk.npz"), "PK\x03\x04 not a zip archive at all");
  put(at("cut.npz"), valid_npz.substr(0, valid_npz.size() / 2));
  put(at("bad_npy.npz"), stored_zip({{"x.npy", "not an array"}, {"y.npy", npy("<f8", "(1,)", raw(1.0))}}));
  put(at("shape.npz"), stored_zip({{"x.npy", npy("<f8", "(1099511627776,)", raw(1.0))}}));
  put(at("pickle.npz"), stored_zip({{"particles.npy", npy("|O", "()", "\x80\x03P0\n.")}}));
  // Issue 27 #9 and #10: 4,000 keys naming one array; 300,000 'properties' keys (> 120 s once).
  put(at("aliased.npz"), stored_zip({{"particles.npy", npy("|O", "()", pysph_pickle(4000, 0))}}));
  put(at("many_keys.npz"), stored_zip({{"particles.npy", npy("|O", "()", pysph_pickle(0, 300000))}}));
  put(at("no_particles.npz"), stored_zip({{"readme.npy", npy("<i4", "()", raw(std::int32_t{1}))}}));
  // raw3f.
  {
    std::string triples;
    for (const float v : grid) triples += raw(v);
    put(at("valid.raw3f"), triples);
    put(at("odd.raw3f"), raw(1.0f) + raw(2.0f) + raw(3.0f) + raw(4.0f) + raw(5.0f) + raw(6.0f) + "abcde");
    put(at("inf.raw3f"), raw(0.0f) + raw(0.0f) + raw(std::numeric_limits<float>::infinity()));
  }
  // Not regular files.
  ::mkfifo(at("fifo.xyz").c_str(), 0600);
  {  // A socket file stays when its descriptor is closed.
    const std::string socket_path = at("socket.ply").string();
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    std::strncpy(address.sun_path, socket_path.c_str(), sizeof address.sun_path - 1);
    const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
    ::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address);
    ::close(fd);
  }
  std::filesystem::create_directory(at("folder.xyz"));
  put(at("regular"), "a file where a folder is expected\n");
}

}  // namespace brink::test
