#include "array_views.hpp"

#include <string>

namespace brink::python {
namespace {

using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;

std::string shape_text(const py::array& array) {
  std::string text = "(";
  for (py::ssize_t axis = 0; axis < array.ndim(); ++axis)
    text += (axis ? ", " : "") + std::to_string(array.shape(axis));
  return text + (array.ndim() == 1 ? ",)" : ")");
}

}  // namespace

Points points_view(py::handle points) {
  // ensure() returns the caller's object itself when it is already float64 and C-contiguous.
  Doubles array = Doubles::ensure(points);
  if (!array) throw py::type_error("points must be a numeric (N, 2) or (N, 3) array");
  if (array.ndim() != 2 || (array.shape(1) != 2 && array.shape(1) != 3))
    throw py::value_error("points must be an (N, 2) or (N, 3) array, got shape " + shape_text(array));
  Points out;
  out.dim = static_cast<int>(array.shape(1));
  out.coordinates = {array.data(), static_cast<std::size_t>(array.size())};
  out.array = std::move(array);
  return out;
}

Flags flags_view(py::handle flags, const char* what) {
  py::array array = py::array::ensure(flags);
  if (!array) throw py::type_error(std::string(what) + " must be a 1-D array of flags");
  if (array.ndim() != 1)
    throw py::value_error(std::string(what) + " must be a 1-D array of flags, got shape " +
                          shape_text(array));
  // Bool arrays are already 0/1 bytes; anything else becomes (value != 0), so 2 or 0.5 count as set.
  if (array.dtype().kind() != 'b') array = array.attr("__ne__")(0);
  using Bytes = py::array_t<std::uint8_t, py::array::c_style>;
  Bytes bytes = Bytes::ensure(array.attr("view")("uint8"));  // a copy only when strided
  Flags out;
  out.values = {bytes.data(), static_cast<std::size_t>(bytes.size())};
  out.array = std::move(bytes);
  return out;
}

Vectors normals_view(py::handle normals, const char* shape) {
  Doubles array = Doubles::ensure(normals);
  if (!array) throw py::type_error(std::string("normals must be a numeric ") + shape + " array");
  Vectors out;
  out.values = {array.data(), static_cast<std::size_t>(array.size())};
  out.array = std::move(array);
  return out;
}

py::array bool_array(std::vector<std::uint8_t>&& flags) {
  const auto count = static_cast<py::ssize_t>(flags.size());
  return adopt(std::move(flags), py::dtype("bool"), {count});
}

}  // namespace brink::python
