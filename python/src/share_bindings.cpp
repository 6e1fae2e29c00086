// detect_share() and ghost_layer(): a rank's share of a frame (brink/share.hpp) from numpy arrays, for
// a solver's own domain decomposition (mpi4py or any other).
#include <pybind11/stl.h>

#include "array_views.hpp"
#include "bindings.hpp"
#include "brink/error.hpp"
#include "brink/share.hpp"
#include "interrupts.hpp"
#include "method_options.hpp"

namespace brink::python {

void register_share(py::module_& m) {
  m.def(
      "detect_share",
      [](py::handle points, std::size_t owned_count, const std::vector<double>& frame_lower, double rho,
         const std::string& method, const py::dict& parameters) {
        const MethodOptions options = make_options(method, rho, parameters);
        const Points view = points_view(points);
        if (frame_lower.size() != static_cast<std::size_t>(view.dim))
          throw InputError("share: frame_lower needs one value per axis of the points (" +
                           std::to_string(view.dim) + ")");
        std::array<double, 3> lower{};
        std::copy(frame_lower.begin(), frame_lower.end(), lower.begin());
        MethodResult r;
        {
          const InterruptOnSignals interrupt;
          py::gil_scoped_release release;
          r = find_boundary_share(view.coordinates, owned_count, view.dim, lower, options);
        }
        return bool_array(std::move(r.is_boundary));
      },
      py::arg("points"), py::arg("owned_count"), py::arg("frame_lower"), py::arg("rho"), py::arg("method"),
      py::arg("parameters"), "Flags of a share's owned particles; see brink.detect_share.");
  m.def(
      "ghost_layer",
      [](double rho, const std::string& method, const py::dict& parameters) {
        const GhostLayer g = brink::ghost_layer(make_options(method, rho, parameters));
        py::dict d;
        d["cells"] = g.cells;
        d["cell_edge"] = g.cell_edge;
        d["width"] = g.width;
        return d;
      },
      py::arg("rho"), py::arg("method"), py::arg("parameters"),
      "The ghost layer a method needs; see brink.ghost_layer.");
}

}  // namespace brink::python
