// decimate_mesh(): half-edge collapses by CGAL's Surface_mesh_simplification, bounded by CollapseBound
// (and, when asked, by the input mesh's polyhedral envelope as well).
#include "brink/decimate.hpp"

#include <CGAL/Surface_mesh_simplification/Edge_collapse_visitor_base.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Bounded_normal_change_filter.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_ratio_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Polyhedral_envelope_filter.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <numbers>

#include "brink/error.hpp"
#include "surface/decimate_bound.hpp"

namespace brink {
namespace {

namespace SMS = CGAL::Surface_mesh_simplification;
using Kernel = surface::DecimateKernel;
using Point = surface::DecimatePoint;
using Mesh = surface::DecimateMesh;
using Vertex = Mesh::Vertex_index;
using Profile = SMS::Edge_profile<Mesh>;

// The smallest angle of the triangle (degrees); 0 for one with a zero-length edge.
double min_angle(const Point& a, const Point& b, const Point& c) {
  const std::array<Point, 3> p = {a, b, c};
  double smallest = 180.0;
  for (int k = 0; k < 3; ++k) {
    const Kernel::Vector_3 u = p[(k + 1) % 3] - p[k], w = p[(k + 2) % 3] - p[k];
    const double s = std::sqrt(CGAL::to_double(CGAL::cross_product(u, w).squared_length()));
    smallest = std::min(smallest, std::atan2(s, CGAL::to_double(u * w)) * 180.0 / std::numbers::pi);
  }
  return smallest;
}

// Sums of squared distances of the edge's two endpoints to the planes of the triangles around it.
std::array<double, 2> plane_errors(const Profile& profile) {
  std::array<double, 2> sum = {0.0, 0.0};
  const auto& vpm = profile.vertex_point_map();
  for (const Profile::Triangle& t : profile.triangles()) {
    const Point &a = get(vpm, t.v0), &b = get(vpm, t.v1), &c = get(vpm, t.v2);
    const Kernel::Vector_3 n = CGAL::cross_product(b - a, c - a);
    const double nn = CGAL::to_double(n.squared_length());
    if (!(nn > 0.0)) continue;  // no plane
    for (int e = 0; e < 2; ++e) {
      const double d = CGAL::to_double(((e == 0 ? profile.p0() : profile.p1()) - a) * n);
      sum[e] += d * d / nn;
    }
  }
  return sum;
}

// The plane errors of the last edge asked for: the cost, the placement, the filter and the visitor
// ask for them one after the other for the same edge, with no collapse between (a collapse changes
// the count that stamps the entry).
struct PlaneErrorCache {
  const surface::CollapseBound* bound = nullptr;
  Mesh::Halfedge_index edge;
  std::size_t stamp = std::numeric_limits<std::size_t>::max();
  std::array<double, 2> errors{};
  const std::array<double, 2>& operator()(const Profile& profile) {
    if (profile.v0_v1() != edge || bound->collapses() != stamp) {
      errors = plane_errors(profile);
      edge = profile.v0_v1();
      stamp = bound->collapses();
    }
    return errors;
  }
};

// 0: keep v0, 1: keep v1 (ties to v0, so that the choice is the same each time it is asked).
int kept_endpoint(const Profile& profile, PlaneErrorCache& cache) {
  const auto& e = cache(profile);
  return e[1] < e[0] ? 1 : 0;
}

struct HalfEdgePlacement {
  PlaneErrorCache* cache = nullptr;
  boost::optional<Point> operator()(const Profile& profile) const {
    return kept_endpoint(profile, *cache) == 0 ? profile.p0() : profile.p1();
  }
};

// The kept endpoint's plane error; a small share of the squared length orders the collapses where the
// surface is flat (all plane errors 0), shortest edges first.
struct PlaneErrorCost {
  PlaneErrorCache* cache = nullptr;
  boost::optional<double> operator()(const Profile& profile, const boost::optional<Point>& placement) const {
    if (!placement) return boost::none;
    const auto& e = (*cache)(profile);
    return std::min(e[0], e[1]) + 1e-3 * CGAL::to_double(CGAL::squared_distance(profile.p0(), profile.p1()));
  }
};

// Refuses a collapse whose new triangles (the placement with each edge of the link) have an angle below
// `degrees`, unless one of the triangles they replace had a smaller one; and any zero-area result.
struct MinAngleFilter {
  double degrees = 5.0;
  boost::optional<Point> operator()(const Profile& profile, boost::optional<Point> op) const {
    if (!op) return op;
    const auto& vpm = profile.vertex_point_map();
    const auto& link = profile.link();
    double after = 180.0;
    Point previous = get(vpm, link.back());
    for (const Vertex w : link) {
      const Point& pw = get(vpm, w);
      after = std::min(after, min_angle(*op, previous, pw));
      previous = pw;
    }
    if (!(after > 0.0)) return boost::none;
    if (after >= degrees) return op;
    double before = 180.0;
    for (const Profile::Triangle& t : profile.triangles())
      before = std::min(before, min_angle(get(vpm, t.v0), get(vpm, t.v1), get(vpm, t.v2)));
    return after > before ? op : boost::none;
  }
};

// Refuses a collapse that CollapseBound refuses, after the base filter's tests.
template <class Base>
struct TrackedBoundFilter {
  surface::CollapseBound* bound = nullptr;
  PlaneErrorCache* cache = nullptr;
  Base base;
  boost::optional<Point> operator()(const Profile& profile, boost::optional<Point> op) const {
    op = base(profile, op);
    if (!op) return op;
    const bool keep0 = kept_endpoint(profile, *cache) == 0;
    return bound->allows(profile.surface_mesh(), keep0 ? profile.v1() : profile.v0(),
                         keep0 ? profile.v0() : profile.v1())
               ? op
               : boost::none;
  }
};

// Carries the input vertex index over to the vertex a collapse leaves, and the bound's assignments.
struct KeepIndexVisitor : SMS::Edge_collapse_visitor_base<Mesh> {
  Mesh::Property_map<Vertex, std::uint32_t> input_index;
  surface::CollapseBound* bound = nullptr;
  PlaneErrorCache* cache = nullptr;
  std::uint32_t* pending = nullptr;  // a pointer: edge_collapse works on a copy of the visitor
  void OnCollapsing(const Profile& profile, const boost::optional<Point>&) {
    *pending = input_index[kept_endpoint(profile, *cache) == 0 ? profile.v0() : profile.v1()];
  }
  void OnCollapsed(const Profile& profile, const Vertex& v) {
    input_index[v] = *pending;
    bound->commit(profile.surface_mesh(), v);
  }
};

template <class Filter>
void collapse(Mesh& m, const DecimateOptions& options, const Filter& filter,
              const KeepIndexVisitor& visitor) {
  const auto parameters = CGAL::parameters::get_cost(PlaneErrorCost{visitor.cache})
                              .get_placement(HalfEdgePlacement{visitor.cache})
                              .filter(filter)
                              .visitor(visitor);
  if (options.target_fraction > 0.0 && options.target_fraction < 1.0)
    SMS::edge_collapse(m, SMS::Count_ratio_stop_predicate<Mesh>(options.target_fraction), parameters);
  else if (options.target_fraction == 0.0)
    SMS::edge_collapse(m, SMS::Count_stop_predicate<Mesh>(0), parameters);
}

void check(const SurfaceMesh& mesh, const DecimateOptions& o) {
  if (!(o.max_error > 0.0 && std::isfinite(o.max_error)))
    throw InputError(
        fmt::format("decimate_mesh: max_error must be a finite number > 0 (got {})", o.max_error));
  if (!(o.target_fraction >= 0.0 && o.target_fraction <= 1.0))
    throw InputError(
        fmt::format("decimate_mesh: target_fraction must be in [0, 1] (got {})", o.target_fraction));
  if (!(o.min_angle_degrees >= 0.0 && o.min_angle_degrees <= 30.0))
    throw InputError(
        fmt::format("decimate_mesh: min_angle_degrees must be in [0, 30] (got {})", o.min_angle_degrees));
  if (mesh.vertices.size() % 3 != 0 || mesh.triangles.size() % 3 != 0)
    throw InputError("decimate_mesh: vertices and triangles must hold 3 values each");
  if (mesh.vertex_count() >= std::numeric_limits<std::uint32_t>::max())
    throw InputError("decimate_mesh: too many vertices");
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
    if (mesh.triangles[i] >= mesh.vertex_count())
      throw InputError(fmt::format("decimate_mesh: triangle {} names vertex {}, of {}", i / 3,
                                   mesh.triangles[i], mesh.vertex_count()));
}

// The input as a CGAL mesh with each vertex's input index, and its topology; InputError where it is
// not closed and manifold.
Mesh to_cgal(const SurfaceMesh& mesh, Mesh::Property_map<Vertex, std::uint32_t>& input_index,
             MeshTopology& top) {
  top = inspect_mesh(mesh, {.self_intersections = false});
  if (!top.manifold())
    throw InputError(fmt::format(
        "decimate_mesh: the mesh must be closed and manifold ({} boundary, {} non-manifold, {} misoriented "
        "edges, {} non-manifold vertices, {} repeated-vertex triangles)",
        top.boundary_edges, top.non_manifold_edges, top.misoriented_edges, top.non_manifold_vertices,
        top.degenerate_triangles));
  Mesh m;
  input_index = m.add_property_map<Vertex, std::uint32_t>("v:input", 0).first;
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    const Vertex added =
        m.add_vertex(Point(mesh.vertices[3 * v], mesh.vertices[3 * v + 1], mesh.vertices[3 * v + 2]));
    input_index[added] = static_cast<std::uint32_t>(v);
  }
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const std::uint32_t* c = &mesh.triangles[3 * t];
    if (m.add_face(Vertex(c[0]), Vertex(c[1]), Vertex(c[2])) == Mesh::null_face())
      throw InputError(fmt::format("decimate_mesh: triangle {} does not fit a manifold polygon mesh", t));
  }
  return m;
}

