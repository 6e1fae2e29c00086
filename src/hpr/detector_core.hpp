// Detector's work without its checks, for a caller that made them once for the frame (the registry,
// the shares): the positions checked by check_points() and the options validated. Keeps the buffers
// between frames as Detector does (Detector holds one).
#pragma once

#include <array>
#include <memory>

#include "brink/options.hpp"
#include "brink/points.hpp"
#include "brink/result.hpp"

namespace brink::hpr {

class DetectorCore {
 public:
  DetectorCore();
  ~DetectorCore();
  DetectorCore(DetectorCore&&) noexcept;
  DetectorCore& operator=(DetectorCore&&) noexcept;

  // Algorithm 1 on `points` with `options` (validated by the caller). `frame_lower`: the lower corner
  // of the frame these particles are a share of (null: their own). The reference stays valid until
  // the next call.
  const DetectResult& detect(const ValidatedPoints& points, const DetectOptions& options,
                             const std::array<double, 3>* frame_lower = nullptr);

 private:
  struct Buffers;
  std::unique_ptr<Buffers> buffers_;
};

}  // namespace brink::hpr
