// Implemented in this header alone (types).
// What detect_boundary() returns.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace brink {

// Where a viewpoint came from (paper, Sec. 3.1).
enum class ViewpointKind : std::uint8_t {
  empty_cell = 0,  // centre of an empty grid cell next to a full one
  cavity = 1,      // V_i = p_i + rho * delta_i / |delta_i| inside a cell surrounded by full cells (Eq. 3)
};

struct Viewpoint {
  std::array<double, 3> position{};  // in the data's coordinates; z = 0 for 2D data
  ViewpointKind kind = ViewpointKind::empty_cell;
};

// Wall-clock seconds spent in each stage.
struct StageSeconds {
  double grid = 0.0;
  double viewpoints = 0.0;
  double visibility = 0.0;
  double total = 0.0;
};

struct DetectResult {
  // One flag per input particle, in input order: 1 = boundary, 0 = interior.
  std::vector<std::uint8_t> is_boundary;
  // The viewpoints used (empty when DetectOptions::keep_viewpoints is false).
  std::vector<Viewpoint> viewpoints;

  std::size_t particle_count = 0;
  std::size_t boundary_count = 0;
  std::size_t empty_cell_viewpoint_count = 0;
  std::size_t cavity_viewpoint_count = 0;
  std::size_t full_cell_count = 0;
  // Sum over viewpoints of the particles handed to the hull (the paper's k, summed).
  std::size_t hull_input_count = 0;
  StageSeconds seconds;

  std::size_t viewpoint_count() const { return empty_cell_viewpoint_count + cavity_viewpoint_count; }
};

}  // namespace brink
