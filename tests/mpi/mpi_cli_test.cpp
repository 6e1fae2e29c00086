// mpirun -np P brink detect: bit-identical to the serial run (HPR and exact, 2D and 3D, cavities and
// droplets across rank boundaries, a cut through a dense region), frame farms, and one message for a
// bad input on any rank. P comes from BRINK_MPI_NP (CMake registers one test per P, label "mpi").
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <regex>
#include <sstream>
#include <tuple>

#include "brink/io.hpp"
#include "cli/cli_support.hpp"
#include "io/partial_read.hpp"
#include "mpi/mpi_run.hpp"
#include "support/pysph_file.hpp"
#include "support/share_frames.hpp"

namespace brink {
namespace {

using test::mpirun;
using test::ranks;

void write_frame(const test::Scratch& dir, const std::string& name, const std::vector<double>& c, int dim) {
  io::ParticleData data;
  data.dim = dim;
  data.coordinates = c;
  io::WriteOptions options;
  options.format = "ply";
  io::write_particles(dir / name, data, {}, options);
}

// A frame with attributes of several types (one of three components) that must come back with every
// particle: a float32 density, an int32 id that records the input order, a float64 velocity.
io::ParticleData attributed(int dim, unsigned seed = 7) {
  io::ParticleData data;
  data.dim = dim;
  data.coordinates = test::share_frame(dim, seed);
  const std::size_t n = data.size();
  std::vector<float> density(n);
  std::vector<std::int32_t> id(n);
  std::vector<double> velocity(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    density[i] = 1000.0f + static_cast<float>(i % 17);
    id[i] = static_cast<std::int32_t>(i * 7 + 3);
    for (int k = 0; k < 3; ++k) velocity[3 * i + k] = 0.001 * static_cast<double>(i) - k;
  }
  const std::vector<io::AttributeValues> values = {
      {{"density", brink::io::AttributeType::float32, 1}, std::as_bytes(std::span<const float>(density))},
      {{"id", brink::io::AttributeType::int32, 1}, std::as_bytes(std::span<const std::int32_t>(id))},
      {{"velocity", brink::io::AttributeType::float64, 3}, std::as_bytes(std::span<const double>(velocity))}};
  io::set_attributes(data, values);
  return data;
}

// The 'boundary' labels of a serial .txt output as one string of 0s and 1s.
std::string label_string(const std::filesystem::path& txt) {
  std::string labels;
  for (const char c : test::slurp(txt))
    if (c == '0' || c == '1') labels += c;
  return labels;
}

// The text of the one .pvd in `dir` ("" when there is none).
std::string pvd_text(const std::filesystem::path& dir) {
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().extension() == ".pvd") return test::slurp(entry.path());
  return "";
}

// The "brink:" lines of a run's stderr (mpiexec adds its own report of the exit code).
std::string brink_lines(const std::string& err) {
  std::string lines, line;
  std::istringstream in(err);
  while (std::getline(in, line))
    if (line.rfind("brink:", 0) == 0) lines += line + "\n";
  return lines;
}

// A dense droplet (spacing 0.35, most of the particles) inside the cavity of the share frame: a
// decomposition balanced by count has to cut through it.
std::vector<double> dense_frame() {
  std::vector<double> c = test::share_frame(3);
  const std::vector<double> dense = test::lattice_ball(2.4, 0.25, 0.3, 0.0, 3);
  c.insert(c.end(), dense.begin(), dense.end());
  return c;
}

std::uint64_t busiest_owned(const std::string& out) {
  std::smatch m;
  EXPECT_TRUE(std::regex_search(out, m, std::regex("ranks, busiest ([0-9,]+) owned \\+ ([0-9,]+) ghosts")))
      << out;
  std::string digits = m[1].str();
  digits.erase(std::remove(digits.begin(), digits.end(), ','), digits.end());
  return std::stoull(digits);
}

TEST(MpiDetect, EqualsTheSerialRunBitForBit) {
  const test::Scratch dir;
  write_frame(dir, "f2.ply", test::share_frame(2), 2);
  write_frame(dir, "f3.ply", test::share_frame(3), 3);
  for (const std::string method : {"hpr", "exact"})
    for (const std::string frame : {"f2", "f3"}) {
      if (ranks() == 1 && (method != "hpr" || frame != "f3")) continue;  // one rank runs the serial path
      const std::string common = frame + ".ply --rho 1 --threads 1 --method " + method;
      ASSERT_EQ(dir.brink("detect " + common + " -o serial.txt").code, 0);
      const test::Run r = mpirun(dir, "detect " + common + " -o shared.txt");
      ASSERT_EQ(r.code, 0) << r.err;
      EXPECT_EQ(test::slurp(dir / "shared.txt"), test::slurp(dir / "serial.txt")) << method << " " << frame;
      if (ranks() > 1) {
        EXPECT_NE(r.out.find(std::to_string(ranks()) + " ranks, busiest"), std::string::npos) << r.out;
      }
    }
}

// Each rank reads its own vertex range of a binary PLY; the gathered output holds every attribute of
// every particle in input order, byte for byte what the serial run writes. A format read on rank 0
// gives the same.
TEST(MpiDetect, EachRankReadsItsShareAndEveryAttributeComesBack) {
  const test::Scratch dir;
  io::write_particles(dir / "a3.ply", attributed(3), {});
  io::write_particles(dir / "a2.ply", attributed(2, 11), {});
  for (const auto& [frame, method] : {std::pair{"a3", "hpr"}, std::pair{"a2", "exact"}})
    for (const std::string out : {"vtu", "ply"}) {
      const std::string common = std::string(frame) + ".ply --rho 1 --threads 1 --method " + method;
      ASSERT_EQ(dir.brink("detect " + common + " -o serial." + out).code, 0);
      const test::Run r = mpirun(dir, "detect " + common + " -o shared." + out);
      ASSERT_EQ(r.code, 0) << r.err;
      EXPECT_EQ(test::slurp(dir / ("shared." + out)), test::slurp(dir / ("serial." + out)))
          << frame << " " << out;
      if (ranks() > 1) {
        EXPECT_NE(r.out.find("read by each rank"), std::string::npos) << r.out;
      }
    }
  // The same particles as legacy VTK, which rank 0 reads and scatters, attributes and all.
  io::write_particles(dir / "a3.vtk", io::read_particles(dir / "a3.ply"), {});
  ASSERT_EQ(dir.brink("detect a3.vtk --rho 1 --threads 1 -o serial_vtk.vtu").code, 0);
  const test::Run r = mpirun(dir, "detect a3.vtk --rho 1 --threads 1 -o shared_vtk.vtu");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(test::slurp(dir / "shared_vtk.vtu"), test::slurp(dir / "serial_vtk.vtu"));
  if (ranks() > 1) {
    EXPECT_NE(r.out.find("read on rank 0"), std::string::npos) << r.out;
  }
}

// Each rank reads hyperslabs of a PySPH HDF5 file; a 2-D frame stored with z = 0 is made 2-D over
// all ranks, as the serial reader makes it.
TEST(MpiDetect, EachRankReadsAHyperslabOfAPysphHdf5File) {
  const test::Scratch dir;
  test::write_pysph(dir / "f3.h5", test::share_frame(3), 3);
  test::write_pysph(dir / "f2.h5", test::share_frame(2), 2);
  for (const std::string frame : {"f3", "f2"}) {
    const std::string common = "detect " + frame + ".h5 --rho 1 --threads 1";
    ASSERT_EQ(dir.brink(common + " -o serial.vtu").code, 0);
    const test::Run r = mpirun(dir, common + " -o shared.vtu");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(test::slurp(dir / "shared.vtu"), test::slurp(dir / "serial.vtu")) << frame;
    if (ranks() > 1) {
      EXPECT_NE(r.out.find("read by each rank"), std::string::npos) << r.out;
    }
  }
  EXPECT_EQ(io::read_particles(dir / "f2.h5").dim, 2);
}

// A .pvtu input of uneven pieces, three of them empty (a solver's rank may own no particles): each
// rank reads whole pieces, balanced by their bytes, and the result is the serial run's on the pieces
// joined in order.
TEST(MpiDetect, EachRankReadsWholePiecesOfAPvtu) {
  const test::Scratch dir;
  const io::ParticleData frame = attributed(3, 5);
  const std::size_t n = frame.size();
  std::filesystem::create_directories(dir / "in");
  std::vector<std::filesystem::path> pieces;
  const std::size_t cuts[] = {0, 0, n / 10, n / 3, n / 3, n / 3 + 5, 3 * n / 4, n, n};
  for (std::size_t p = 0; p + 1 < std::size(cuts); ++p) {
    std::vector<std::uint8_t> keep(n, 0);
    std::fill(keep.begin() + cuts[p], keep.begin() + cuts[p + 1], 1);
    pieces.push_back(dir / ("in/in_" + std::to_string(p) + ".vtu"));
    io::WriteOptions only;
    only.keep = keep;
    io::write_particles(pieces.back(), frame, {}, only);
  }
  io::write_pvtu_index(dir / "in.pvtu", pieces, io::piece_arrays(pieces[0], frame, {}));
  ASSERT_EQ(io::read_particles(dir / "in.pvtu").coordinates, frame.coordinates);
  for (const std::string method : {"hpr", "exact"}) {
    const std::string common = "detect in.pvtu --rho 1 --threads 1 --method " + method;
    ASSERT_EQ(dir.brink(common + " -o serial.vtu").code, 0);
    const test::Run r = mpirun(dir, common + " -o shared.vtu");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(test::slurp(dir / "shared.vtu"), test::slurp(dir / "serial.vtu")) << method;
    if (ranks() > 1) {
      EXPECT_NE(r.out.find("read by each rank"), std::string::npos) << r.out;
    }
  }
}

// Each rank reads its point range of a .vtu (one piece, raw appended arrays, as brink writes it):
// every attribute and the time come back, byte for byte the serial run's output, for a 3-D frame
// and a 2-D one stored with z = 0 (--dim 2). A compressed .vtu is read on rank 0, with the same result.
TEST(MpiDetect, EachRankReadsItsShareOfARawAppendedVtu) {
  const test::Scratch dir;
  io::ParticleData timed = attributed(3);
  timed.time = 0.75;
  io::write_particles(dir / "a3.vtu", timed, {});
  io::write_particles(dir / "a2.vtu", attributed(2, 11), {});
  io::WriteOptions zlib;
  zlib.compress = true;
  io::write_particles(dir / "z3.vtu", timed, {}, zlib);
  for (const auto& [frame, method, out] :
       {std::tuple{"a3.vtu", "hpr", "vtu"}, std::tuple{"a3.vtu", "exact", "ply"},
        std::tuple{"a2.vtu --dim 2", "exact", "vtu"}, std::tuple{"z3.vtu", "hpr", "vtu"}}) {
    const std::string common = std::string(frame) + " --rho 1 --threads 1 --method " + method;
    ASSERT_EQ(dir.brink("detect " + common + " -o serial." + out).code, 0) << frame;
    const test::Run r = mpirun(dir, "detect " + common + " -o shared." + out);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(test::slurp(dir / ("shared." + std::string(out))),
              test::slurp(dir / ("serial." + std::string(out))))
        << frame << " " << method;
    if (ranks() > 1) {
      const bool whole = std::string(frame) == "z3.vtu";
      EXPECT_NE(r.out.find(whole ? "read on rank 0" : "read by each rank"), std::string::npos)
          << frame << r.out;
    }
  }
}

// A .vtu that VTK's own writer wrote (raw appended, uncompressed, UInt32 or UInt64 size headers,
// information keys in its arrays) is read by point ranges too, with the serial run's result.
TEST(MpiDetect, EachRankReadsItsShareOfAVtuThatVtkWrote) {
  const test::Scratch dir;
  io::write_particles(dir / "brink.vtu", attributed(3, 13), {});
  for (const std::string header : {"UInt32", "UInt64"}) {
    const std::string name = "vtk_" + header + ".vtu";
    const std::string write = "cd '" + dir.path().string() +
                              "' && /usr/bin/python3 '" BRINK_SOURCE_DIR
                              "/tests/mpi/write_vtk_vtu.py' brink.vtu " +
                              name + " " + header + " 2> write.err";
    ASSERT_EQ(std::system(write.c_str()), 0) << test::slurp(dir / "write.err");
    const std::string text = test::slurp(dir / name);
    ASSERT_NE(text.find("header_type=\"" + header + "\""), std::string::npos);
    ASSERT_NE(text.find("<AppendedData encoding=\"raw\">"), std::string::npos);
    ASSERT_EQ(text.find("compressor="), std::string::npos);
    ASSERT_TRUE(io::vtk_xml_point_range_count(dir / name, {}).has_value()) << name;
    EXPECT_EQ(io::read_particles(dir / name).coordinates, io::read_particles(dir / "brink.vtu").coordinates);
    const std::string common = "detect " + name + " --rho 1 --threads 1";
    ASSERT_EQ(dir.brink(common + " -o serial.vtu").code, 0);
    const test::Run r = mpirun(dir, common + " -o shared.vtu");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(test::slurp(dir / "shared.vtu"), test::slurp(dir / "serial.vtu")) << name;
    if (ranks() > 1) {
      EXPECT_NE(r.out.find("read by each rank"), std::string::npos) << r.out;
    }
  }
}

// A 2-D frame stored as 3-D particles with one coordinate the same for every particle.
std::vector<double> embedded(const std::vector<double>& plane, int fixed_axis, double value) {
  const std::size_t n = plane.size() / 2;
  std::vector<double> c(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    int k = 0;
    for (int a = 0; a < 3; ++a) c[3 * i + a] = a == fixed_axis ? value : plane[2 * i + k++];
  }
  return c;
}

// --dim 2 with each rank reading its share: a constant z dropped (a PLY's z kept as an attribute, as
// the serial reader keeps it), a constant y or x dropped instead, for PLY, HDF5, .vtu and .pvtu
// inputs; the refusal when no coordinate is constant, and --drop-z. All as the serial run.
TEST(MpiDetect, EachRankReadsItsShareWithDim2) {
  const test::Scratch dir;
  const std::vector<double> plane = test::share_frame(2);
  write_frame(dir, "z.ply", embedded(plane, 2, 0.5), 3);
  write_frame(dir, "y.ply", embedded(plane, 1, 0.25), 3);
  test::write_pysph(dir / "z.h5", embedded(plane, 2, 1.0), 3);
  io::ParticleData x_frame;
  x_frame.coordinates = embedded(plane, 0, -2.0);
  io::write_particles(dir / "x.vtu", x_frame, {});
  const std::size_t n = x_frame.size();
  std::filesystem::create_directories(dir / "x");
  std::vector<std::filesystem::path> pieces;
  for (const auto& [begin, end] :
       {std::pair{std::size_t{0}, n / 3}, std::pair{n / 3, n / 2}, std::pair{n / 2, n}}) {
    std::vector<std::uint8_t> keep(n, 0);
    std::fill(keep.begin() + begin, keep.begin() + end, 1);
    pieces.push_back(dir / ("x/x_" + std::to_string(pieces.size()) + ".vtu"));
    io::WriteOptions only;
    only.keep = keep;
    io::write_particles(pieces.back(), x_frame, {}, only);
  }
  io::write_pvtu_index(dir / "x.pvtu", pieces, io::piece_arrays(pieces[0], x_frame, {}));
  write_frame(dir, "f3.ply", test::share_frame(3), 3);
  for (const std::string input : {"z.ply", "y.ply", "z.h5", "x.vtu", "x.pvtu", "f3.ply --drop-z"}) {
    const std::string common = "detect " + input + " --dim 2 --rho 1 --threads 1 --method exact";
    ASSERT_EQ(dir.brink(common + " -o serial.vtu").code, 0) << input;
    const test::Run r = mpirun(dir, common + " -o shared.vtu");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(test::slurp(dir / "shared.vtu"), test::slurp(dir / "serial.vtu")) << input;
    io::ReadOptions two;
    two.dim = 2;
    EXPECT_EQ(io::read_particles(dir / "shared.vtu", two).size(),
              input == "f3.ply --drop-z" ? test::share_frame(3).size() / 3 : n);
    if (ranks() > 1) {
      EXPECT_NE(r.out.find("read by each rank"), std::string::npos) << input << r.out;
    }
  }
  const std::string refused = "detect f3.ply --dim 2 --rho 1 --threads 1 -o out.vtu";
  const test::Run serial = dir.brink(refused);
  ASSERT_EQ(serial.code, 1) << serial.err;
  EXPECT_NE(serial.err.find("--dim 2 would drop z"), std::string::npos) << serial.err;
  const test::Run r = mpirun(dir, refused);
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_EQ(brink_lines(r.err), serial.err);
  EXPECT_FALSE(std::filesystem::exists(dir / "out.vtu"));
}

// One particle in a binary PLY read a share per rank: no plane (issue 27 #15: exit 0 serially, exit 1
// "planar" under mpirun -np 2), the serial run's labels, HPR and exact.
TEST(MpiDetect, OneParticleRunsAsSerially) {
  const test::Scratch dir;
  write_frame(dir, "one.ply", {1.0, 2.0, 3.0}, 3);
  ASSERT_NE(test::slurp(dir / "one.ply").find("binary_little_endian"), std::string::npos);
  for (const std::string method : {"hpr", "exact"}) {
    const std::string common = "detect one.ply --rho 1 --threads 1 --method " + method;
    const test::Run serial = dir.brink(common + " -o serial.txt");
    ASSERT_EQ(serial.code, 0) << serial.err;
    const test::Run r = mpirun(dir, common + " -o shared.txt");
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(test::slurp(dir / "shared.txt"), test::slurp(dir / "serial.txt")) << method;
  }
}

// -o OUT.pvtu: one piece per rank, OUT/OUT_<rank>_g<N>.vtu (a new generation N each run), with the owned
// particles, every attribute, 'boundary' and 'input_index'; read back by brink, by VTK's parallel reader and
// piece by piece by meshio, the labels in input order are the serial run's.
TEST(MpiDetect, WritesOnePiecePerRankUnderAPvtuIndex) {
  const test::Scratch dir;
  const io::ParticleData frame = attributed(3);
  io::write_particles(dir / "f3.ply", frame, {});
  ASSERT_EQ(dir.brink("detect f3.ply --rho 1 --threads 1 -o serial.txt").code, 0);
  const std::string serial = label_string(dir / "serial.txt");
  // A piece of an earlier run at more ranks goes; files that are not pieces stay.
  const std::string stale = "out/out_" + std::to_string(ranks()) + ".vtu";
  std::filesystem::create_directory(dir / "out");
  dir.write(stale, "stale");
  dir.write("out/out_notes.vtu", "kept");
  const test::Run r = mpirun(dir, "detect f3.ply --rho 1 --threads 1 -o out.pvtu");
  ASSERT_EQ(r.code, 0) << r.err;
  std::vector<std::filesystem::path> expected;
  for (int rank = 0; rank < ranks(); ++rank)
    expected.push_back(dir / ("out/out_" + std::to_string(rank) + "_g1.vtu"));
  EXPECT_EQ(io::pvtu_pieces(dir / "out.pvtu"), expected);
  EXPECT_FALSE(std::filesystem::exists(dir / stale));
  EXPECT_TRUE(std::filesystem::exists(dir / "out/out_notes.vtu"));

  const io::ParticleData back = io::read_particles(dir / "out.pvtu");
  ASSERT_EQ(back.size(), frame.size());
  const std::vector<io::AttributeValues> values = io::attribute_values(back);
  const auto find = [&](const std::string& name) {
    for (const auto& v : values)
      if (v.info.name == name) return v;
    ADD_FAILURE() << "no attribute " << name;
    return values.front();
  };
  const io::AttributeValues index = find("input_index"), boundary = find("boundary"), id = find("id");
  ASSERT_EQ(index.info.type, brink::io::AttributeType::uint64);
  std::string labels(frame.size(), '?');
  std::vector<std::uint8_t> seen(frame.size(), 0);
  for (std::size_t i = 0; i < back.size(); ++i) {
    std::uint64_t at = 0;
    std::int32_t particle_id = 0;
    std::memcpy(&at, index.bytes.data() + 8 * i, 8);
    std::memcpy(&particle_id, id.bytes.data() + 4 * i, 4);
    ASSERT_LT(at, frame.size());
    EXPECT_EQ(seen[at]++, 0);
    labels[at] = static_cast<char>('0' + static_cast<int>(boundary.bytes[i]));
    EXPECT_EQ(particle_id, static_cast<std::int32_t>(at * 7 + 3));  // the attribute came with its particle
    for (int k = 0; k < 3; ++k) EXPECT_EQ(back.coordinates[3 * i + k], frame.coordinates[3 * at + k]);
  }
  EXPECT_EQ(labels, serial);

  const std::string readers = "cd '" + dir.path().string() +
                              "' && /usr/bin/python3 '" BRINK_SOURCE_DIR
                              "/tests/mpi/read_pvtu.py' out.pvtu > readers.txt 2> readers.err";
  ASSERT_EQ(std::system(readers.c_str()), 0) << test::slurp(dir / "readers.err");
  EXPECT_EQ(test::slurp(dir / "readers.txt"), "vtk " + serial + "\nmeshio " + serial + "\n");

  // The pieces as input again: their input_index is replaced by the index into this input.
  ASSERT_EQ(dir.brink("detect out.pvtu --rho 1 --threads 1 -o again_serial.txt").code, 0);
  const test::Run again = mpirun(dir, "detect out.pvtu --rho 1 --threads 1 -o again.pvtu");
  ASSERT_EQ(again.code, 0) << again.err;
  const std::string index_text = test::slurp(dir / "again.pvtu");
  EXPECT_EQ(index_text.find("Name=\"input_index\""), index_text.rfind("Name=\"input_index\"")) << index_text;
  const std::string reread = "cd '" + dir.path().string() +
                             "' && /usr/bin/python3 '" BRINK_SOURCE_DIR
                             "/tests/mpi/read_pvtu.py' again.pvtu > again.txt 2> again.err";
  ASSERT_EQ(std::system(reread.c_str()), 0) << test::slurp(dir / "again.err");
  const std::string again_serial = label_string(dir / "again_serial.txt");
  EXPECT_EQ(test::slurp(dir / "again.txt"), "vtk " + again_serial + "\nmeshio " + again_serial + "\n");
}

// A piece that cannot be written (a folder is in its way) ends every rank with one message and
// leaves neither the index nor any other rank's piece.
TEST(MpiDetect, APieceThatCannotBeWrittenLeavesNoIndexAndNoPieces) {
  const test::Scratch dir;
  write_frame(dir, "f3.ply", test::share_frame(3), 3);
  const std::string blocked = "out/out_" + std::to_string(ranks() - 1) + "_g1.vtu";
  std::filesystem::create_directories(dir / blocked);
  const test::Run r = mpirun(dir, "detect f3.ply --rho 1 --threads 1 -o out.pvtu");
  EXPECT_EQ(r.code, 1) << r.err;
  const std::size_t first = r.err.find("brink: error:");
  ASSERT_NE(first, std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("brink: error:", first + 1), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(blocked), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out.pvtu"));
  std::vector<std::string> left;
  for (const auto& entry : std::filesystem::directory_iterator(dir / "out"))
    left.push_back(entry.path().filename().string());
  EXPECT_EQ(left, std::vector<std::string>{std::filesystem::path(blocked).filename().string()});
}

// A bad vertex (PLY) or point (.vtu) in the last rank's share, a truncated PLY and a .pvtu with a missing
// piece: every rank ends with one message, the serial run's, naming the file and the place.
TEST(MpiDetect, ABadShareOnAnyRankEndsEveryRankWithTheSerialMessage) {
  const test::Scratch dir;
  io::ParticleData bad = attributed(3);
  const std::size_t last = bad.size() - 3;
  bad.coordinates[3 * last + 1] = std::nan("");
  io::write_particles(dir / "bad.ply", bad, {});
  io::write_particles(dir / "bad.vtu", bad, {});
  io::write_particles(dir / "good.ply", attributed(3), {});
  const std::string full = test::slurp(dir / "good.ply");
  dir.write("short.ply", full.substr(0, full.size() - 1000));
  std::filesystem::create_directories(dir / "gone");
  io::write_particles(dir / "gone/gone_0.vtu", attributed(3), {});
  io::write_pvtu_index(dir / "gone.pvtu",
                       std::vector<std::filesystem::path>{dir / "gone/gone_0.vtu", dir / "gone/gone_1.vtu"},
                       io::piece_arrays(dir / "gone/gone_0.vtu", attributed(3), {}));
  for (const auto& [input, named] :
       {std::pair{"bad.ply", "bad.ply: vertex "}, std::pair{"bad.vtu", "bad.vtu: line "},
        std::pair{"short.ply", "short.ply: vertex "},
        std::pair{"gone.pvtu", "gone/gone_1.vtu: cannot open"}}) {
    const std::string args = std::string("detect ") + input + " --rho 1 --threads 1 -o out.vtu";
    const test::Run serial = dir.brink(args);
    ASSERT_EQ(serial.code, 1) << serial.err;
    const test::Run r = mpirun(dir, args);
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_EQ(brink_lines(r.err), serial.err) << input;
    EXPECT_NE(r.err.find(named), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out.vtu")) << input;
  }
  EXPECT_NE(dir.brink("detect bad.ply --rho 1 -o out.vtu")
                .err.find("vertex " + std::to_string(last) + ": y is nan"),
            std::string::npos);
  EXPECT_NE(
      dir.brink("detect bad.vtu --rho 1 -o out.vtu").err.find("point " + std::to_string(last) + ": y is nan"),
      std::string::npos);
}

TEST(MpiDetect, ACutThroughADenseDropletChangesNothing) {
  const test::Scratch dir;
  const std::vector<double> c = dense_frame();
  const std::size_t n = c.size() / 3, dense = test::lattice_ball(2.4, 0.25, 0.3, 0.0, 3).size() / 3;
  ASSERT_GT(2 * dense, n);  // the droplet holds most particles: every balanced cut crosses it
  write_frame(dir, "dense.ply", c, 3);
  for (const std::string method : {"hpr", "exact"}) {
    const std::string common = "dense.ply --rho 0.5 --threads 1 --method " + method;
    ASSERT_EQ(dir.brink("detect " + common + " -o serial.ply").code, 0);
    const test::Run r = mpirun(dir, "detect " + common + " -o shared.ply");
    ASSERT_EQ(r.code, 0) << r.err;
    const io::ParticleData serial = io::read_particles(dir / "serial.ply");
    const io::ParticleData shared = io::read_particles(dir / "shared.ply");
    ASSERT_EQ(shared.coordinates, serial.coordinates);
    EXPECT_EQ(test::slurp(dir / "shared.ply"), test::slurp(dir / "serial.ply")) << method;
    // Balanced up to a slab of cells (about a third of a share here).
    if (ranks() > 1) {
      EXPECT_LT(busiest_owned(r.out), n * 3 / (2 * ranks())) << r.out;
    }
  }
}

TEST(MpiDetect, FarmsFramesToTheRanks) {
  const test::Scratch dir;
  std::string list;
  for (int f = 0; f < 5; ++f) {
    write_frame(dir, "frame" + std::to_string(f) + ".ply", test::share_frame(f % 2 ? 2 : 3, 10 + f),
                f % 2 ? 2 : 3);
    list += " frame" + std::to_string(f) + ".ply";
  }
  ASSERT_EQ(dir.brink("detect" + list + " --rho 1 --threads 1 --output-dir serial --output-format txt").code,
            0);
  const test::Run r =
      mpirun(dir, "detect" + list + " --rho 1 --threads 1 --output-dir farm --output-format txt");
  ASSERT_EQ(r.code, 0) << r.err;
  for (int f = 0; f < 5; ++f) {
    const std::string name = "frame" + std::to_string(f) + ".txt";
    EXPECT_EQ(test::slurp(dir / ("farm/" + name)), test::slurp(dir / ("serial/" + name))) << name;
    EXPECT_NE(r.out.find("frame" + std::to_string(f) + ".ply: "), std::string::npos)
        << r.out;  // one line each
  }
}

TEST(MpiDetect, FarmsReconstructToo) {
  const test::Scratch dir;
  std::string list;
  for (int f = 0; f < 3; ++f) {
    write_frame(dir, "disk" + std::to_string(f) + ".ply", test::share_frame(2, 20 + f), 2);
    list += " disk" + std::to_string(f) + ".ply";
  }
  const std::string common = "reconstruct" + list + " --rho 1 --threads 1 --output-format svg --output-dir ";
  ASSERT_EQ(dir.brink(common + "serial").code, 0);
  const test::Run r = mpirun(dir, common + "farm");
  ASSERT_EQ(r.code, 0) << r.err;
  for (int f = 0; f < 3; ++f) {
    const std::string name = "disk" + std::to_string(f) + ".svg";
    EXPECT_EQ(test::slurp(dir / ("farm/" + name)), test::slurp(dir / ("serial/" + name))) << name;
    EXPECT_FALSE(test::slurp(dir / ("farm/" + name)).empty());
  }
}

// Every rank expands a pattern with gaps; the note saying so is printed once, not once per rank.
TEST(MpiDetect, TheGapNoteIsPrintedOnce) {
  const test::Scratch dir;
  for (const int f : {0, 100, 200})
    write_frame(dir, "step_" + std::to_string(f) + ".ply", test::share_frame(3, 30 + f / 100), 3);
  const test::Run r =
      mpirun(dir, "detect 'step_{}.ply' --rho 1 --threads 1 --output-dir out --output-format txt");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string note = "numbers missing in 2 gaps (skipped)";
  const std::size_t first = r.err.find(note);
  ASSERT_NE(first, std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(note, first + 1), std::string::npos) << r.err;
}

int pvd_count(const std::filesystem::path& dir) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    count += entry.path().extension() == ".pvd";
  return count;
}

// main's detect options under mpirun: --rho auto, --times and --compress on a shared frame; a farm of
// .vtu outputs writes the frames and the serial run's .pvd; with --keep-going a bad frame is
// reported, the others done and listed in the .pvd, and the run ends with the serial total line and
// exit 1.
TEST(MpiDetect, SerialOptionsReachTheSharedFrameAndTheFarm) {
  const test::Scratch dir;
  write_frame(dir, "f3.ply", test::share_frame(3), 3);
  const std::string one = "detect f3.ply --rho auto --times 0.5 --compress --threads 1";
  ASSERT_EQ(dir.brink(one + " -o serial.vtu").code, 0);
  const test::Run shared = mpirun(dir, one + " -o shared.vtu");
  ASSERT_EQ(shared.code, 0) << shared.err;
  EXPECT_EQ(test::slurp(dir / "shared.vtu"), test::slurp(dir / "serial.vtu"));

  write_frame(dir, "f2.ply", test::share_frame(2), 2);
  const std::string many =
      "detect f2.ply f3.ply --rho 1 --threads 1 --times 0.25,0.5 --output-format vtu --output-dir ";
  ASSERT_EQ(dir.brink(many + "serial").code, 0);
  ASSERT_EQ(pvd_count(dir / "serial"), 1);
  const test::Run farm = mpirun(dir, many + "farm");
  ASSERT_EQ(farm.code, 0) << farm.err;
  for (const std::string name : {"f2.vtu", "f3.vtu"})
    EXPECT_EQ(test::slurp(dir / ("farm/" + name)), test::slurp(dir / ("serial/" + name))) << name;
  EXPECT_EQ(pvd_text(dir / "farm"), pvd_text(dir / "serial"));
  EXPECT_NE(pvd_text(dir / "farm").find("timestep=\"0.5\" group=\"\" part=\"0\" file=\"f3.vtu\""),
            std::string::npos)
      << pvd_text(dir / "farm");

  dir.write("bad.xyz", "0 0 0\n1 nan 0\n2 0 0\n");
  const std::string kept =
      "detect f2.ply bad.xyz f3.ply --rho 1 --threads 1 --output-format vtu --keep-going --output-dir ";
  const test::Run serial_kept = dir.brink(kept + "serial_kept");
  ASSERT_EQ(serial_kept.code, 1) << serial_kept.err;
  const test::Run farm_kept = mpirun(dir, kept + "farm_kept");
  EXPECT_EQ(farm_kept.code, 1) << farm_kept.err;
  EXPECT_NE(farm_kept.err.find("bad.xyz: line 2"), std::string::npos) << farm_kept.err;
  EXPECT_NE(farm_kept.err.find("(--keep-going: next frame)"), std::string::npos) << farm_kept.err;
  EXPECT_NE(farm_kept.err.find("1 of 3 frames failed: bad.xyz"), std::string::npos) << farm_kept.err;
  EXPECT_NE(farm_kept.out.find("total: 2 frames, "), std::string::npos) << farm_kept.out;
  EXPECT_NE(farm_kept.out.find(", 1 failed"), std::string::npos) << farm_kept.out;
  for (const std::string name : {"f2.vtu", "f3.vtu"})
    EXPECT_EQ(test::slurp(dir / ("farm_kept/" + name)), test::slurp(dir / ("serial_kept/" + name))) << name;
  EXPECT_FALSE(std::filesystem::exists(dir / "farm_kept/bad.vtu"));
  // The serial batch too lists the frames that succeeded.
  const std::string pvd = pvd_text(dir / "serial_kept");
  EXPECT_NE(pvd.find("f2.vtu"), std::string::npos) << pvd;
  EXPECT_NE(pvd.find("f3.vtu"), std::string::npos) << pvd;
  EXPECT_EQ(pvd.find("bad.vtu"), std::string::npos) << pvd;
  EXPECT_EQ(pvd_text(dir / "farm_kept"), pvd);
}

TEST(MpiDetect, ABadInputEndsEveryRankWithOneMessage) {
  const test::Scratch dir;
  dir.write("bad.xyz", "0 0 0\n1 nan 0\n2 0 0\n");
  write_frame(dir, "good.ply", test::share_frame(2), 2);
  for (const std::string args :
       {"detect bad.xyz -o out.txt --rho 1", "detect good.ply bad.xyz --output-dir out --rho 1",
        "detect good.ply -o out.txt --rho 1 --method muller"}) {
    if (ranks() == 1 && args.find("muller") != std::string::npos) continue;  // one rank runs it serially
    const test::Run r = mpirun(dir, args);
    EXPECT_EQ(r.code, 1) << args << "\n" << r.err;
    const std::size_t first = r.err.find("brink: error:");
    ASSERT_NE(first, std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("brink: error:", first + 1), std::string::npos) << "more than one message:\n"
                                                                         << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "out.txt")) << args;
  }
}

}  // namespace
}  // namespace brink
