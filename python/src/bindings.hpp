// The parts of the extension module _brink, one per source file.
#pragma once

#include <pybind11/pybind11.h>

namespace brink::python {

namespace py = pybind11;

void register_errors(py::module_& m);   // errors.cpp: InputError, InternalError
void register_detect(py::module_& m);   // detect_bindings.cpp: detect, find_boundary, Result, Detector
void register_methods(py::module_& m);  // method_bindings.cpp: methods, parameters
void register_scores(py::module_& m);   // score_bindings.cpp: exact_boundary, evaluate, compare
void register_io(py::module_& m);       // io_bindings.cpp: read, write
void register_surface(py::module_& m);  // surface_bindings.cpp: normals, surfaces, mesh check and writer
void register_curves(py::module_& m);
void register_reconstruct(py::module_& m);  // reconstruct_bindings.cpp: reconstruct, reconstruct_parameters
                                            // // curve_bindings.cpp: 2D curves and their writer
void register_bench(py::module_& m);        // bench_bindings.cpp: time_find_boundary
void register_share(py::module_& m);        // share_bindings.cpp: detect_share, ghost_layer
void register_guards(py::module_& m);       // guards.cpp: rho_from_sampling, boundary_fraction_warning

// feature_bindings.cpp: features, the optional parts of the build
void register_features(py::module_& m);

}  // namespace brink::python
