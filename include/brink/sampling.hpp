// What the particles themselves say before a run: a sampling radius rho when none is given, a
// constant coordinate (planar data), and a boundary fraction that points to a wrong rho.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "brink/io.hpp"

namespace brink {

// rho estimated from the sampling alone: 2 x the median, over the particles, of the distance to the
// (2 dim)-th nearest other particle (the 4th in 2-D, the 6th in 3-D). On a square or cubic lattice of
// spacing s that neighbour is at s, so the estimate is 2 s, the convention of brink's jittered-lattice
// datasets; on an SPH fluid at rest (h = 1.3 dx) it is 2 dx. Calibrated on data/ and the generated
// datasets (docs/choosing_rho.md); it fails where the sampling is stretched (a vortex, Enright's test
// mid-way) and the true rho was set for the unstretched one: see Sec. 6 of the paper. Up to 20,000
// particles, evenly spaced in input order, are measured. Deterministic, in the data's length unit.
// Throws InputError for dim other than 2 or 3, fewer than 2 dim + 1 particles, non-finite
// coordinates, or a median distance of 0 (more than half the particles are duplicates).
double estimate_rho(std::span<const double> coordinates, int dim);

struct RhoChoice {
  double rho = 0.0;
  std::string source;  // how it was found, for the user: "attribute 'h' (median)", "sampling: ..."
};

// rho from what a file carries: an attribute named h (PySPH) or smoothing_length (any case): its
// median over the particles, as the paper's rho is the smoothing length; else one named radius: 2 x
// its median, as splashsurf's and SPlisHSPlasH's particle radius is half the particle spacing and
// their usual smoothing length is twice the radius. std::nullopt when none is there or the values
// are not positive and finite.
std::optional<RhoChoice> rho_from_attributes(const io::ParticleData& data);

// estimate_rho with how it was found ("estimated from the sampling (...)"), for the user.
RhoChoice rho_from_sampling(std::span<const double> coordinates, int dim);

// rho_from_attributes, else rho_from_sampling: what --rho auto (Python: rho="auto") uses.
RhoChoice choose_rho(const io::ParticleData& data);

// The first axis (0 x, 1 y, 2 z) on which every particle has exactly the same coordinate, or -1; -1
// for fewer than 2 particles. A 3-D run on such data flags every particle (every Voronoi cell
// reaches out of the plane).
int constant_axis(std::span<const double> coordinates, int dim);

// The refusal of 3-D data whose coordinate `axis` is `value` for every particle: "planar: every
// particle has z = 0, and a 3-D run would flag every particle; " + remedy, where the caller says the
// way out in its own terms (the CLI: "use --dim 2").
std::string planar_message(int axis, double value, std::string_view remedy);

// Throws InputError(planar_message(...)) when 3-D `coordinates` have a constant axis (constant_axis);
// nothing for 2-D. What the CLI and the Python module run before a 3-D detection.
void refuse_planar(std::span<const double> coordinates, int dim, std::string_view remedy);

// A one-line warning when `boundary` of `total` particles is a fraction that usually means a wrong
// rho: more than 90% (rho below the particle spacing, e.g. a particle radius given instead of h) or
// fewer than 0.1% (rho far above it). "" otherwise, and for totals under 1000, where such fractions
// are common with a right rho. `rho_auto` is how the caller asks for the estimated rho ("--rho auto"
// for the CLI, "rho='auto'" for Python), suggested in the warning.
std::string boundary_fraction_warning(std::size_t boundary, std::size_t total, double rho,
                                      std::string_view rho_auto);

}  // namespace brink
