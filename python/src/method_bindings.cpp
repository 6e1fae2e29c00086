// Discovery: the registry's methods and their named parameters.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "brink/method.hpp"
#include "method_options.hpp"

namespace brink::python {

void register_methods(py::module_& m) {
  m.def(
      "methods",
      [] {
        std::vector<std::string> names;
        for (const Method method : all_methods()) names.emplace_back(method_name(method));
        return names;
      },
      "The method names, in the order compare() lists them.");
  m.def(
      "method_summary",
      [](const std::string& method) { return std::string(method_summary(parse_method(method))); },
      py::arg("method"), "One line saying what the method is.");
  m.def("parameters", &parameter_table, py::arg("method"),
        "The named parameters of a method; see brink.parameters.");
}

}  // namespace brink::python
