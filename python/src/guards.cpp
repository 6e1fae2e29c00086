// _brink.rho_from_sampling and _brink.boundary_fraction_warning: what rho="auto" and the boundary
// fraction warning of the package use, the library's functions with Python's wording.
#include "guards.hpp"

#include <pybind11/stl.h>

#include "bindings.hpp"
#include "brink/sampling.hpp"

namespace brink::python {

void refuse_planar(const Points& points) {
  brink::refuse_planar(points.coordinates, points.dim, kPlanarRemedy);
}

void register_guards(py::module_& m) {
  m.def(
      "rho_from_sampling",
      [](py::handle points) {
        const Points view = points_view(points);
        py::gil_scoped_release release;
        const RhoChoice choice = brink::rho_from_sampling(view.coordinates, view.dim);
        return std::pair{choice.rho, choice.source};
      },
      py::arg("points"), "(rho, how it was found): brink::rho_from_sampling, what rho='auto' uses.");
  m.def(
      "boundary_fraction_warning",
      [](std::size_t boundary, std::size_t total, double rho) {
        return boundary_fraction_warning(boundary, total, rho, kRhoAuto);
      },
      py::arg("boundary"), py::arg("total"), py::arg("rho"),
      "The CLI's warning for an implausible boundary fraction, or ''.");
}

}  // namespace brink::python
