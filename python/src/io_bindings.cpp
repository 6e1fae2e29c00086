// read() and write(): particle files to numpy arrays and back, attributes in their own types.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <string>

#include "array_views.hpp"
#include "bindings.hpp"
#include "brink/error.hpp"
#include "brink/formats.hpp"
#include "brink/frames.hpp"
#include "brink/io.hpp"
#include "brink/sampling.hpp"

namespace brink::python {
namespace {

py::tuple read(const std::filesystem::path& path, const std::optional<std::string>& array,
               const std::optional<std::string>& format, const std::optional<int>& dim,
               const std::optional<std::vector<std::string>>& columns, bool drop_z) {
  io::ReadOptions options;
  if (array) options.array = *array;
  if (format) options.format = *format;
  if (dim) options.dim = *dim;
  if (columns) options.columns = *columns;
  options.drop_z = drop_z;
  io::ParticleData data;
  std::optional<RhoChoice> file_rho;  // what --rho auto takes from the file, before the sampling
  {
    py::gil_scoped_release release;
    data = io::read_particles(path, options);
    file_rho = rho_from_attributes(data);
  }
  const auto count = static_cast<py::ssize_t>(data.size());
  py::dict attributes;
  for (const io::AttributeValues& values : io::attribute_values(data)) {
    std::vector<py::ssize_t> shape{count};
    if (values.info.components > 1) shape.push_back(values.info.components);
    py::array column(py::dtype(std::string(io::attribute_type_name(values.info.type))), shape);
    std::memcpy(column.mutable_data(), values.bytes.data(), values.bytes.size());
    attributes[py::str(values.info.name)] = column;
  }
  py::array points = adopt(std::move(data.coordinates), py::dtype("float64"), {count, data.dim});
  return py::make_tuple(points, attributes, data.time ? py::object(py::float_(*data.time)) : py::none(),
                        file_rho ? py::object(py::make_tuple(file_rho->rho, file_rho->source)) : py::none());
}

// A numpy array in native byte order and C order, bools as uint8, for the library to copy from.
py::array native(py::handle values) {
  py::module_ np = py::module_::import("numpy");
  py::array array = np.attr("asarray")(values);
  if (array.dtype().kind() == 'b') array = array.attr("astype")("uint8");
  return np.attr("ascontiguousarray")(array, py::arg("dtype") = array.dtype().attr("newbyteorder")("="));
}

void write(const std::filesystem::path& path, py::handle points, const py::dict& labels,
           const py::dict& attributes, const std::optional<std::string>& format, py::handle keep,
           bool compress, std::optional<double> time, bool label_colours) {
  const Points view = points_view(points);
  io::ParticleData data;
  data.dim = view.dim;
  data.time = time;
  data.coordinates.assign(view.coordinates.begin(), view.coordinates.end());
  // brink's readers refuse non-finite positions, so brink.write does too: it wrote NaN into files
  // that brink then would not read back.
  for (std::size_t i = 0; i < data.coordinates.size(); ++i)
    if (!std::isfinite(data.coordinates[i]))
      throw brink::InputError(path.string() + ": particle " +
                              std::to_string(i / static_cast<std::size_t>(data.dim)) + ": coordinate " +
                              "xyz"[i % static_cast<std::size_t>(data.dim)] + " is " +
                              std::to_string(data.coordinates[i]) + ": brink writes only finite positions");
  const auto count = static_cast<py::ssize_t>(data.size());

  std::vector<py::array> held;  // keeps the converted arrays alive while the library reads them
  std::vector<io::AttributeValues> values;
  for (const auto& [key, value] : attributes) {
    const auto name = py::str(key).cast<std::string>();
    py::array array = held.emplace_back(native(value));
    if (array.ndim() < 1 || array.ndim() > 2 || array.shape(0) != count)
      throw py::value_error("attribute '" + name + "' must be an (N,) or (N, k) array with N = " +
                            std::to_string(count) + " (the number of points)");
    const int components = array.ndim() == 2 ? static_cast<int>(array.shape(1)) : 1;
    const io::AttributeType type =
        io::parse_attribute_type(py::str(array.dtype().attr("name")).cast<std::string>(), name);
    values.push_back(
        {{name, type, components},
         {static_cast<const std::byte*>(array.data()), static_cast<std::size_t>(array.nbytes())}});
  }
  io::set_attributes(data, values);

  std::vector<io::LabelColumn> columns;
  for (const auto& [key, value] : labels) {
    const auto name = py::str(key).cast<std::string>();
    py::array array = native(value);
    const char kind = array.dtype().kind();
    const bool bytes_fit = (kind == 'u' || kind == 'i') && array.ndim() == 1 &&
                           (array.size() == 0 || (array.attr("min")().cast<long long>() >= 0 &&
                                                  array.attr("max")().cast<long long>() <= 255));
    if (!bytes_fit)
      throw py::value_error("label '" + name + "' must be a 1-D array of bools or of integers 0..255");
    using Bytes = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>;
    Bytes bytes = Bytes::ensure(array);
    held.push_back(bytes);
    columns.push_back({name, {bytes.data(), static_cast<std::size_t>(bytes.size())}});
  }

  io::WriteOptions options;
  if (format) options.format = *format;
  options.label_colours = label_colours;
  options.compress = compress;
  std::optional<Flags> kept;
  if (!keep.is_none()) {
    kept = flags_view(keep, "keep");
    options.keep = kept->values;
  }
  // brink's readers refuse a file of no particles, so brink.write does too (issue 27 #13).
  const std::size_t written =
      kept ? static_cast<std::size_t>(std::count_if(kept->values.begin(), kept->values.end(),
                                                    [](std::uint8_t v) { return v != 0; }))
           : data.size();
  if (written == 0)
    throw brink::InputError(path.string() + ": no particles to write" + (kept ? " (keep selects none)" : "") +
                            ": brink's readers refuse a file of none");
  py::gil_scoped_release release;
  io::write_particles(path, data, columns, options);
}

}  // namespace

void register_io(py::module_& m) {
  m.def("read", &read, py::arg("path"), py::arg("array"), py::arg("format"), py::arg("dim"),
        py::arg("columns"), py::arg("drop_z"), "Reads a particle file; see brink.read.");
  m.def(
      "estimate_rho",
      [](py::handle points) {
        const Points view = points_view(points);
        py::gil_scoped_release release;
        return estimate_rho(view.coordinates, view.dim);
      },
      py::arg("points"), "rho from the sampling; see brink.estimate_rho.");
  m.def("write", &write, py::arg("path"), py::arg("points"), py::arg("labels"), py::arg("attributes"),
        py::arg("format"), py::arg("keep"), py::arg("compress"), py::arg("time"), py::arg("label_colours"),
        "Writes a particle file; see brink.write.");
  m.def(
      "formats",
      [] {
        py::list rows;
        for (const io::FileFormat& f : io::file_formats()) {
          py::dict row;
          row["extension"] = std::string(f.extension);
          row["reads_as"] = std::string(f.reads_as);
          row["particles_as"] = std::string(f.particles_as);
          row["mesh_as"] = std::string(f.mesh_as);
          row["curves_as"] = std::string(f.curves_as);
          row["normals"] = f.normals;
          row["in_collection"] = f.in_collection;
          row["ranges"] = f.ranges;
          row["what"] = std::string(f.what);
          row["alias_of"] = std::string(f.alias_of);
          row["gzip"] = f.gzip;
          rows.append(row);
        }
        return rows;
      },
      "The format table; see brink.formats.");
  m.def(
      "frames",
      [](const std::string& pattern, std::optional<long> first, std::optional<long> last) {
        const io::FrameSequence s = io::expand_frames(pattern, first, last);
        py::list frames;
        for (const io::FrameFile& f : s.frames) frames.append(py::make_tuple(f.index, f.path));
        return frames;
      },
      py::arg("pattern"), py::arg("first"), py::arg("last"), "A run's frames; see brink.frames.");
  m.def(
      "read_collection",
      [](const std::filesystem::path& path) {
        py::list entries;
        for (const io::CollectionEntry& e : io::read_collection(path))
          entries.append(py::make_tuple(e.time, e.file.string()));
        return entries;
      },
      py::arg("path"), "Reads a .pvd collection; see brink.read_collection.");
  m.def(
      "write_collection",
      [](const std::filesystem::path& path,
         const std::vector<std::pair<double, std::filesystem::path>>& items) {
        std::vector<io::CollectionEntry> entries;
        for (const auto& [time, file] : items) entries.push_back({time, file});
        io::write_collection(path, entries);
      },
      py::arg("path"), py::arg("entries"), "Writes a .pvd collection; see brink.write_collection.");
}

}  // namespace brink::python
