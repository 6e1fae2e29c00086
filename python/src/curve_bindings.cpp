// 2D free-surface curves from the boundary particles and their normals (brink/curve.hpp).
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>

#include "array_views.hpp"
#include "bindings.hpp"
#include "brink/curve.hpp"
#include "brink/error.hpp"
#include "interrupts.hpp"

namespace brink::python {
namespace {

// The library's CurveSet, kept whole so that write_curves writes what the CLI writes.
struct Curves {
  CurveSet set;
};

CurveField field_of(const std::string& name) {
  if (name == "apss") return CurveField::apss;
  if (name == "imls") return CurveField::imls;
  if (name == "rbf") return CurveField::rbf;
  throw InputError("curves: unknown curve field '" + name + "' (expected apss, imls or rbf)");
}

py::dict stats_dict(const CurveSet& s) {
  py::dict d;
  d["offset"] = s.offset;
  d["spacing"] = s.spacing;
  d["cell_size"] = s.cell_size;
  d["boundary_used"] = s.boundary_used;
  d["normals_missing"] = s.normals_missing;
  d["disks"] = s.disks;
  d["open_dropped"] = s.open_dropped;
  d["empty_dropped"] = s.empty_dropped;
  d["nodes_evaluated"] = s.nodes_evaluated;
  d["seconds_fit"] = s.seconds_fit;
  d["seconds_field"] = s.seconds_field;
  d["seconds_contour"] = s.seconds_contour;
  return d;
}

}  // namespace

void register_curves(py::module_& m) {
  py::class_<Curves>(m, "Curves", R"doc(
Closed curves of a 2D fluid's free surface, one per droplet or hole.

Attributes:
    curves: list of (K, 2) float64 arrays, each a closed polyline (its first point not repeated) with the
        fluid on its left: counter-clockwise around a droplet, clockwise around a hole.
    areas: (C,) float64 signed areas (> 0 outer boundary, < 0 hole).
    holes: (C,) bool.
    area: the enclosed area (the sum of the signed areas).
    stats: dict of what the reconstruction used and did: offset, spacing, cell_size, boundary_used,
        normals_missing, disks, open_dropped, empty_dropped, nodes_evaluated, seconds_fit,
        seconds_field, seconds_contour.
)doc")
      .def_property_readonly("curves",
                             [](const Curves& c) {
                               py::list out;
                               for (const Curve& curve : c.set.curves) {
                                 std::vector<double> xy;
                                 xy.reserve(2 * curve.points.size());
                                 for (const auto& p : curve.points) xy.insert(xy.end(), p.begin(), p.end());
                                 out.append(adopt(std::move(xy), py::dtype("float64"),
                                                  {static_cast<py::ssize_t>(curve.points.size()), 2}));
                               }
                               return out;
                             })
      .def_property_readonly("areas",
                             [](const Curves& c) {
                               std::vector<double> a;
                               for (const Curve& curve : c.set.curves) a.push_back(curve.signed_area);
                               const auto n = static_cast<py::ssize_t>(a.size());
                               return adopt(std::move(a), py::dtype("float64"), {n});
                             })
      .def_property_readonly("holes",
                             [](const Curves& c) {
                               std::vector<std::uint8_t> h;
                               for (const Curve& curve : c.set.curves) h.push_back(curve.is_hole());
                               return bool_array(std::move(h));
                             })
      .def_property_readonly("area", [](const Curves& c) { return c.set.area(); })
      .def_property_readonly("stats", [](const Curves& c) { return stats_dict(c.set); })
      .def("__len__", [](const Curves& c) { return c.set.curves.size(); })
      .def("__repr__", [](const Curves& c) {
        return "<brink.Curves " + std::to_string(c.set.curves.size()) + " curves, " +
               std::to_string(c.set.point_count()) + " points>";
      });

  m.def(
      "reconstruct_curves",
      [](py::handle points, py::handle flags, py::handle normals, double rho, const std::string& field,
         double offset, double kernel, int threads) {
        const Points view = points_view(points);
        if (view.dim != 2)
          throw InputError("curves: 2D particles only (got dimension " + std::to_string(view.dim) + ")");
        const Flags boundary = flags_view(flags, "is_boundary");
        const Vectors oriented = normals_view(normals, "(N, 2)");
        CurveOptions o;
        o.rho = rho;
        o.field = field_of(field);
        o.offset = offset;
        if (kernel > 0.0) o.kernel_radius = kernel * rho;
        o.threads = threads;
        Curves out;
        {
          const InterruptOnSignals interrupt;  // Ctrl-C stops the field, the contouring, the loops' test
          py::gil_scoped_release release;
          out.set = reconstruct_curves(view.coordinates, boundary.values, oriented.values, o);
        }
        return out;
      },
      py::arg("points"), py::arg("is_boundary"), py::arg("normals"), py::arg("rho"), py::arg("field"),
      py::arg("offset"), py::arg("kernel"), py::arg("threads"),
      "Closed curves from the boundary particles; see brink.reconstruct_curves.");

  m.def(
      "write_curves",
      [](const std::filesystem::path& path, const Curves& curves, py::handle points, py::handle flags) {
        SvgOptions svg;
        Points view;
        Flags boundary;
        if (!points.is_none()) {
          view = points_view(points);
          svg.coordinates = view.coordinates;
        }
        if (!flags.is_none()) {
          boundary = flags_view(flags, "is_boundary");
          svg.is_boundary = boundary.values;
        }
        py::gil_scoped_release release;
        write_curves(curves.set, path, svg);
      },
      py::arg("path"), py::arg("curves"), py::arg("points"), py::arg("is_boundary"),
      "Writes curves; see brink.write_curves.");
}

}  // namespace brink::python
