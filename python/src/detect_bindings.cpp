// detect(), find_boundary() and Detector: any method of the registry on one frame or on the frames of
// a run. The library works with the GIL released.
#include <mutex>

#include "array_views.hpp"
#include "bindings.hpp"
#include "method_options.hpp"
#include "result.hpp"

namespace brink::python {
namespace {

MethodResult run_once(const Points& points, const MethodOptions& options) {
  py::gil_scoped_release release;
  return find_boundary(points.coordinates, points.dim, options);
}

// brink::BoundaryFinder with its options. A lock keeps two Python threads from sharing the finder's
// buffers at once (the finder itself is not thread-safe).
class Detector {
 public:
  Detector(double rho, const std::string& method, const py::dict& parameters)
      : options_(make_options(method, rho, parameters)) {}

  MethodResult run(const Points& points) {
    py::gil_scoped_release release;
    const std::lock_guard lock(mutex_);
    return finder_.run(points.coordinates, points.dim, options_);
  }

  void set_parameters(const py::dict& parameters) {
    MethodOptions changed = options();
    python::set_parameters(changed, parameters);  // all or nothing: a bad name changes none
    py::gil_scoped_release release;
    const std::lock_guard lock(mutex_);
    options_ = std::move(changed);
  }

  MethodOptions options() {
    py::gil_scoped_release release;
    const std::lock_guard lock(mutex_);
    return options_;
  }

 private:
  MethodOptions options_;
  BoundaryFinder finder_;
  std::mutex mutex_;
};

}  // namespace

void register_detect(py::module_& m) {
  register_result(m);

  m.def(
      "detect",
      [](py::handle points, double rho, const std::string& method, const py::dict& parameters) {
        const MethodOptions options = make_options(method, rho, parameters);
        const Points view = points_view(points);
        return bool_array(std::move(run_once(view, options).is_boundary));
      },
      py::arg("points"), py::arg("rho"), py::arg("method"), py::arg("parameters"),
      "Boundary flags of one frame; see brink.detect.");

  m.def(
      "find_boundary",
      [](py::handle points, double rho, const std::string& method, const py::dict& parameters) {
        const MethodOptions options = make_options(method, rho, parameters);
        const Points view = points_view(points);
        return to_python(run_once(view, options));
      },
      py::arg("points"), py::arg("rho"), py::arg("method"), py::arg("parameters"),
      "The full result for one frame; see brink.find_boundary.");

  py::class_<Detector>(m, "Detector",
                       "A method's options and buffers kept across frames; see brink.Detector.")
      .def(py::init<double, const std::string&, const py::dict&>(), py::arg("rho"), py::arg("method"),
           py::arg("parameters"))
      .def(
          "detect",
          [](Detector& self, py::handle points) {
            const Points view = points_view(points);
            return bool_array(std::move(self.run(view).is_boundary));
          },
          py::arg("points"),
          "Boundary flags of one frame: an (N,) bool array, True = boundary. Same contract as "
          "brink.detect().")
      .def(
          "find_boundary",
          [](Detector& self, py::handle points) { return to_python(self.run(points_view(points))); },
          py::arg("points"), "The full brink.Result of one frame, as brink.find_boundary() gives it.")
      .def(
          "set_parameters",
          [](Detector& self, const py::dict& parameters) { self.set_parameters(parameters); },
          py::arg("parameters"), "Changes named parameters for the next frames (all or none).")
      .def_property_readonly(
          "method", [](Detector& self) { return std::string(method_name(method_of(self.options()))); },
          "The method's name.")
      .def_property_readonly(
          "parameters", [](Detector& self) { return parameter_values(self.options()); },
          "Every named parameter of the method with its current value (a new dict).");
}

}  // namespace brink::python
