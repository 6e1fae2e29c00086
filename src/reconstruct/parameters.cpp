// reconstruct()'s options by name: the one table the CLI's flags, Python's keywords and their help
// texts come from, and the one place where a value given in units of rho becomes a length.
#include "registry/parameters.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "brink/error.hpp"
#include "brink/reconstruct.hpp"

namespace brink {
namespace {

using Kind = ParameterInfo::Kind;
using Unit = ReconstructParameter::Unit;
using Setter = std::function<void(ReconstructOptions&, const ParameterValue&, double)>;

struct Row {
  ReconstructParameter parameter;
  Setter set;  // the value already converted to a number (times rho for Unit::rho) where it is one
};

template <class T>
Setter store(std::optional<T> ReconstructOptions::*field) {
  return [field](ReconstructOptions& o, const ParameterValue&, double number) {
    o.*field = static_cast<T>(number);
  };
}

template <class Enum>
Setter store_word(std::optional<Enum> ReconstructOptions::*field,
                  std::vector<std::pair<std::string, Enum>> words) {
  return [field, words](ReconstructOptions& o, const ParameterValue& value, double) {
    const std::string word = std::get<std::string>(value);
    for (const auto& [w, e] : words)
      if (w == word) o.*field = e;
  };
}

const std::vector<std::pair<std::string, SurfaceKind>> kSurfaces = {{"apss", SurfaceKind::apss},
                                                                    {"imls", SurfaceKind::imls},
                                                                    {"poisson", SurfaceKind::poisson},
                                                                    {"colorfield", SurfaceKind::colorfield}};
const std::vector<std::pair<std::string, CurveField>> kCurveFields = {
    {"apss", CurveField::apss}, {"imls", CurveField::imls}, {"rbf", CurveField::rbf}};

template <class Enum>
std::vector<std::string> words_of(const std::vector<std::pair<std::string, Enum>>& words) {
  std::vector<std::string> out;
  for (const auto& [w, e] : words) out.push_back(w);
  return out;
}

constexpr double kHuge = 1e300;

const std::vector<Row>& rows() {
  static const std::vector<Row> table = [] {
    std::vector<Row> t;
    const auto add = [&](ReconstructParameter p, Setter set) { t.push_back({std::move(p), std::move(set)}); };
    add({"surface", "surface", Kind::choice, words_of(kSurfaces), Unit::none, "apss", 0, 0, 3,
         "3D: apss: spheres fitted to the boundary particles and their normals, evaluated in a narrow band "
         "around them, marching tetrahedra; imls: the same band with tangent planes averaged; poisson: "
         "Screened Poisson from the boundary particles and their normals; colorfield: marching through the "
         "SPH colour field of all particles (the usual SPH way)"},
        store_word(&ReconstructOptions::surface, kSurfaces));
    add({"curve_field", "curve-field", Kind::choice, words_of(kCurveFields), Unit::none, "apss", 0, 0, 2,
         "2D: the implicit function whose zero level set is the curve: apss (circles fitted locally), imls "
         "(tangent lines averaged) or rbf (the paper's global RBF, at most 4000 boundary particles)"},
        store_word(&ReconstructOptions::curve_field, kCurveFields));
    add({"cell_size",
         "cell-size",
         Kind::number,
         {},
         Unit::rho,
         "0.5 (3D), 0.25 (2D)",
         1e-3,
         10,
         0,
         "Grid spacing (apss, imls, colorfield, 2D curves) or finest cell (poisson without depth), in units "
         "of rho"},
        store(&ReconstructOptions::cell_size));
    add({"depth",
         "depth",
         Kind::integer,
         {},
         Unit::none,
         "the smallest whose finest cell is at most cell_size",
         1,
         14,
         3,
         "poisson: octree depth"},
        store(&ReconstructOptions::depth));
    add({"kernel",
         "kernel,surface-kernel,curve-kernel",
         Kind::number,
         {},
         Unit::rho,
         "0.5 (3D), 1 (2D)",
         1e-3,
         100,
         0,
         "apss, imls, 2D curves: width h of the Gaussian exp(-r^2/h^2), cut at 3h, in units of rho"},
        store(&ReconstructOptions::kernel));
    add({"band",
         "band",
         Kind::number,
         {},
         Unit::rho,
         "1 (3D), 2 (2D)",
         1e-3,
         100,
         0,
         "apss, imls, 2D curves: the field is computed within this distance of a boundary particle, in units "
         "of rho (3D: 1 to 3 x the kernel)"},
        store(&ReconstructOptions::band));
    add({"offset",
         "offset",
         Kind::number,
         {},
         Unit::length,
         "0 in 3D (through the centres, as the paper), half the particle spacing (estimated) in 2D",
         -kHuge,
         kHuge,
         0,
         "Distance from the boundary particles' centres out to the curve or surface, in the data's unit "
         "(apss, imls, 2D curves; |offset| below rho)"},
        store(&ReconstructOptions::offset));
    add({"min_component",
         "min-component",
         Kind::integer,
         {},
         Unit::none,
         "3",
         0,
         4294967295.0,
         3,
         "Drop mesh components that fewer than this many boundary particles are nearest to (0: keep all; "
         "apss and imls always keep a droplet of at most 20 particles)"},
        store(&ReconstructOptions::min_component));
    add({"particle_vertices",
         "particle-vertices",
         Kind::number,
         {},
         Unit::none,
         "0 (off)",
         0,
         0.99,
         3,
         "apss, imls: boundary particles farther than this from the mesh (in units of rho) are inserted "
         "into it as vertices, where the grid chamfers a crease (each insertion kept only where no "
         "triangle gets sharper than 5.5 degrees or crosses another)"},
        [](ReconstructOptions& o, const ParameterValue&, double x) { o.particle_vertices = x; });
    add({"particle_pull",
         "pull-to-particles",
         Kind::flag,
         {},
         Unit::none,
         "false",
         0,
         0,
         3,
         "apss, imls: pull the mesh onto the boundary particles (each one's offset from the mesh spread "
         "over the vertices near it, 3 rounds; a move shortened where a triangle would turn by over 45 "
         "degrees or get sharper than 5; a particle inside pulls inward only as far as the median of those "
         "near it, so that a wrongly flagged one does not dent it): creases the fits round off, thin parts' "
         "envelopes"},
        [](ReconstructOptions& o, const ParameterValue& v, double) { o.particle_pull = std::get<bool>(v); });
    add({"refine_rims",
         "refine-rims",
         Kind::flag,
         {},
         Unit::none,
         "false",
         0,
         0,
         3,
         "apss, imls: where the mesh bends by over 20 degrees between neighbours and the fit lies over "
         "0.06 rho from it (rims thinner than a grid cell, thin parts' envelopes), split its triangles "
         "(longest-edge bisection: no crack) and move their vertices onto the fit's zero set (0.1 to 1 "
         "cell; a move dropped where a triangle would turn by over 90 degrees, fold, get sharper than 5 "
         "or cross another); before --pull-to-particles"},
        [](ReconstructOptions& o, const ParameterValue& v, double) { o.refine_rims = std::get<bool>(v); });
    add({"recheck_triangles",
         "recheck-triangles",
         Kind::integer,
         {},
         Unit::none,
         "2000000",
         0,
         4e9,
         3,
         "apss, imls: on meshes of up to this many triangles (contoured; 0: never), the components where "
         "the sliver removal's unchecked edits pushed a film's sides through each other or folded the "
         "surface are done again with those edits checked against crossing"},
        [](ReconstructOptions& o, const ParameterValue&, double n) {
          o.recheck_triangles = static_cast<std::size_t>(n);
        });
    add({"normal_h",
         "normal-h",
         Kind::number,
         {},
         Unit::length,
         "rho",
         1e-300,
         kHuge,
         0,
         "Gaussian smoothing length of the boundary particles' normals, in the data's unit"},
        store(&ReconstructOptions::normal_h));
    add({"colorfield_h",
         "colorfield-h",
         Kind::number,
         {},
         Unit::length,
         "rho",
         1e-300,
         kHuge,
         3,
         "colorfield: the cubic spline's smoothing length (support 2h), in the data's unit"},
        store(&ReconstructOptions::colorfield_h));
    add({"iso",
         "iso",
         Kind::number,
         {},
         Unit::none,
         "0.5",
         1e-9,
         1 - 1e-9,
         3,
         "colorfield: the level of the normalised colour field, in (0, 1)"},
        store(&ReconstructOptions::iso));
    add({"vertex_normals",
         "normals",
         Kind::flag,
         {},
         Unit::none,
         "false",
         0,
         0,
         3,
         "3D: unit outward normals at the mesh vertices, from the field's gradient (apss, imls, colorfield; "
         "poisson: the triangles' area-weighted normals), after every cleanup"},
        [](ReconstructOptions& o, const ParameterValue& v, double) { o.vertex_normals = std::get<bool>(v); });
    add({"smooth",
         "smooth",
         Kind::integer,
         {},
         Unit::none,
         "0",
         0,
         1000,
         3,
         "3D: Taubin lambda/mu smoothing iterations (0: none), each component then moved along its normals "
         "to its volume before the smoothing"},
        [](ReconstructOptions& o, const ParameterValue&, double n) { o.smoothing = static_cast<int>(n); });
    add({"attribute_h",
         "attribute-h",
         Kind::number,
         {},
         Unit::rho,
         "1",
         1e-3,
         100,
         3,
         "3D: smoothing length h of the attribute interpolation, in units of rho (the support is 2h)"},
        store(&ReconstructOptions::attribute_h));
    add({"decimate",
         "decimate",
         Kind::number,
         {},
         Unit::rho,
         "no decimation",
         1e-6,
         10,
         3,
         "3D: decimate the mesh (edge collapses onto kept vertices) so that every vertex of the undecimated "
         "mesh and every edge of the result lie within this distance of the other mesh, in units of rho "
         "(e.g. 0.05)"},
        store(&ReconstructOptions::decimate));
    add({"threads",
         "threads",
         Kind::integer,
         {},
         Unit::none,
         "0 (all cores)",
         0,
         1024,
         0,
         "Worker threads; no result depends on it"},
        [](ReconstructOptions& o, const ParameterValue&, double n) { o.threads = static_cast<int>(n); });
    return t;
  }();
  return table;
}

std::vector<ReconstructParameter> parameters_of(const std::vector<Row>& table) {
  std::vector<ReconstructParameter> out;
  for (const Row& r : table) out.push_back(r.parameter);
  return out;
}

}  // namespace

std::span<const ReconstructParameter> reconstruct_parameters() {
  static const std::vector<ReconstructParameter> table = parameters_of(rows());
  return table;
}

void set_reconstruct_parameter(ReconstructOptions& options, std::string_view name,
                               const ParameterValue& value) {
  for (const Row& row : rows()) {
    const ReconstructParameter& p = row.parameter;
    if (p.name != name) continue;
    double number = 0.0;
    if (p.kind == Kind::number || p.kind == Kind::integer) {
      number = registry::as_number(name, value);
      if (p.kind == Kind::integer && number != std::floor(number))
        throw InputError(fmt::format("reconstruct: {} expects an integer (got {})", name, number));
      if (!(number >= p.min && number <= p.max))
        throw InputError(fmt::format("reconstruct: {} must be in [{}, {}]{} (got {})", name, p.min, p.max,
                                     p.unit == Unit::rho ? " rho" : "", number));
      if (p.unit == Unit::rho) {
        if (!(options.rho > 0.0 && std::isfinite(options.rho)))
          throw InputError(fmt::format("reconstruct: {} is in units of rho: set rho first", name));
        number *= options.rho;
      }
    } else if (p.kind == Kind::flag) {
      (void)registry::as_flag(name, value);
    } else {
      const std::string word = registry::as_word(name, value);
      if (std::find(p.choices.begin(), p.choices.end(), word) == p.choices.end())
        registry::throw_unknown_choice(name, word, p.choices);
      row.set(options, ParameterValue(word), 0.0);
      return;
    }
    row.set(options, p.kind == Kind::flag ? ParameterValue(registry::as_flag(name, value)) : value, number);
    return;
  }
  std::vector<std::string> names;
  for (const Row& r : rows()) names.push_back(r.parameter.name);
  throw InputError(
      fmt::format("reconstruct: unknown option '{}' (expected one of {})", name, fmt::join(names, ", ")));
}

}  // namespace brink
