// numpy arrays in and out of the library: the spans it reads, and the vectors it returns handed to
// numpy without a copy.
#pragma once

#include <pybind11/numpy.h>

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace brink::python {

namespace py = pybind11;

// Particle positions as the library reads them: interleaved, dim values per particle.
struct Points {
  py::array array;  // what `coordinates` points into: the caller's own array when no copy was needed
  std::span<const double> coordinates;
  int dim = 0;
};

// Reads an (N, 2) or (N, 3) array-like. A float64 C-contiguous array is read in place; any other
// (float32, integers, strided, a list) is converted once. Throws TypeError for what numpy cannot turn
// into float64 and ValueError for another shape.
Points points_view(py::handle points);

// Per-particle flags as the library's 8-bit 0/1 labels (non-zero or True = 1).
struct Flags {
  py::array array;
  std::span<const std::uint8_t> values;
};

// Reads a 1-D array-like of flags; `what` names the argument in error messages. A contiguous bool
// array is read in place.
Flags flags_view(py::handle flags, const char* what);

// Per-particle vectors (normals) as the library reads them: dim doubles per particle, C order.
struct Vectors {
  py::array array;
  std::span<const double> values;
};

// Reads a numeric array-like of any shape (the library checks its size against the points);
// `shape` ("(N, 2)", "(N, dim)") says in the TypeError what was expected. A float64 C-contiguous
// array is read in place.
Vectors normals_view(py::handle normals, const char* shape);

// Hands `values` to a new numpy array of `dtype` and `shape` without copying: the array owns them.
template <typename T>
py::array adopt(std::vector<T>&& values, const py::dtype& dtype, std::vector<py::ssize_t> shape) {
  auto* owned = new std::vector<T>(std::move(values));
  py::capsule owner(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array(dtype, std::move(shape), {}, owned->data(), owner);
}

// The library's 0/1 flags as a numpy bool array (same bytes, no copy).
py::array bool_array(std::vector<std::uint8_t>&& flags);

}  // namespace brink::python