// The collapsed mesh back in brink's arrays, every value of a kept vertex copied from the input.
SurfaceMesh from_cgal(const Mesh& m, const Mesh::Property_map<Vertex, std::uint32_t>& input_index,
                      const SurfaceMesh& input, std::vector<std::uint32_t>& kept) {
  std::vector<std::uint32_t> output_index(m.number_of_vertices() + m.number_of_removed_vertices(),
                                          std::numeric_limits<std::uint32_t>::max());
  kept.clear();
  for (const Vertex v : m.vertices()) {
    if (m.is_isolated(v)) continue;
    output_index[v.idx()] = static_cast<std::uint32_t>(kept.size());
    kept.push_back(input_index[v]);
  }
  SurfaceMesh out;
  out.vertices.reserve(3 * kept.size());
  for (const std::uint32_t k : kept)
    out.vertices.insert(out.vertices.end(), &input.vertices[3 * std::size_t(k)],
                        &input.vertices[3 * std::size_t(k) + 3]);
  if (!input.normals.empty())
    for (const std::uint32_t k : kept)
      out.normals.insert(out.normals.end(), &input.normals[3 * std::size_t(k)],
                         &input.normals[3 * std::size_t(k) + 3]);
  for (const MeshAttribute& a : input.attributes) {
    MeshAttribute b{a.name, a.components, a.float32, {}};
    const std::size_t c = static_cast<std::size_t>(a.components);
    b.values.reserve(c * kept.size());
    for (const std::uint32_t k : kept)
      b.values.insert(b.values.end(), &a.values[c * k], &a.values[c * k + c]);
    out.attributes.push_back(std::move(b));
  }
  out.triangles.reserve(3 * m.num_faces());
  for (const Mesh::Face_index f : m.faces())
    for (const Vertex v : m.vertices_around_face(m.halfedge(f)))
      out.triangles.push_back(output_index[v.idx()]);
  return out;
}

}  // namespace

