// brink::MethodResult as a Python object with numpy arrays.
#pragma once

#include <pybind11/numpy.h>

#include <cstddef>
#include <string>

#include "brink/method.hpp"

namespace brink::python {

namespace py = pybind11;

struct Result {
  std::string method;
  py::array is_boundary;      // (N,) bool
  py::array viewpoints;       // (V, 3) float64, z = 0 for 2D data
  py::array viewpoint_kinds;  // (V,) uint8: 0 empty cell, 1 cavity
  std::size_t particle_count = 0;
  std::size_t boundary_count = 0;
  std::size_t viewpoint_count = 0;
  std::size_t cavity_viewpoint_count = 0;
  py::dict stages;  // stage name -> seconds, in pipeline order
  double seconds = 0.0;
};

// Takes the result's flags over without a copy; needs the GIL.
Result to_python(MethodResult&& result);

void register_result(py::module_& m);

}  // namespace brink::python
