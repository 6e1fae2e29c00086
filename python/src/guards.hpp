// The CLI's guards for Python callers, worded by the library (brink/sampling.hpp): planar 3-D points
// refused, rho estimated from the sampling, a boundary fraction that points to a wrong rho.
#pragma once

#include "array_views.hpp"

namespace brink::python {

// How a Python caller gets out of the planar refusal, and asks for the estimated rho.
inline constexpr const char* kPlanarRemedy =
    "give the points as (N, 2), without that coordinate (brink.read(path, dim=2) drops it)";
inline constexpr const char* kRhoAuto = "rho='auto'";

// brink::refuse_planar with Python's remedy: InputError (ValueError) for 3-D points with a constant
// coordinate, as the CLI refuses such a file.
void refuse_planar(const Points& points);

}  // namespace brink::python
