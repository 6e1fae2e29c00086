// The extension module behind the Python package `brink` (python/brink/__init__.py documents and
// re-exports it).
#include "bindings.hpp"

#ifndef BRINK_VERSION
#define BRINK_VERSION "unknown"
#endif

PYBIND11_MODULE(_brink, m) {
  m.doc() = "brink's C++ core; use the package `brink`.";
  m.attr("__version__") = BRINK_VERSION;
  brink::python::register_errors(m);
  brink::python::register_methods(m);
  brink::python::register_detect(m);
  brink::python::register_scores(m);
  brink::python::register_io(m);
  brink::python::register_surface(m);
  brink::python::register_curves(m);
  brink::python::register_reconstruct(m);
  brink::python::register_bench(m);
  brink::python::register_share(m);
  brink::python::register_guards(m);
  brink::python::register_features(m);
}
