#include "result.hpp"

#include <vector>

#include "array_views.hpp"

namespace brink::python {

Result to_python(MethodResult&& result) {
  Result out;
  out.method = std::string(method_name(result.method));
  out.particle_count = result.particle_count;
  out.boundary_count = result.boundary_count;
  out.viewpoint_count = result.viewpoint_count;
  out.cavity_viewpoint_count = result.cavity_viewpoint_count;
  out.seconds = result.seconds;
  for (const StageTime& stage : result.stages) out.stages[py::str(stage.name)] = stage.seconds;

  std::vector<double> positions;
  std::vector<std::uint8_t> kinds;
  positions.reserve(3 * result.viewpoints.size());
  kinds.reserve(result.viewpoints.size());
  for (const Viewpoint& v : result.viewpoints) {
    positions.insert(positions.end(), v.position.begin(), v.position.end());
    kinds.push_back(static_cast<std::uint8_t>(v.kind));
  }
  const auto count = static_cast<py::ssize_t>(kinds.size());
  out.viewpoints = adopt(std::move(positions), py::dtype("float64"), {count, 3});
  out.viewpoint_kinds = adopt(std::move(kinds), py::dtype("uint8"), {count});
  out.is_boundary = bool_array(std::move(result.is_boundary));
  return out;
}

void register_result(py::module_& m) {
  py::class_<Result>(m, "Result", R"doc(
What brink.find_boundary() and Detector.find_boundary() return for one frame.

Attributes:
    method: the method's name ("hpr", "exact", ...).
    is_boundary: (N,) bool array, input order; True = boundary particle.
    particle_count, boundary_count: particles in the frame and how many are boundary.
    viewpoints: (V, 3) float64 array of the HPR viewpoints in the data's coordinates (z = 0 for 2D);
        empty for other methods or with keep_viewpoints=False.
    viewpoint_kinds: (V,) uint8 array, 0 = empty-cell viewpoint, 1 = cavity viewpoint (paper, Sec. 3.1).
    viewpoint_count, cavity_viewpoint_count: counts of the viewpoints HPR used (also when not kept).
    stages: dict stage name -> wall-clock seconds, in pipeline order ("grid", "viewpoints",
        "visibility" for HPR; "total" for one-stage methods).
    seconds: wall-clock seconds of the whole library call.

as_dict() gives the counts, seconds and stages (not the arrays) as a JSON-ready dict with the keys of
``brink detect --json``'s frame objects: method, particles, boundary, viewpoints, cavity_viewpoints,
seconds, stages.
)doc")
      .def_readonly("method", &Result::method)
      .def_readonly("is_boundary", &Result::is_boundary)
      .def_readonly("viewpoints", &Result::viewpoints)
      .def_readonly("viewpoint_kinds", &Result::viewpoint_kinds)
      .def_readonly("particle_count", &Result::particle_count)
      .def_readonly("boundary_count", &Result::boundary_count)
      .def_readonly("viewpoint_count", &Result::viewpoint_count)
      .def_readonly("cavity_viewpoint_count", &Result::cavity_viewpoint_count)
      .def_readonly("stages", &Result::stages)
      .def_readonly("seconds", &Result::seconds)
      .def("as_dict",
           [](const Result& r) {
             py::dict d;
             d["method"] = r.method;
             d["particles"] = r.particle_count;
             d["boundary"] = r.boundary_count;
             d["viewpoints"] = r.viewpoint_count;
             d["cavity_viewpoints"] = r.cavity_viewpoint_count;
             d["seconds"] = r.seconds;
             d["stages"] = py::dict(r.stages);  // a copy: the caller may change it
             return d;
           })
      .def("__repr__", [](const Result& r) {
        return "<brink.Result " + r.method + ": " + std::to_string(r.boundary_count) + " of " +
               std::to_string(r.particle_count) + " particles boundary, " +
               std::to_string(r.viewpoint_count) + " viewpoints, " + std::to_string(r.seconds) + " s>";
      });
}

}  // namespace brink::python
