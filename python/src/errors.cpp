// brink's exceptions as Python ones: InputError is a ValueError, InternalError (and any other brink
// error) a RuntimeError; the message is the library's, unchanged.
#include "bindings.hpp"
#include "brink/error.hpp"
#include "brink/interrupt.hpp"

namespace brink::python {

void register_errors(py::module_& m) {
  // pybind11 tries the translator registered last first, so the base class goes first.
  py::register_exception_translator([](std::exception_ptr error) {
    try {
      if (error) std::rethrow_exception(error);
    } catch (const brink::Error& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });
  py::register_exception<brink::InternalError>(m, "InternalError", PyExc_RuntimeError);
  py::register_exception<brink::InputError>(m, "InputError", PyExc_ValueError);
  // A call stopped by Ctrl-C (interrupts.hpp): the KeyboardInterrupt that PyErr_CheckSignals raised
  // is already set; it is what Python sees.
  py::register_exception_translator([](std::exception_ptr error) {
    try {
      if (error) std::rethrow_exception(error);
    } catch (const brink::Interrupted&) {
      if (PyErr_Occurred() == nullptr) PyErr_SetNone(PyExc_KeyboardInterrupt);
    }
  });
  m.attr("InputError").attr("__doc__") =
      "The input is wrong: a bad parameter, a malformed file, a NaN coordinate. A ValueError.";
  m.attr("InternalError").attr("__doc__") =
      "Something failed inside brink or a library it uses (e.g. a write). A RuntimeError.";

  // For the tests of this mapping: the library's internal errors cannot be provoked on purpose.
  m.def(
      "_throw",
      [](const std::string& kind, const std::string& message) {
        if (kind == "input") throw brink::InputError(message);
        if (kind == "internal") throw brink::InternalError(message);
        throw brink::Error(message);
      },
      py::arg("kind"), py::arg("message"));
}

}  // namespace brink::python
