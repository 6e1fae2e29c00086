// brink.features(): which optional parts this build has (brink/features.hpp), for users and for the
// tests that skip what is left out.
#include <pybind11/stl.h>

#include <map>
#include <string>

#include "bindings.hpp"
#include "brink/features.hpp"

namespace brink::python {

void register_features(py::module_& m) {
  m.def("features", [] {
    std::map<std::string, bool> built;
    for (const Feature& f : brink::features()) built[f.name] = f.built;
    return built;
  });
}

}  // namespace brink::python
