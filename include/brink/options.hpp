// Implemented in this header alone (types; checked in src/validation/option_ranges.cpp).
// Parameters of the HPR boundary detector (Sandim et al. 2016, Sections 3.1-3.2).
#pragma once

namespace brink {

// How points are inverted about a viewpoint before the convex hull is taken.
enum class FlipKind {
  exponential,  // f(p) = p / |p|^gamma, the paper's choice for volumes (Eq. 2)
  spherical,    // f(p) = p + 2 (R - |p|) p / |p|, Katz et al. 2007, for the Fig. 3 comparison
};

// Options of detect_boundary(). Lengths are in the data's own length unit unless stated otherwise.
struct DetectOptions {
  // Sampling radius rho, in the data's length unit. Required: must be finite and > 0. For SPH data
  // the smoothing length h is a good choice (paper, Sec. 4). The grid cell edge is 2 rho.
  double rho = 0.0;

  // Exponent gamma of the exponential flip; must be > 1. The paper uses 1.3 throughout.
  double gamma = 1.3;

  // Inversion used in the visibility test.
  FlipKind flip = FlipKind::exponential;

  // Radius R of the spherical flip, in units of the visibility radius (the points are scaled into
  // the unit ball before flipping, so R must be > 1). Larger R keeps fewer points. Only read when
  // flip == FlipKind::spherical.
  double spherical_radius = 10.0;

  // Radius of the neighbourhood each viewpoint sees, in units of rho. The paper uses 4.
  double visibility_radius = 4.0;

  // A cavity viewpoint V_i is kept only if no particle lies closer than this factor times rho
  // (paper, Sec. 3.1: 0.95). In (0, 1].
  double cavity_clearance = 0.95;

  // Place the extra viewpoints inside cavities (Eq. 3). Off gives only the empty-cell viewpoints.
  bool cavity_viewpoints = true;

  // Keep the list of viewpoints in the result (for inspection and --viewpoints output).
  bool keep_viewpoints = true;

  // Number of worker threads; 0 uses OpenMP's default (all cores). The result does not depend on it.
  int threads = 0;
};

// Throws InputError when an option is out of range; the message names the option and its value.
void validate(const DetectOptions& options);

}  // namespace brink
