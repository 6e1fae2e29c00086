// For bench/python_overhead.py: the library call timed from C++, on the same array and options as a
// Python call, so the difference is what the Python layer adds.
#include <pybind11/stl.h>

#include <chrono>

#include "array_views.hpp"
#include "bindings.hpp"
#include "method_options.hpp"

namespace brink::python {

void register_bench(py::module_& m) {
  m.def(
      "time_find_boundary",
      [](py::handle points, double rho, const std::string& method, const py::dict& parameters, int repeats) {
        const MethodOptions options = make_options(method, rho, parameters);
        const Points view = points_view(points);
        std::vector<double> seconds;
        py::gil_scoped_release release;
        for (int r = 0; r < repeats; ++r) {
          const auto start = std::chrono::steady_clock::now();
          const MethodResult result = find_boundary(view.coordinates, view.dim, options);
          seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        }
        return seconds;
      },
      py::arg("points"), py::arg("rho"), py::arg("method"), py::arg("parameters"), py::arg("repeats"),
      "Wall-clock seconds of `repeats` brink::find_boundary calls timed in C++ (benchmarks only).");
}

}  // namespace brink::python
