// Implemented in src/hpr/ (detector.cpp).
// Boundary-particle detection by hidden point removal (Sandim et al., Eurographics 2016).
#pragma once

#include <array>
#include <memory>
#include <span>
#include <vector>

#include "brink/options.hpp"
#include "brink/result.hpp"

namespace brink {

// Finds the boundary particles of one frame. `coordinates` holds the particle positions interleaved,
// dim values per particle (x0 y0 [z0] x1 y1 [z1] ...), in any length unit; dim is 2 or 3.
// Throws InputError for a wrong dimension, a coordinate count that is not a multiple of dim, a NaN or
// infinite coordinate (the message gives the particle index) or invalid options.
DetectResult detect_boundary(std::span<const double> coordinates, int dim, const DetectOptions& options);

// Conveniences for arrays of points.
DetectResult detect_boundary(std::span<const std::array<double, 2>> points, const DetectOptions& options);
DetectResult detect_boundary(std::span<const std::array<double, 3>> points, const DetectOptions& options);

// A detector for the frames of a simulation: it keeps its grid (the one copy of the points, sorted by
// cell), viewpoint list and flag buffers between calls, so a long run does not reallocate them every
// frame (the hull scratch is kept per worker thread by every detector; the grid's sort buffers and
// the viewpoint stage's short-lived lists are rebuilt each frame, which keeps the peak memory near 80
// bytes a particle). Not safe to share between threads (it parallelises internally).
class Detector {
 public:
  explicit Detector(DetectOptions options = {});
  ~Detector();
  Detector(Detector&&) noexcept;
  Detector& operator=(Detector&&) noexcept;

  const DetectOptions& options() const { return options_; }
  void set_options(const DetectOptions& options);

  // Same contract as detect_boundary(); the returned reference stays valid until the next call.
  const DetectResult& detect(std::span<const double> coordinates, int dim);

  // The same for a share of a bigger frame (see brink/share.hpp): the grid is anchored at
  // `frame_lower`, the per-axis minimum coordinate of the whole frame (z ignored in 2D), instead of at
  // these particles' own minimum, so that the cells are the whole frame's. Throws InputError, besides
  // the above, when a particle lies below `frame_lower` or frame_lower is not finite.
  const DetectResult& detect(std::span<const double> coordinates, int dim,
                             const std::array<double, 3>& frame_lower);

 private:
  const DetectResult& run(std::span<const double> coordinates, int dim,
                          const std::array<double, 3>* frame_lower);

  struct State;
  DetectOptions options_;
  std::unique_ptr<State> state_;
};

}  // namespace brink
