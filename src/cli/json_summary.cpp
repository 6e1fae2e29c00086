#include "cli/json_summary.hpp"

#include <fmt/format.h>

#include <cmath>

namespace brink::cli {

namespace {

// The length of the well-formed UTF-8 sequence at `text[at]` (a byte >= 0x80), 0 when it is not one.
std::size_t utf8_length(std::string_view text, std::size_t at) {
  const auto u = static_cast<unsigned char>(text[at]);
  const std::size_t n = u >= 0xC2 && u <= 0xDF   ? 2
                        : u >= 0xE0 && u <= 0xEF ? 3
                        : u >= 0xF0 && u <= 0xF4 ? 4
                                                 : 0;
  if (n == 0 || at + n > text.size()) return 0;
  for (std::size_t k = 1; k < n; ++k)
    if ((static_cast<unsigned char>(text[at + k]) & 0xC0) != 0x80) return 0;
  return n;
}

}  // namespace

std::string json_string(std::string_view text) {
  std::string out = "\"";
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (u < 0x20) {
      out += fmt::format("\\u{:04x}", u);
    } else if (u < 0x80) {
      out += c;
    } else if (const std::size_t n = utf8_length(text, i); n > 0) {
      out.append(text.substr(i, n));  // JSON text is UTF-8
      i += n - 1;
    } else {
      out += "\\ufffd";  // a byte of a file name that is not UTF-8: JSON cannot carry it
    }
  }
  return out + "\"";
}

void JsonObject::key(std::string_view name) {
  if (!body_.empty()) body_ += ", ";
  body_ += json_string(name) + ": ";
}

JsonObject& JsonObject::add(std::string_view name, std::string_view value) {
  key(name);
  body_ += json_string(value);
  return *this;
}

JsonObject& JsonObject::add(std::string_view name, double value) {
  key(name);
  // Shortest round-trip form; JSON has no NaN or infinity.
  body_ += std::isfinite(value) ? fmt::format("{}", value) : "null";
  return *this;
}

JsonObject& JsonObject::add(std::string_view name, std::size_t value) {
  key(name);
  body_ += fmt::format("{}", value);
  return *this;
}

JsonObject& JsonObject::add(std::string_view name, long long value) {
  key(name);
  body_ += fmt::format("{}", value);
  return *this;
}

JsonObject& JsonObject::add(std::string_view name, bool value) {
  key(name);
  body_ += value ? "true" : "false";
  return *this;
}

JsonObject& JsonObject::add(std::string_view name, const JsonObject& value) {
  key(name);
  body_ += value.str();
  return *this;
}

JsonObject detect_frame_json(const std::string& file, const MethodResult& result, double rho,
                             const std::string& output) {
  JsonObject stages;
  for (const StageTime& s : result.stages) stages.add(s.name, s.seconds);
  JsonObject o;
  o.add("kind", "frame")
      .add("file", file)
      .add("particles", result.particle_count)
      .add("boundary", result.boundary_count)
      .add("rho", rho)
      .add("method", method_name(result.method))
      .add("viewpoints", result.viewpoint_count)
      .add("cavity_viewpoints", result.cavity_viewpoint_count)
      .add("seconds", result.seconds)
      .add("stages", stages)
      .add("output", output);
  return o;
}

JsonObject mesh_json(const MeshTopology& t) {
  JsonObject o;
  o.add("triangles", t.triangles)
      .add("vertices", t.vertices)
      .add("components", t.components)
      .add("volume", t.volume)
      .add("area", t.area)
      .add("closed", t.closed())
      .add("manifold", t.manifold())
      .add("min_angle_degrees", t.min_angle_degrees)
      .add("shortest_edge_ratio", t.shortest_edge_ratio)
      .add("zero_area_triangles", t.zero_area_triangles)
      .add("near_degenerate_triangles", t.near_degenerate_triangles);
  if (t.self_intersecting_pairs >= 0)
    o.add("self_intersecting_pairs", t.self_intersecting_pairs);
  else
    o.add("self_intersecting_pairs", std::nan(""));  // null: not checked
  return o;
}

JsonObject surface_frame_json(const std::string& file, std::size_t particles, std::size_t boundary,
                              double rho, std::string_view method, double seconds,
                              const std::string& output) {
  JsonObject o;
  o.add("kind", "frame")
      .add("file", file)
      .add("particles", particles)
      .add("boundary", boundary)
      .add("rho", rho)
      .add("method", method)
      .add("seconds", seconds)
      .add("output", output);
  return o;
}

JsonObject curves_json(const CurveSet& c) {
  std::size_t holes = 0;
  for (const Curve& curve : c.curves) holes += curve.is_hole();
  JsonObject o;
  o.add("count", c.curves.size()).add("holes", holes).add("area", c.area()).add("offset", c.offset);
  return o;
}

JsonObject stages_json(std::span<const StageTime> stages) {
  JsonObject o;
  for (const StageTime& s : stages) o.add(s.name, s.seconds);
  return o;
}

std::string error_json(const std::string& file, const std::string& message) {
  return JsonObject().add("kind", "error").add("file", file).add("error", message).str();
}

std::string total_json(std::size_t frames, std::size_t failed, std::size_t particles, std::size_t boundary,
                       double seconds) {
  return JsonObject()
      .add("kind", "total")
      .add("frames", frames)
      .add("failed", failed)
      .add("particles", particles)
      .add("boundary", boundary)
      .add("seconds", seconds)
      .str();
}

}  // namespace brink::cli
