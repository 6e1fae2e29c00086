// Curve sets as legacy VTK (ASCII), written atomically.
#include <fmt/format.h>

#include <cstddef>
#include <string>

#include "brink/curve.hpp"
#include "io/core/atomic_file.hpp"
#include "io/core/curve_points.hpp"

namespace brink {

// UNSTRUCTURED_GRID of LINE cells (VTK_LINE = 3), one per segment, each curve closed by a segment
// from its last point back to its first: meshio reads no legacy POLYDATA and no POLY_LINE cells, VTK
// and ParaView read this too. Cell data say which curve a segment belongs to ("curve", from 0), its
// signed area and whether it is a hole.
void write_curves_vtk(const CurveSet& set, const std::filesystem::path& path) {
  io::AtomicFile file(path);
  const std::size_t n = set.point_count();
  std::string s = fmt::format(
      "# vtk DataFile Version 4.2\nbrink curves\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS {} double\n", n);
  for (const Curve& c : set.curves)
    for (const auto& p : c.points) s += fmt::format("{} {} 0\n", p[0], p[1]);
  std::size_t segments = 0;
  for (const Curve& c : set.curves) segments += c.points.size() < 2 ? 0 : c.points.size();
  s += fmt::format("CELLS {} {}\n", segments, 3 * segments);
  std::string curve, area, hole;
  std::size_t index = 0;
  io::for_each_closed_line(set, [&](const Curve& c, std::size_t first) {
    const std::size_t k = c.points.size();
    for (std::size_t i = 0; k >= 2 && i < k; ++i) {
      s += fmt::format("2 {} {}\n", first + i, first + (i + 1) % k);
      curve += fmt::format("{}\n", index);
      area += fmt::format("{}\n", c.signed_area);
      hole += c.is_hole() ? "1\n" : "0\n";
    }
    ++index;
  });
  s += fmt::format("CELL_TYPES {}\n", segments);
  for (std::size_t i = 0; i < segments; ++i) s += "3\n";
  s += fmt::format("CELL_DATA {}\nSCALARS area double 1\nLOOKUP_TABLE default\n", segments) + area;
  // A second SCALARS block is read only with ReadAllScalars on; a FIELD array always is.
  s += fmt::format("FIELD FieldData 2\ncurve 1 {} int\n", segments) + curve;
  s += fmt::format("hole 1 {} unsigned_char\n", segments) + hole;
  file.append(s);
  file.commit();
}

}  // namespace brink
