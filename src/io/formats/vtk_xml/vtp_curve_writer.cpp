// Curve sets as VTK XML PolyData (.vtp, ASCII), written atomically.
#include <fmt/format.h>

#include <cstddef>
#include <string>

#include "brink/curve.hpp"
#include "io/core/atomic_file.hpp"
#include "io/core/curve_points.hpp"

namespace brink {

void write_curves_vtp(const CurveSet& set, const std::filesystem::path& path) {
  io::AtomicFile file(path);
  const std::size_t n = set.point_count(), m = set.curves.size();
  std::string s = fmt::format(
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n<PolyData>\n<Piece NumberOfPoints=\"{}\" NumberOfVerts=\"0\" "
      "NumberOfLines=\"{}\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n<Points>\n"
      "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n",
      n, m);
  for (const Curve& c : set.curves)
    for (const auto& p : c.points) s += fmt::format("{} {} 0\n", p[0], p[1]);
  s +=
      "</DataArray>\n</Points>\n<Lines>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  std::string offsets;
  std::size_t end = 0;
  io::for_each_closed_line(set, [&](const Curve& c, std::size_t first) {
    for (std::size_t k = 0; k < c.points.size(); ++k) s += fmt::format("{} ", first + k);
    s += fmt::format("{}\n", first);
    end += c.points.size() + 1;
    offsets += fmt::format("{}\n", end);
  });
  s += "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n" + offsets;
  s += "</DataArray>\n</Lines>\n<CellData Scalars=\"area\">\n"
       "<DataArray type=\"Float64\" Name=\"area\" format=\"ascii\">\n";
  for (const Curve& c : set.curves) s += fmt::format("{}\n", c.signed_area);
  s += "</DataArray>\n<DataArray type=\"UInt8\" Name=\"hole\" format=\"ascii\">\n";
  for (const Curve& c : set.curves) s += c.is_hole() ? "1\n" : "0\n";
  s += "</DataArray>\n</CellData>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  file.append(s);
  file.commit();
}

}  // namespace brink
