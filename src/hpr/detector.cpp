// The pipeline of Algorithm 1: grid -> viewpoints -> visibility -> union of visible particles.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "brink/detect.hpp"
#include "brink/error.hpp"
#include "hpr/detector_core.hpp"
#include "hpr/viewpoints.hpp"
#include "hpr/visibility.hpp"
#include "spatial/grid.hpp"
#include "spatial/grid_frame.hpp"
#include "validation/team.hpp"

namespace brink {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Everything one dimension needs between frames.
template <int D>
struct Pipeline {
  SparseGrid<D> grid;  // reads the coordinates in place: the grid's sorted copy is the only one
  std::vector<std::uint8_t> duplicate_of_previous;
  ViewpointSet<D> viewpoints;
  std::vector<std::uint8_t> slot_flags;

  // `frame_lower`: the lower corner of the frame these particles are a share of (null: their own).
  void run(const ValidatedPoints& points, const DetectOptions& options, int threads,
           const std::array<double, 3>* frame_lower, DetectResult& result) {
    const auto start = Clock::now();
    const std::size_t n = points.size();
    const std::int64_t count = static_cast<std::int64_t>(n);
    Vec<D> lo = points.lower<D>();
    if (frame_lower) lo = checked_frame_lower<D>("hpr", *frame_lower, lo);
    // One padding cell below the bounding box; the grid is sparse, so padding costs nothing.
    const GridFrame<D> frame = hpr_grid_frame<D>(lo, options.rho);
    const Vec<D>& origin = frame.origin;
    grid.build(points.coordinates(), origin, frame.cell, threads);
    duplicate_of_previous.resize(n);
#pragma omp parallel for num_threads(threads) schedule(static)
    for (std::int64_t s = 0; s < count; ++s)
      duplicate_of_previous[s] = s > 0 && grid.local_point(s) == grid.local_point(s - 1);
    result.full_cell_count = grid.cell_count();
    result.seconds.grid = seconds_since(start);

    const auto placed = Clock::now();
    place_viewpoints<D>(grid, duplicate_of_previous, options, threads, viewpoints);
    result.seconds.viewpoints = seconds_since(placed);
    result.empty_cell_viewpoint_count = viewpoints.empty_cell_count;
    result.cavity_viewpoint_count = viewpoints.cavity_count;

    const auto seen = Clock::now();
    result.hull_input_count =
        mark_visible<D>(grid, duplicate_of_previous, viewpoints, options, threads, slot_flags);
    // A duplicate takes the flag of the twin that stood for it (the previous slot).
    // Runs of twins are short and never cross a cell, so they are resolved cell by cell.
    result.is_boundary.resize(n);
    const std::int64_t cells = static_cast<std::int64_t>(grid.cell_count());
#pragma omp parallel for num_threads(threads) schedule(static)
    for (std::int64_t c = 0; c < cells; ++c)
      for (std::uint32_t s = grid.cell_begin(c); s < grid.cell_end(c); ++s) {
        if (duplicate_of_previous[s]) slot_flags[s] = slot_flags[s - 1];
        result.is_boundary[grid.input_index(s)] = slot_flags[s];
      }
    result.seconds.visibility = seconds_since(seen);
    result.boundary_count =
        static_cast<std::size_t>(std::count(result.is_boundary.begin(), result.is_boundary.end(), 1));

    result.viewpoints.clear();
    if (options.keep_viewpoints) {
      result.viewpoints.reserve(viewpoints.local_positions.size());
      for (std::size_t v = 0; v < viewpoints.local_positions.size(); ++v) {
        Viewpoint vp;
        for (int k = 0; k < D; ++k) vp.position[k] = viewpoints.local_positions[v][k] + origin[k];
        vp.kind = viewpoints.kinds[v];
        result.viewpoints.push_back(vp);
      }
    }
  }
};

}  // namespace

namespace hpr {

struct DetectorCore::Buffers {
  Pipeline<2> plane;
  Pipeline<3> space;
  DetectResult result;
};

DetectorCore::DetectorCore() : buffers_(std::make_unique<Buffers>()) {}
DetectorCore::~DetectorCore() = default;
DetectorCore::DetectorCore(DetectorCore&&) noexcept = default;
DetectorCore& DetectorCore::operator=(DetectorCore&&) noexcept = default;

const DetectResult& DetectorCore::detect(const ValidatedPoints& points, const DetectOptions& options,
                                         const std::array<double, 3>* frame_lower) {
  const auto start = Clock::now();
  DetectResult& result = buffers_->result;
  result = DetectResult{};
  result.particle_count = points.size();
  const int threads = team_size(options.threads);
  if (result.particle_count > 0) {
    if (points.dim() == 2)
      buffers_->plane.run(points, options, threads, frame_lower, result);
    else
      buffers_->space.run(points, options, threads, frame_lower, result);
  }
  result.seconds.total = seconds_since(start);
  return result;
}

}  // namespace hpr

struct Detector::State {
  hpr::DetectorCore core;
};

Detector::Detector(DetectOptions options) : options_(options), state_(std::make_unique<State>()) {}
Detector::~Detector() = default;
Detector::Detector(Detector&&) noexcept = default;
Detector& Detector::operator=(Detector&&) noexcept = default;

void Detector::set_options(const DetectOptions& options) {
  options_ = options;
}

const DetectResult& Detector::detect(std::span<const double> coordinates, int dim) {
  return run(coordinates, dim, nullptr);
}

const DetectResult& Detector::detect(std::span<const double> coordinates, int dim,
                                     const std::array<double, 3>& frame_lower) {
  return run(coordinates, dim, &frame_lower);
}

const DetectResult& Detector::run(std::span<const double> coordinates, int dim,
                                  const std::array<double, 3>* frame_lower) {
  validate(options_);
  return state_->core.detect(check_points(coordinates, dim, "hpr"), options_, frame_lower);
}

DetectResult detect_boundary(std::span<const double> coordinates, int dim, const DetectOptions& options) {
  Detector detector(options);
  return detector.detect(coordinates, dim);
}

DetectResult detect_boundary(std::span<const std::array<double, 2>> points, const DetectOptions& options) {
  return detect_boundary(
      std::span<const double>(reinterpret_cast<const double*>(points.data()), points.size() * 2), 2, options);
}

DetectResult detect_boundary(std::span<const std::array<double, 3>> points, const DetectOptions& options) {
  return detect_boundary(
      std::span<const double>(reinterpret_cast<const double*>(points.data()), points.size() * 3), 3, options);
}

}  // namespace brink
