// _brink.rho_from_sampling, _brink.rho_from_attributes and _brink.boundary_fraction_warning: what
// rho="auto" (and the ParaView plugin's rho auto) and the boundary fraction warning of the package
// use, the library's functions with Python's wording.
#include "guards.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "bindings.hpp"
#include "brink/io.hpp"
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
      "rho_from_attributes",
      [](py::handle points, const py::dict& attributes) -> py::object {
        // Only one-component arrays can be h or a radius; each goes over as float64 (exact for the
        // float32 and integer arrays a VTK dataset holds), so the library's rule sees the values.
        const Points view = points_view(points);
        io::ParticleData data;
        data.dim = view.dim;
        data.coordinates.assign(view.coordinates.begin(), view.coordinates.end());
        using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;
        std::vector<Doubles> held;
        std::vector<io::AttributeValues> values;
        for (const auto& [key, value] : attributes) {
          Doubles array = Doubles::ensure(value);
          if (!array || array.ndim() != 1 || static_cast<std::size_t>(array.shape(0)) != data.size()) {
            PyErr_Clear();
            continue;
          }
          held.push_back(array);
          values.push_back(
              {{py::str(key).cast<std::string>(), io::AttributeType::float64, 1},
               {reinterpret_cast<const std::byte*>(array.data()), static_cast<std::size_t>(array.nbytes())}});
        }
        io::set_attributes(data, values);
        const auto choice = brink::rho_from_attributes(data);
        if (!choice) return py::none();
        return py::make_tuple(choice->rho, choice->source);
      },
      py::arg("points"), py::arg("attributes"),
      "(rho, how it was found) from arrays named h, smoothing_length or radius (brink::rho_from_attributes, "
      "what --rho auto takes from a file), or None.");
  m.def(
      "boundary_fraction_warning",
      [](std::size_t boundary, std::size_t total, double rho) {
        return boundary_fraction_warning(boundary, total, rho, kRhoAuto);
      },
      py::arg("boundary"), py::arg("total"), py::arg("rho"),
      "The CLI's warning for an implausible boundary fraction, or ''.");
}

}  // namespace brink::python