SurfaceMesh decimate_mesh(const SurfaceMesh& mesh, const DecimateOptions& options, DecimateStats* stats) {
  const auto start = std::chrono::steady_clock::now();
  check(mesh, options);
  for (const MeshAttribute& a : mesh.attributes)
    if (a.components < 1 || a.values.size() != std::size_t(a.components) * mesh.vertex_count())
      throw InputError(fmt::format("decimate_mesh: attribute '{}' does not hold {} values per vertex", a.name,
                                   a.components));
  if (!mesh.normals.empty() && mesh.normals.size() != mesh.vertices.size())
    throw InputError("decimate_mesh: normals must be empty or 3 per vertex");
  Mesh::Property_map<Vertex, std::uint32_t> input_index;
  MeshTopology before;
  Mesh m = to_cgal(mesh, input_index, before);

  // Innermost first: the cheap angle and normal tests, the tracked bound, then (when asked) the
  // envelope's exact ones.
  surface::CollapseBound bound(mesh, m, input_index, options.max_error);
  std::uint32_t pending = 0;
  KeepIndexVisitor visitor;
  visitor.input_index = input_index;
  visitor.bound = &bound;
  visitor.pending = &pending;
  PlaneErrorCache cache{&bound, {}, std::numeric_limits<std::size_t>::max(), {}};
  visitor.cache = &cache;
  using NormalFilter = SMS::Bounded_normal_change_filter<MinAngleFilter>;
  const TrackedBoundFilter<NormalFilter> tracked{&bound, &cache,
                                                 NormalFilter(MinAngleFilter{options.min_angle_degrees})};
  if (options.exact_envelope)
    collapse(
        m, options,
        SMS::Polyhedral_envelope_filter<Kernel, TrackedBoundFilter<NormalFilter>>(options.max_error, tracked),
        visitor);
  else
    collapse(m, options, tracked, visitor);

  std::vector<std::uint32_t> kept;
  SurfaceMesh out = from_cgal(m, input_index, mesh, kept);
  if (stats) {
    const MeshTopology after = inspect_mesh(out, {.self_intersections = false});
    stats->triangles_before = mesh.triangle_count();
    stats->triangles_after = out.triangle_count();
    stats->vertices_before = before.vertices;
    stats->vertices_after = out.vertex_count();
    stats->volume_before = before.volume;
    stats->volume_after = after.volume;
    stats->min_angle_before = before.min_angle_degrees;
    stats->min_angle_after = after.min_angle_degrees;
    stats->kept_vertices = std::move(kept);
    stats->collapses = bound.collapses();
    stats->input_vertex_error = bound.largest_vertex_error(m);
    stats->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return out;
}

}  // namespace brink
