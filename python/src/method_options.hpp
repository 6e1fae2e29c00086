// Python keyword arguments to the library's named method parameters and back.
#pragma once

#include <pybind11/pybind11.h>

#include <string>
#include <utility>
#include <vector>

#include "brink/method.hpp"

namespace brink::python {

namespace py = pybind11;

// The options of `method` (a name, any case) at default_options(method, rho), then each entry of
// `parameters` (name -> value) set by brink::set_parameter, so names, kinds and messages are the
// library's. Throws InputError (ValueError in Python) for an unknown method or parameter or a value of
// the wrong kind, TypeError for a value that is neither a number, a bool nor a str.
MethodOptions make_options(const std::string& method, double rho, const py::dict& parameters);

// Sets each entry of `parameters` on `options`, as make_options() does.
void set_parameters(MethodOptions& options, const py::dict& parameters);

// The entries of `parameters` as the library's values, to set later without the GIL (a Detector with
// rho="auto" sets them again on every frame's defaults). TypeError as make_options().
using Assignments = std::vector<std::pair<std::string, ParameterValue>>;
Assignments assignments(const py::dict& parameters);
void set_parameters(MethodOptions& options, const Assignments& parameters);

// Every named parameter of the options' method with its current value: float, int (integer
// parameters), bool or str.
py::dict parameter_values(const MethodOptions& options);

// A parameter kind as Python's tables spell it: "number", "integer", "flag" or "choice".
const char* kind_name(ParameterInfo::Kind kind);

// One method's parameters for discovery: dicts with name, kind, choices, description and default
// (None for the lengths rho and h, which follow the rho given to the call).
py::list parameter_table(const std::string& method);

}  // namespace brink::python
