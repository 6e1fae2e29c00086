#include "method_options.hpp"

#include <pybind11/stl.h>

namespace brink::python {
namespace {

bool is_bool(py::handle value) {
  if (PyBool_Check(value.ptr())) return true;
  // numpy.bool_ is not a Python bool.
  return py::hasattr(value, "dtype") && py::hasattr(value, "ndim") && value.attr("ndim").cast<int>() == 0 &&
         value.attr("dtype").attr("kind").cast<std::string>() == "b";
}

ParameterValue to_parameter_value(const std::string& name, py::handle value) {
  if (is_bool(value)) return ParameterValue(PyObject_IsTrue(value.ptr()) == 1);
  if (py::isinstance<py::str>(value)) return ParameterValue(value.cast<std::string>());
  if (PyNumber_Check(value.ptr()) && !PyComplex_Check(value.ptr()))
    return ParameterValue(py::reinterpret_borrow<py::object>(value).cast<double>());
  throw py::type_error("parameter '" + name + "': expected a number, a bool or a str, got " +
                       py::str(value.get_type().attr("__name__")).cast<std::string>());
}

py::object to_python(const ParameterValue& value, ParameterInfo::Kind kind) {
  if (const auto* number = std::get_if<double>(&value))
    return kind == ParameterInfo::Kind::integer ? py::object(py::int_(static_cast<long long>(*number)))
                                                : py::object(py::float_(*number));
  if (const auto* flag = std::get_if<bool>(&value)) return py::bool_(*flag);
  return py::str(std::get<std::string>(value));
}

}  // namespace

const char* kind_name(ParameterInfo::Kind kind) {
  switch (kind) {
    case ParameterInfo::Kind::number:
      return "number";
    case ParameterInfo::Kind::integer:
      return "integer";
    case ParameterInfo::Kind::flag:
      return "flag";
    case ParameterInfo::Kind::choice:
      return "choice";
  }
  return "?";
}
Assignments assignments(const py::dict& parameters) {
  Assignments out;
  for (const auto& [key, value] : parameters) {
    auto name = py::str(key).cast<std::string>();
    ParameterValue converted = to_parameter_value(name, value);
    out.emplace_back(std::move(name), std::move(converted));
  }
  return out;
}

void set_parameters(MethodOptions& options, const Assignments& parameters) {
  for (const auto& [name, value] : parameters) set_parameter(options, name, value);
}

void set_parameters(MethodOptions& options, const py::dict& parameters) {
  set_parameters(options, assignments(parameters));
}

MethodOptions make_options(const std::string& method, double rho, const py::dict& parameters) {
  MethodOptions options = default_options(parse_method(method), rho);
  set_parameters(options, parameters);
  return options;
}

py::dict parameter_values(const MethodOptions& options) {
  py::dict values;
  for (const ParameterInfo& info : parameters(method_of(options)))
    values[py::str(info.name)] = to_python(get_parameter(options, info.name), info.kind);
  return values;
}

py::list parameter_table(const std::string& method) {
  const Method parsed = parse_method(method);
  const MethodOptions defaults = default_options(parsed, 1.0);
  py::list table;
  for (const ParameterInfo& info : parameters(parsed)) {
    py::dict row;
    row["name"] = info.name;
    row["kind"] = kind_name(info.kind);
    row["choices"] = info.choices;
    row["description"] = info.description;
    const bool length = info.name == "rho" || info.name == "h";
    row["default"] = length ? py::none() : to_python(get_parameter(defaults, info.name), info.kind);
    table.append(row);
  }
  return table;
}

}  // namespace brink::python
