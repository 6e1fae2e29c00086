// --json for detect and reconstruct: one JSON object per line on stdout, for scripts (jq, pandas).
// A frame gives {"kind": "frame", "file": ..., ...}, a failed frame {"kind": "error", "file": ...,
// "error": ...}, a batch ends with {"kind": "total", "frames": ...}. The keys follow eval's and
// compare's --json ("method", "particles", "seconds"); counts are integers, lengths and times numbers.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>

#include "brink/curve.hpp"
#include "brink/method.hpp"
#include "brink/surface.hpp"

namespace brink::cli {

// A JSON object built key by key, in the order added; strings escaped, non-finite numbers null.
class JsonObject {
 public:
  JsonObject& add(std::string_view key, std::string_view value);
  JsonObject& add(std::string_view key, const char* value) { return add(key, std::string_view(value)); }
  JsonObject& add(std::string_view key, double value);
  JsonObject& add(std::string_view key, std::size_t value);
  JsonObject& add(std::string_view key, long long value);
  JsonObject& add(std::string_view key, int value) { return add(key, static_cast<long long>(value)); }
  JsonObject& add(std::string_view key, bool value);
  JsonObject& add(std::string_view key, const JsonObject& value);  // nested
  std::string str() const { return "{" + body_ + "}"; }

 private:
  void key(std::string_view name);
  std::string body_;
};

// `text` as a JSON string literal, quotes included.
std::string json_string(std::string_view text);

// A detected frame: file, particles, boundary, rho, method, viewpoints, cavity_viewpoints, seconds,
// stages (name -> seconds) and output.
JsonObject detect_frame_json(const std::string& file, const MethodResult& result, double rho,
                             const std::string& output);

// A 3-D mesh: its counts (triangles, vertices, components, volume, area, closed, manifold) and quality
// (min_angle_degrees, shortest_edge_ratio, zero_area_triangles, near_degenerate_triangles,
// self_intersecting_pairs, null when not checked), as "mesh".
JsonObject mesh_json(const MeshTopology& t);

// A reconstructed frame's head: kind, file, particles, boundary, rho, method (the detector, or
// "colorfield"), seconds, output; the caller adds "stages" and "mesh" or "curves".
JsonObject surface_frame_json(const std::string& file, std::size_t particles, std::size_t boundary,
                              double rho, std::string_view method, double seconds, const std::string& output);

// 2-D curves: count, holes, area, offset, as "curves".
JsonObject curves_json(const CurveSet& c);

// Stage name -> seconds, in order, as "stages".
JsonObject stages_json(std::span<const StageTime> stages);

// The error object of a frame that failed: {"kind": "error", "file": ..., "error": message}.
std::string error_json(const std::string& file, const std::string& message);

// The batch's last line: frames done, failed, particles, boundary, seconds.
std::string total_json(std::size_t frames, std::size_t failed, std::size_t particles, std::size_t boundary,
                       double seconds);

}  // namespace brink::cli
