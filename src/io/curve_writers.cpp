// VTK (legacy and XML) and SVG output of curve sets, written atomically.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "brink/curve.hpp"
#include "brink/error.hpp"
#include "brink/formats.hpp"
#include "io/atomic_file.hpp"

namespace brink {
namespace {

// Every point once, each curve closed by repeating its first point's id.
template <class Emit>
void for_each_closed_line(const CurveSet& set, Emit&& emit) {
  std::size_t first = 0;
  for (const Curve& c : set.curves) {
    emit(c, first);
    first += c.points.size();
  }
}

}  // namespace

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
  for_each_closed_line(set, [&](const Curve& c, std::size_t first) {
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
  for_each_closed_line(set, [&](const Curve& c, std::size_t first) {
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

void write_curves_svg(const CurveSet& set, const std::filesystem::path& path, const SvgOptions& o) {
  if (o.coordinates.size() % 2 != 0)
    throw InputError(fmt::format("svg: {} particle coordinates are not 2D points", o.coordinates.size()));
  const std::size_t particles = o.coordinates.size() / 2;
  if (!o.is_boundary.empty() && o.is_boundary.size() != particles)
    throw InputError(fmt::format("svg: {} boundary flags for {} particles", o.is_boundary.size(), particles));
  if (!(o.width_px > 0.0 && std::isfinite(o.width_px)))
    throw InputError(fmt::format("svg: width_px must be > 0 (got {})", o.width_px));
  double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
  auto extend = [&](double x, double y) {
    lo[0] = std::min(lo[0], x), lo[1] = std::min(lo[1], y);
    hi[0] = std::max(hi[0], x), hi[1] = std::max(hi[1], y);
  };
  for (const Curve& c : set.curves)
    for (const auto& p : c.points) extend(p[0], p[1]);
  for (std::size_t i = 0; i < particles; ++i) extend(o.coordinates[2 * i], o.coordinates[2 * i + 1]);
  if (!(hi[0] >= lo[0])) lo[0] = lo[1] = 0.0, hi[0] = hi[1] = 1.0;  // nothing to draw
  const double extent = std::max({hi[0] - lo[0], hi[1] - lo[1], 1e-300});
  const double margin = 0.03 * extent;
  const double scale = o.width_px / (hi[0] - lo[0] + 2.0 * margin + (hi[0] == lo[0] ? extent : 0.0));
  const double height = (hi[1] - lo[1] + 2.0 * margin) * scale;
  // y up: the data's top edge at the picture's top.
  auto X = [&](double x) { return (x - lo[0] + margin) * scale; };
  auto Y = [&](double y) { return (hi[1] - y + margin) * scale; };

  io::AtomicFile file(path);
  std::string s = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
      "width=\"{:.0f}\" "
      "height=\"{:.0f}\" viewBox=\"0 0 {:.3f} {:.3f}\">\n<rect width=\"100%\" height=\"100%\" "
      "fill=\"white\"/>\n",
      o.width_px, height, o.width_px, height);
  const double radius =
      std::clamp(0.3 * (std::isfinite(set.spacing) ? set.spacing : 4.0 * set.cell_size) * scale, 0.5, 4.0);
  for (std::size_t i = 0; i < particles; ++i) {
    const bool b = !o.is_boundary.empty() && o.is_boundary[i];
    s += fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"{:.2f}\" fill=\"{}\"/>\n",
                     X(o.coordinates[2 * i]), Y(o.coordinates[2 * i + 1]), radius, b ? "#d62728" : "#999999");
  }
  s += "<path fill=\"#1f77b4\" fill-opacity=\"0.25\" fill-rule=\"evenodd\" stroke=\"black\" "
       "stroke-width=\"1\" d=\"";
  for (const Curve& c : set.curves) {
    for (std::size_t k = 0; k < c.points.size(); ++k)
      s += fmt::format("{}{:.2f},{:.2f}", k == 0 ? "M" : " L", X(c.points[k][0]), Y(c.points[k][1]));
    s += " Z ";
  }
  s += "\"/>\n</svg>\n";
  file.append(s);
  file.commit();
}

void write_curves(const CurveSet& set, const std::filesystem::path& path, const SvgOptions& svg) {
  const io::FileFormat* f = io::format_of(path);
  const std::string_view format = f ? f->curves_as : std::string_view();
  if (format == "vtk") return write_curves_vtk(set, path);
  if (format == "vtp") return write_curves_vtp(set, path);
  if (format == "svg") return write_curves_svg(set, path, svg);
  throw InputError(fmt::format("{}: unknown curve format '{}' (use {})", path.string(),
                               io::lower_extension(path),
                               io::extensions_for(&io::FileFormat::curves_as, ", ")));
}

}  // namespace brink
