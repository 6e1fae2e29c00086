// brink.reconstruct: the library's Sec. 5 chain (brink/reconstruct.hpp) with its named options as
// keyword arguments, and the table they come from.
#include <pybind11/stl.h>

#include <string>

#include "array_views.hpp"
#include "bindings.hpp"
#include "brink/error.hpp"
#include "brink/reconstruct.hpp"
#include "guards.hpp"
#include "interrupts.hpp"
#include "method_options.hpp"
#include "surface_types.hpp"

namespace brink::python {
namespace {

const char* unit_word(ReconstructParameter::Unit unit) {
  switch (unit) {
    case ReconstructParameter::Unit::none:
      return "";
    case ReconstructParameter::Unit::rho:
      return "rho";
    case ReconstructParameter::Unit::length:
      return "length";
  }
  return "?";
}

// Each keyword set by name, so names, kinds, ranges and units are the table's; None leaves one unset.
ReconstructOptions options_of(double rho, const py::dict& keywords) {
  ReconstructOptions o;
  o.rho = rho;
  py::dict given;
  for (const auto& [key, value] : keywords)
    if (!value.is_none()) given[key] = value;
  for (const auto& [name, value] : assignments(given)) set_reconstruct_parameter(o, name, value);
  return o;
}

}  // namespace

void register_reconstruct(py::module_& m) {
  m.def(
      "reconstruct",
      [](py::handle points, double rho, py::handle flags, py::handle normals, py::object method,
         const py::dict& detector_parameters, py::handle attributes, const py::dict& keywords, int dim,
         const std::string& caller) {
        const Points view = points_view(points);
        if (dim != 0 && view.dim != dim)
          throw InputError(caller + ": " + std::to_string(dim) + "D points only (got dimension " +
                           std::to_string(view.dim) + "); " +
                           (dim == 3 ? "2D data gives curves: brink.reconstruct_curves"
                                     : "3D data gives a mesh: brink.reconstruct_surface"));
        refuse_planar(view);
        ReconstructOptions options = options_of(rho, keywords);
        // brink.reconstruct_surface returns the mesh alone: the surface computes the normals it needs.
        options.return_normals = caller != "reconstruct_surface";
        if (!method.is_none() || !detector_parameters.empty()) {
          py::dict parameters(detector_parameters);
          if (!parameters.contains("threads")) parameters["threads"] = options.threads;
          options.detector =
              make_options(method.is_none() ? "hpr" : method.cast<std::string>(), rho, parameters);
        }
        Flags boundary;
        if (!flags.is_none()) options.is_boundary = (boundary = flags_view(flags, "is_boundary")).values;
        Vectors oriented;
        if (!normals.is_none()) options.normals = (oriented = normals_view(normals, "(N, dim)")).values;
        const AttributeArrays particle =
            particle_attributes(attributes, view.coordinates.size() / view.dim, "interpolate_attributes");
        options.attributes = particle.list;
        Reconstruction r;
        {
          const InterruptOnSignals interrupt;  // Ctrl-C stops every stage
          py::gil_scoped_release release;
          r = reconstruct(view.coordinates, view.dim, options);
        }
        py::dict out;
        const auto n = static_cast<py::ssize_t>(view.coordinates.size() / view.dim);
        out["is_boundary"] = r.detection ? py::object(bool_array(std::move(r.detection->is_boundary)))
                                         : py::object(py::none());
        out["boundary_count"] = r.boundary_count;
        out["normals"] = r.normals.empty()
                             ? py::object(py::none())
                             : py::object(adopt(std::move(r.normals), py::dtype("float64"), {n, view.dim}));
        out["mesh"] = view.dim == 3 ? py::cast(to_python(std::move(r.mesh), r.surface_stats)) : py::none();
        out["curves"] = view.dim == 2 ? py::cast(Curves{std::move(r.curves)}) : py::none();
        py::list stages;
        for (const StageTime& s : r.stages) stages.append(py::make_tuple(s.name, s.seconds));
        out["stages"] = stages;
        out["seconds"] = r.seconds;
        return out;
      },
      py::arg("points"), py::arg("rho"), py::arg("is_boundary"), py::arg("normals"), py::arg("method"),
      py::arg("detector_parameters"), py::arg("attributes"), py::arg("options"), py::arg("dim"),
      py::arg("caller"), "The Sec. 5 chain on one frame; see brink.reconstruct.");

  m.def(
      "reconstruct_parameters",
      [] {
        py::list table;
        for (const ReconstructParameter& p : reconstruct_parameters()) {
          py::dict row;
          row["name"] = p.name;
          row["flag"] = "--" + p.flag.substr(0, p.flag.find(','));
          row["kind"] = kind_name(p.kind);
          row["choices"] = p.choices;
          row["unit"] = unit_word(p.unit);
          row["default"] = p.default_text;
          row["range"] = p.kind == ParameterInfo::Kind::number || p.kind == ParameterInfo::Kind::integer
                             ? py::object(py::make_tuple(p.min, p.max))
                             : py::object(py::none());
          row["dim"] = p.dim;
          row["help"] = p.help;
          table.append(row);
        }
        return table;
      },
      "reconstruct()'s named options: name, flag, kind, choices, unit, default, range, dim, help.");
}

}  // namespace brink::python
