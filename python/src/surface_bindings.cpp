// Normals at the boundary particles and surfaces from them (brink/surface.hpp, brink/normals.hpp).
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <cstring>

#include "array_views.hpp"
#include "bindings.hpp"
#include "brink/decimate.hpp"
#include "brink/error.hpp"
#include "brink/mesh_attributes.hpp"
#include "brink/mesh_io.hpp"
#include "brink/normals.hpp"
#include "brink/surface.hpp"
#include "guards.hpp"
#include "interrupts.hpp"
#include "surface_types.hpp"

namespace brink::python {

AttributeArrays particle_attributes(py::handle mapping, std::size_t n, const char* what) {
  AttributeArrays out;
  if (mapping.is_none()) return out;
  if (!py::isinstance<py::dict>(mapping))
    throw py::type_error(std::string(what) + " must be a dict of name -> (N,) or (N, k) arrays");
  for (const auto& [key, value] : py::reinterpret_borrow<py::dict>(mapping)) {
    const std::string name = py::str(key);
    const py::array original = py::array::ensure(value);
    if (!original || (original.ndim() != 1 && original.ndim() != 2))
      throw InputError("attributes: '" + name + "' must be a (N,) or (N, k) numeric array");
    if (static_cast<std::size_t>(original.shape(0)) != n)
      throw InputError("attributes: '" + name + "' has " + std::to_string(original.shape(0)) + " rows for " +
                       std::to_string(n) + " particles");
    const bool float32 = original.dtype().is(py::dtype::of<float>());
    auto& values = out.keep.emplace_back(
        py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(original));
    if (!values) throw InputError("attributes: '" + name + "' is not numeric");
    const int components = original.ndim() == 2 ? static_cast<int>(original.shape(1)) : 1;
    out.list.push_back({name, components, float32,
                        std::span<const double>(values.data(), static_cast<std::size_t>(values.size()))});
  }
  return out;
}

namespace {

py::dict attribute_dict(std::vector<MeshAttribute>&& attributes, std::size_t vertices) {
  py::dict d;
  for (MeshAttribute& a : attributes) {
    std::vector<py::ssize_t> shape = {static_cast<py::ssize_t>(vertices)};
    if (a.components != 1) shape.push_back(a.components);
    if (a.float32) {
      std::vector<float> narrow(a.values.begin(), a.values.end());
      d[py::str(a.name)] = adopt(std::move(narrow), py::dtype("float32"), shape);
    } else {
      d[py::str(a.name)] = adopt(std::move(a.values), py::dtype("float64"), shape);
    }
  }
  return d;
}

// The mesh arrays a Python call hands to write_mesh: normals (V, 3) or None, attributes as above.
void add_vertex_data(SurfaceMesh& mesh, py::handle normals, py::handle attributes) {
  if (!normals.is_none()) {
    const Points n = points_view(normals);
    if (n.dim != 3 || n.coordinates.size() != mesh.vertices.size())
      throw InputError("mesh: normals must be a (V, 3) array, one row per vertex");
    mesh.normals.assign(n.coordinates.begin(), n.coordinates.end());
  }
  const AttributeArrays a = particle_attributes(attributes, mesh.vertex_count(), "attributes");
  for (const ParticleAttribute& p : a.list)
    mesh.attributes.push_back(
        {p.name, p.components, p.float32, std::vector<double>(p.values.begin(), p.values.end())});
}

py::dict stats_dict(const SurfaceStats& s) {
  py::dict d;
  d["depth"] = s.depth;
  d["input_points"] = s.input_points;
  d["sheet_points"] = s.sheet_points;
  d["removed_components"] = s.removed_components;
  d["bridged_components"] = s.bridged_components;
  d["removed_triangles"] = s.removed_triangles;
  d["split_vertices"] = s.split_vertices;
  d["field_values"] = s.field_values;
  d["colour_field_normals"] = s.colour_field_normals;
  d["reconstruction_seconds"] = s.reconstruction_seconds;
  d["cleanup_seconds"] = s.cleanup_seconds;
  d["face_normal_vertices"] = s.face_normal_vertices;
  d["normal_seconds"] = s.normal_seconds;
  d["taubin_volume_change"] = s.taubin_volume_change;
  d["smoothed_volume_change"] = s.smoothed_volume_change;
  d["smoothing_largest_move"] = s.smoothing_largest_move;
  return d;
}

}  // namespace

Mesh to_python(SurfaceMesh&& mesh, const SurfaceStats& stats) {
  const auto vertices = static_cast<py::ssize_t>(mesh.vertex_count());
  const auto triangles = static_cast<py::ssize_t>(mesh.triangle_count());
  Mesh m;
  m.vertices = adopt(std::move(mesh.vertices), py::dtype("float64"), {vertices, 3});
  m.triangles = adopt(std::move(mesh.triangles), py::dtype("uint32"), {triangles, 3});
  m.stats = stats_dict(stats);
  if (!mesh.normals.empty()) m.normals = adopt(std::move(mesh.normals), py::dtype("float64"), {vertices, 3});
  m.attributes = attribute_dict(std::move(mesh.attributes), static_cast<std::size_t>(vertices));
  return m;
}

namespace {

SurfaceMesh mesh_of(py::handle vertices, py::handle triangles) {
  const Points v = points_view(vertices);
  if (v.dim != 3) throw py::value_error("vertices must be a (V, 3) array");
  auto t = py::array_t<std::uint32_t, py::array::c_style | py::array::forcecast>::ensure(triangles);
  if (!t || t.ndim() != 2 || t.shape(1) != 3)
    throw py::value_error("triangles must be a (T, 3) integer array");
  SurfaceMesh mesh;
  mesh.vertices.assign(v.coordinates.begin(), v.coordinates.end());
  mesh.triangles.assign(t.data(), t.data() + t.size());
  return mesh;
}

}  // namespace

void register_surface(py::module_& m) {
  py::class_<Mesh>(m, "Mesh", R"doc(
A triangle mesh in the particles' coordinates.

Attributes:
    vertices: (V, 3) float64 array.
    triangles: (T, 3) uint32 array of vertex indices, counter-clockwise seen from outside the fluid (the
        right-hand normal points out of the fluid, into a cavity for a cavity's surface).
    stats: dict of what the reconstruction did: depth, input_points, sheet_points, removed_components,
        bridged_components (joined to a component they nearly touched), removed_triangles, split_vertices,
        colour_field_normals (boundary particles whose colour-field normal the surface computed itself: the
        rest took their planes' normals), reconstruction_seconds, cleanup_seconds, face_normal_vertices, normal_seconds, taubin_volume_change,
        smoothed_volume_change (relative), smoothing_largest_move.
    normals: (V, 3) float64 unit outward vertex normals (vertex_normals=True), else None.
    attributes: dict of the particle attributes interpolated onto the vertices (interpolate_attributes=),
        name -> (V,) or (V, k) array, float32 where the particles' array was float32, else float64.
)doc")
      .def_readonly("vertices", &Mesh::vertices)
      .def_readonly("triangles", &Mesh::triangles)
      .def_readonly("stats", &Mesh::stats)
      .def_readonly("normals", &Mesh::normals)
      .def_readonly("attributes", &Mesh::attributes)
      .def("__repr__", [](const Mesh& mesh) {
        return "<brink.Mesh " + std::to_string(mesh.vertices.shape(0)) + " vertices, " +
               std::to_string(mesh.triangles.shape(0)) + " triangles>";
      });

  m.def(
      "boundary_normals",
      [](py::handle points, py::handle flags, double rho, double h, double support, int threads) {
        const Points view = points_view(points);
        const Flags boundary = flags_view(flags, "is_boundary");
        NormalOptions options;
        options.rho = rho;
        options.h = h;
        options.support = support;
        options.threads = threads;
        std::vector<double> normals;
        {
          const InterruptOnSignals interrupt;
          py::gil_scoped_release release;
          normals = boundary_normals(view.coordinates, view.dim, boundary.values, options);
        }
        const auto count = static_cast<py::ssize_t>(view.coordinates.size() / view.dim);
        return adopt(std::move(normals), py::dtype("float64"), {count, view.dim});
      },
      py::arg("points"), py::arg("is_boundary"), py::arg("rho"), py::arg("h"), py::arg("support"),
      py::arg("threads"), "Outward normals at the boundary particles; see brink.boundary_normals.");

  m.def(
      "inspect_mesh",
      [](py::handle vertices, py::handle triangles, bool self_intersections) {
        const MeshTopology t =
            inspect_mesh(mesh_of(vertices, triangles), {.self_intersections = self_intersections});
        py::dict d;
        d["vertices"] = t.vertices;
        d["triangles"] = t.triangles;
        d["edges"] = t.edges;
        d["boundary_edges"] = t.boundary_edges;
        d["non_manifold_edges"] = t.non_manifold_edges;
        d["misoriented_edges"] = t.misoriented_edges;
        d["non_manifold_vertices"] = t.non_manifold_vertices;
        d["degenerate_triangles"] = t.degenerate_triangles;
        d["components"] = t.components;
        d["euler_characteristic"] = t.euler_characteristic;
        d["volume"] = t.volume;
        d["area"] = t.area;
        d["closed"] = t.closed();
        d["manifold"] = t.manifold();
        d["min_angle_degrees"] = t.min_angle_degrees;
        d["shortest_edge_ratio"] = t.shortest_edge_ratio;
        d["zero_area_triangles"] = t.zero_area_triangles;
        d["near_degenerate_triangles"] = t.near_degenerate_triangles;
        if (t.self_intersecting_pairs >= 0)
          d["self_intersecting_pairs"] = t.self_intersecting_pairs;
        else
          d["self_intersecting_pairs"] = py::none();  // not asked for, or not a polygon mesh
        d["watertight"] = t.watertight();
        return d;
      },
      py::arg("vertices"), py::arg("triangles"), py::arg("self_intersections"),
      "Topology of a triangle mesh; see brink.inspect_mesh.");

  m.def(
      "write_mesh",
      [](const std::filesystem::path& path, py::handle vertices, py::handle triangles,
         const std::string& format, py::handle normals, py::handle attributes) {
        SurfaceMesh mesh = mesh_of(vertices, triangles);
        // brink's readers refuse non-finite positions, so a mesh of them is not written (issue 27 #13).
        for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
          if (!std::isfinite(mesh.vertices[i]))
            throw InputError(path.string() + ": vertex " + std::to_string(i / 3) + ": coordinate " +
                             "xyz"[i % 3] + " is " + std::to_string(mesh.vertices[i]) +
                             ": brink writes only finite vertices");
        add_vertex_data(mesh, normals, attributes);
        py::gil_scoped_release release;
        io::write_mesh(path, mesh, format);
      },
      py::arg("path"), py::arg("vertices"), py::arg("triangles"), py::arg("format"), py::arg("normals"),
      py::arg("attributes"), "Writes a triangle mesh; see brink.write_mesh.");

  m.def(
      "decimate_mesh",
      [](py::handle vertices, py::handle triangles, py::handle normals, py::handle attributes,
         double max_error, double target_fraction, double min_angle_degrees, bool exact_envelope) {
        SurfaceMesh mesh = mesh_of(vertices, triangles);
        add_vertex_data(mesh, normals, attributes);
        DecimateStats st;
        SurfaceMesh out;
        {
          py::gil_scoped_release release;
          out = decimate_mesh(mesh,
                              {.max_error = max_error,
                               .target_fraction = target_fraction,
                               .min_angle_degrees = min_angle_degrees,
                               .exact_envelope = exact_envelope},
                              &st);
        }
        Mesh m = to_python(std::move(out), SurfaceStats{});
        py::dict d;
        d["triangles_before"] = st.triangles_before;
        d["triangles_after"] = st.triangles_after;
        d["vertices_before"] = st.vertices_before;
        d["vertices_after"] = st.vertices_after;
        d["volume_before"] = st.volume_before;
        d["volume_after"] = st.volume_after;
        d["min_angle_before"] = st.min_angle_before;
        d["min_angle_after"] = st.min_angle_after;
        d["collapses"] = st.collapses;
        d["input_vertex_error"] = st.input_vertex_error;
        d["seconds"] = st.seconds;
        const auto kept = static_cast<py::ssize_t>(st.kept_vertices.size());
        d["kept_vertices"] = adopt(std::move(st.kept_vertices), py::dtype("uint32"), {kept});
        m.stats = d;
        return m;
      },
      py::arg("vertices"), py::arg("triangles"), py::arg("normals"), py::arg("attributes"),
      py::arg("max_error"), py::arg("target_fraction"), py::arg("min_angle_degrees"),
      py::arg("exact_envelope"), "A decimated mesh; see brink.decimate_mesh.");

  m.def(
      "interpolate_attributes",
      [](py::handle vertices, py::handle points, py::handle attributes, double rho, double h, int threads) {
        SurfaceMesh mesh = mesh_of(vertices, py::array_t<std::uint32_t>(std::vector<py::ssize_t>{0, 3}));
        const Points view = points_view(points);
        const AttributeArrays particle =
            particle_attributes(attributes, view.coordinates.size() / view.dim, "attributes");
        {
          py::gil_scoped_release release;
          interpolate_attributes(mesh, view.coordinates, view.dim, particle.list,
                                 {.rho = rho, .h = h, .threads = threads});
        }
        return attribute_dict(std::move(mesh.attributes), mesh.vertex_count());
      },
      py::arg("vertices"), py::arg("points"), py::arg("attributes"), py::arg("rho"), py::arg("h"),
      py::arg("threads"),
      "Particle attributes interpolated onto vertices; see brink.interpolate_attributes.");
}

}  // namespace brink::python
