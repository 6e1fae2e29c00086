// Input and option checks shared by every method. Each throws InputError with one wording,
// "<stage>: <what> (got <value>)", where the stage is the method's name ("hpr", "exact", "muller" ...),
// so a message says which stage refused what.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

namespace brink {

// More threads than this are refused: OpenMP runtimes fail to start tens of thousands of threads
// (libgomp crashed at 100000 and hung at 50000), and no machine brink runs on has that many cores.
inline constexpr int kMaxThreads = 1024;
// The range of rho and h: 2^-200 and 2^200 with room to spare, so that rho^-4 ... rho^4 are normal.
inline constexpr double kMinLength = 1e-60;
inline constexpr double kMaxLength = 1e60;

struct Checks {
  std::string_view stage;

  // Positions are checked once per frame by check_points() (brink/points.hpp), not here.

  void positive(std::string_view name, double value) const;             // finite and > 0
  void non_negative(std::string_view name, double value) const;         // finite and >= 0
  void above(std::string_view name, double value, double bound) const;  // finite and > bound
  void fraction(std::string_view name, double value) const;             // in (0, 1]
  void below_one(std::string_view name, double value) const;            // in [0, 1)
  void at_most(std::string_view name, double value, std::string_view bound_name, double bound) const;
  // A length the methods divide by and raise to powers (rho, h): finite and in
  // [kMinLength, kMaxLength], so its reciprocal, square and cube stay normal doubles.
  void length(std::string_view name, double value) const;
  void threads(int threads) const;                  // 0 (all cores) to kMaxThreads
  void kernel(int kernel, int kernel_count) const;  // 0 <= kernel < kernel_count
};

}  // namespace brink
