// detect(), find_boundary() and Detector: any method of the registry on one frame or on the frames of
// a run. The library works with the GIL released.
#include <pybind11/stl.h>

#include <mutex>
#include <optional>

#include "array_views.hpp"
#include "bindings.hpp"
#include "brink/sampling.hpp"
#include "guards.hpp"
#include "interrupts.hpp"
#include "method_options.hpp"
#include "result.hpp"

namespace brink::python {
namespace {

MethodResult run_once(const Points& points, const MethodOptions& options) {
  refuse_planar(points);
  const InterruptOnSignals interrupt;
  py::gil_scoped_release release;
  return find_boundary(points.coordinates, points.dim, options);
}

// The rho a parameter table shows as None until a Detector with rho="auto" has seen a frame.
bool is_length(const std::string& name) {
  return name == "rho" || name == "h";
}

// brink::BoundaryFinder with its options. A lock keeps two Python threads from sharing the finder's
// buffers at once (the finder itself is not thread-safe). With rho = std::nullopt (rho="auto") each
// frame gets the method's defaults at its own estimate, then the parameters given, as the CLI's
// --rho auto does for each frame of a batch.
class Detector {
 public:
  Detector(std::optional<double> rho, const std::string& method, const py::dict& parameters)
      : options_(make_options(method, rho.value_or(1.0), parameters)), rho_(rho) {
    if (!rho) given_ = assignments(parameters);
  }

  // One frame's result and the rho it ran at.
  std::pair<MethodResult, double> run(const Points& points) {
    refuse_planar(points);
    const InterruptOnSignals interrupt;
    py::gil_scoped_release release;
    const std::lock_guard lock(mutex_);
    double rho = rho_.value_or(0.0);
    if (!rho_) {
      rho = estimate_rho(points.coordinates, points.dim);
      MethodOptions framed = default_options(method_of(options_), rho);
      python::set_parameters(framed, given_);
      options_ = std::move(framed);
      framed_ = true;
    }
    return {finder_.run(points.coordinates, points.dim, options_), rho};
  }

  void set_parameters(const py::dict& parameters) {
    const Assignments changes = assignments(parameters);
    py::gil_scoped_release release;
    const std::lock_guard lock(mutex_);
    MethodOptions changed = options_;
    python::set_parameters(changed, changes);  // all or nothing: a bad name changes none
    options_ = std::move(changed);
    if (!rho_) given_.insert(given_.end(), changes.begin(), changes.end());
  }

  MethodOptions options() {
    py::gil_scoped_release release;
    const std::lock_guard lock(mutex_);
    return options_;
  }

  // Every parameter's value; with rho="auto" before the first frame the lengths not given are None.
  py::dict parameters() {
    bool unknown_lengths = false;
    Assignments given;
    const MethodOptions current = [&] {
      py::gil_scoped_release release;
      const std::lock_guard lock(mutex_);
      unknown_lengths = !rho_ && !framed_;
      given = given_;
      return options_;
    }();
    py::dict values = parameter_values(current);
    if (!unknown_lengths) return values;
    for (const ParameterInfo& info : brink::parameters(method_of(current))) {
      bool set = false;
      for (const auto& assignment : given) set = set || assignment.first == info.name;
      if (is_length(info.name) && !set) values[py::str(info.name)] = py::none();
    }
    return values;
  }

  bool rho_auto() const { return !rho_; }

 private:
  MethodOptions options_;
  std::optional<double> rho_;  // std::nullopt: rho="auto"
  Assignments given_;          // rho="auto": the parameters set again on each frame's defaults
  bool framed_ = false;        // rho="auto": a frame has set the lengths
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

  // brink.Detector (python/brink/_detector.py) wraps these: it warns from the rho each frame ran at.
  py::class_<Detector>(m, "Detector",
                       "A method's options and buffers kept across frames; see brink.Detector.")
      .def(py::init<std::optional<double>, const std::string&, const py::dict&>(), py::arg("rho"),
           py::arg("method"), py::arg("parameters"))
      .def(
          "_detect",
          [](Detector& self, py::handle points) {
            auto [result, rho] = self.run(points_view(points));
            return py::make_tuple(bool_array(std::move(result.is_boundary)), rho);
          },
          py::arg("points"), "(flags, rho) of one frame.")
      .def(
          "_find_boundary",
          [](Detector& self, py::handle points) {
            auto [result, rho] = self.run(points_view(points));
            return py::make_tuple(to_python(std::move(result)), rho);
          },
          py::arg("points"), "(brink.Result, rho) of one frame.")
      .def(
          "_set_parameters",
          [](Detector& self, const py::dict& parameters) { self.set_parameters(parameters); },
          py::arg("parameters"), "Changes named parameters for the next frames (all or none).")
      .def_property_readonly(
          "method", [](Detector& self) { return std::string(method_name(method_of(self.options()))); },
          "The method's name.")
      .def_property_readonly("rho_auto", &Detector::rho_auto,
                             "True for rho='auto': each frame runs at its own estimate.")
      .def_property_readonly(
          "parameters", [](Detector& self) { return self.parameters(); },
          "Every named parameter of the method with its current value (a new dict); with rho='auto' "
          "those of the last frame, the lengths None before the first.");
}

}  // namespace brink::python
