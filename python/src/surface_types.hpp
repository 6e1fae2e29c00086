// The Python types of surfaces and curves, shared by their bindings and brink.reconstruct's.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <vector>

#include "brink/curve.hpp"
#include "brink/mesh_attributes.hpp"
#include "brink/surface.hpp"

namespace brink::python {

namespace py = pybind11;

// A mesh with its vertices and triangles as numpy arrays and what the reconstruction reported.
struct Mesh {
  py::array vertices;   // (V, 3) float64
  py::array triangles;  // (T, 3) uint32, counter-clockwise seen from outside the fluid
  py::dict stats;
  py::object normals = py::none();  // (V, 3) float64, or None
  py::dict attributes;              // name -> (V,) or (V, k), float32 or float64
};

// The library's CurveSet, kept whole so that write_curves writes what the CLI writes.
struct Curves {
  CurveSet set;
};

// Per-particle arrays from Python ((N,) or (N, k), any numeric dtype) as the library's attributes;
// `keep` holds the float64 copies the spans view.
struct AttributeArrays {
  std::vector<py::array_t<double, py::array::c_style | py::array::forcecast>> keep;
  std::vector<ParticleAttribute> list;
};

// `mapping`: None or a dict name -> array with n rows. InputError naming `what` otherwise.
AttributeArrays particle_attributes(py::handle mapping, std::size_t n, const char* what);

Mesh to_python(SurfaceMesh&& mesh, const SurfaceStats& stats);

}  // namespace brink::python
