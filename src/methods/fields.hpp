// The per-particle quantities the four kernel-based detectors threshold, for tests and inspection.
// Every vector is in input order; inputs and options are checked as in brink/methods.hpp. The overloads
// taking ValidatedPoints are for the registry, which checked the positions and validated the options
// once for the frame: they check neither.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "brink/methods.hpp"
#include "brink/points.hpp"

namespace brink::methods {

// n_i = sum_j W(x_i - x_j, h), self included: particles per unit volume (area in 2D).
std::vector<double> sph_number_density(std::span<const double> coordinates, int dim, double h,
                                       SphKernel kernel, int threads = 0);

struct MullerFields {
  std::vector<double> gradient_h;         // |grad c_i| * h
  std::vector<std::uint32_t> neighbours;  // particles other than i inside the kernel support
};
MullerFields muller_fields(std::span<const double> coordinates, int dim, const MullerOptions& options);
MullerFields muller_fields(const ValidatedPoints& points, const MullerOptions& options);
std::vector<std::uint8_t> muller_boundary(const ValidatedPoints& points, const MullerOptions& options);

struct HeFields {
  std::vector<double> offset_h;           // |x_i - xbar_i| / h (0 when i has no neighbour)
  std::vector<double> density_ratio;      // n_i / n_0
  std::vector<std::uint32_t> neighbours;  // particles other than i inside the kernel support
  double reference_density = 0.0;         // n_0
};
HeFields he_fields(std::span<const double> coordinates, int dim, const HeOptions& options);
HeFields he_fields(const ValidatedPoints& points, const HeOptions& options);
std::vector<std::uint8_t> he_boundary(const ValidatedPoints& points, const HeOptions& options);

struct OrthmannFields {
  std::vector<double> area;               // a_i = V_0 |grad c_i|, in the data's length unit^(d-1)
  std::vector<double> area_ratio;         // a_i / V_0^((d-1)/d)
  std::vector<std::uint32_t> neighbours;  // particles other than i inside the kernel support
  double reference_density = 0.0;         // n_0 = 1 / V_0
};
OrthmannFields orthmann_fields(std::span<const double> coordinates, int dim, const OrthmannOptions& options);
OrthmannFields orthmann_fields(const ValidatedPoints& points, const OrthmannOptions& options);
std::vector<std::uint8_t> orthmann_boundary(const ValidatedPoints& points, const OrthmannOptions& options);

struct MarroneFields {
  std::vector<double> lambda;      // smallest eigenvalue of B^-1
  std::vector<double> normal;      // dim values per particle: unit n = -B sum_j grad W_ij V_0, or 0
                                   // where it was not needed (lambda outside the scan band) or
                                   // is undefined (sum_j grad W_ij = 0)
  std::vector<std::uint8_t> flag;  // the classification marrone_boundary() returns
  double reference_density = 0.0;  // n_0 = 1 / V_0
};
MarroneFields marrone_fields(std::span<const double> coordinates, int dim, const MarroneOptions& options);
MarroneFields marrone_fields(const ValidatedPoints& points, const MarroneOptions& options);
std::vector<std::uint8_t> marrone_boundary(const ValidatedPoints& points, const MarroneOptions& options);

}  // namespace brink::methods
