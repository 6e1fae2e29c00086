// Curve sets as an SVG picture with the particles as dots (boundary ones red), written atomically.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "brink/curve.hpp"
#include "brink/error.hpp"
#include "io/core/atomic_file.hpp"

namespace brink {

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

}  // namespace brink
