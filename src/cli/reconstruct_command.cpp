// brink reconstruct: the free surface of one frame or of a simulation's frames as a triangle mesh:
// detect (any method) -> normals -> the narrow-band APSS surface (or IMLS, or Screened Poisson) ->
// cleanup; or the colour-field baseline.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "brink/error.hpp"
#include "brink/features.hpp"
#include "brink/formats.hpp"
#include "brink/io.hpp"
#include "brink/mesh_io.hpp"
#include "brink/surface.hpp"
#include "cli/batch.hpp"
#include "cli/commands.hpp"
#include "cli/common_options.hpp"
#include "cli/frame_patterns.hpp"
#include "cli/frame_times.hpp"
#include "cli/mesh_quality_summary.hpp"
#include "cli/mpi_cli.hpp"
#include "cli/paths.hpp"
#include "cli/progress.hpp"
#include "cli/reconstruct_curves_2d.hpp"
#include "io/atomic_file.hpp"
#include "not_built.hpp"

namespace brink::cli {
namespace {

namespace fs = std::filesystem;

struct ReconstructArgs {
  std::vector<std::string> inputs;
  std::string output;
  std::string output_dir;
  std::string output_format = "ply";
  std::string method = "hpr";
  std::string surface = "apss";
  int depth = 0;
  double cell_size = 0.5;
  std::size_t min_component = SurfaceOptions{}.min_component;
  double normal_h = 0.0;
  double kernel = 0.0;  // units of rho; 0: SurfaceOptions' default
  double band = 0.0;    // units of rho; 0: SurfaceOptions' default
  bool vertex_normals = false;
  int smoothing = 0;
  std::vector<std::string> attributes;  // to interpolate onto the vertices
  double attribute_h = 0.0;             // units of rho; 0: 1
  bool quiet = false;
  bool keep_going = false;
  bool check_mesh = false;
  bool output_format_given = false;
  std::string frames;
  CommonArgs common;
  CurveArgs curve;  // 2D data
};

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// Whether an output can hold what --normals and --interpolate-attributes add (before any work).
void check_vertex_data(const ReconstructArgs& args, const fs::path& out) {
  const std::string format = io::mesh_format_of(out);
  if (format.empty()) return;  // a 2D curve output: refused once the data is read as 2D
  if (args.vertex_normals && !io::mesh_format_holds(format, io::MeshData::normals))
    throw InputError(fmt::format("{}: --normals: STL holds facet normals only; write {}", out.string(),
                                 io::alternatives(io::extensions_holding(&io::FileFormat::mesh_normals))));
  if (!args.attributes.empty() && !io::mesh_format_holds(format, io::MeshData::attributes))
    throw InputError(
        fmt::format("{}: --interpolate-attributes: {} cannot hold vertex attributes; write {}", out.string(),
                    format == "obj" ? "OBJ" : "STL",
                    io::alternatives(io::extensions_holding(&io::FileFormat::mesh_attributes))));
}

// Output names, checked before any work: a mesh extension, no input overwritten, no two alike; the
// .pvd of a .vtp series too.
std::vector<fs::path> surface_paths(const ReconstructArgs& args, const std::vector<InputFrame>& frames,
                                    const std::function<fs::path(const std::vector<fs::path>&)>& collection) {
  const std::vector<fs::path> outputs = output_paths(
      frames, args.output, args.output_dir, args.output_format_given ? args.output_format : "",
      [&](const std::string& input) {
        return fs::path(args.output_dir) / (fs::path(input).stem().string() + "." + args.output_format);
      });
  ReadFiles reads;  // a .pvtu input's pieces too: one may be a .vtp, a surface extension
  for (const auto& in : frames) reads.add_input(in.path, args.common.input_format);
  std::set<fs::path> seen;
  for (const fs::path& out : outputs) {
    if (io::mesh_format_of(out).empty() && !is_curve_path(out))
      throw InputError(fmt::format("{}: unknown surface extension '{}' (expected {}; 2D: {})", out.string(),
                                   out.extension().string(), io::extensions_for(&io::FileFormat::mesh_as, ", "),
                                   io::extensions_for(&io::FileFormat::curves_as, ", ")));
    if (!seen.insert(fs::weakly_canonical(out)).second)
      throw InputError(fmt::format("{}: two surfaces would be written to the same file", out.string()));
    reads.refuse_overwrite(out);
    io::refuse_special_target(out);  // as the writer would, but before any work
    check_vertex_data(args, out);
  }
  if (const fs::path pvd = collection(outputs); !pvd.empty()) {
    if (seen.count(fs::weakly_canonical(pvd)))
      throw InputError(fmt::format("{}: a surface would be written over the series' .pvd", pvd.string()));
    reads.refuse_overwrite(pvd);
    io::refuse_special_target(pvd);
  }
  return outputs;
}

// One frame: detect, then curves (2D) or a mesh (3D), written to `output`.
FrameTally reconstruct_frame(const ReconstructArgs& args, const std::string& input, const fs::path& output,
                             bool colorfield, Method method, BoundaryFinder& finder,
                             const std::function<void(const std::string&)>& show,
                             std::optional<double>& time) {
  const io::ParticleData data = read_input(input, args.common);
  time = data.time;
  if (data.dim == 2 && !colorfield && (args.vertex_normals || !args.attributes.empty()))
    throw InputError(
        fmt::format("{}: --normals and --interpolate-attributes are for 3D meshes; this file is 2D "
                    "(closed curves)",
                    input));
  const auto start = std::chrono::steady_clock::now();
  SurfaceOptions surface;
  surface.rho = args.common.rho_for(data, input);
  surface.method = args.surface == "poisson" ? SurfaceMethod::poisson
                   : args.surface == "imls"  ? SurfaceMethod::imls
                                             : SurfaceMethod::apss;
  surface.kernel_radius = args.kernel * surface.rho;
  surface.band_radius = args.band * surface.rho;
  if (!std::isnan(args.curve.offset)) surface.offset = args.curve.offset;
  surface.depth = args.depth;
  surface.cell_size = args.cell_size;
  surface.min_component = args.min_component;
  surface.threads = args.common.threads;
  surface.vertex_normals = args.vertex_normals;
  surface.smoothing = args.smoothing;
  const MethodOptions detector = args.common.options(method, surface.rho);
  std::size_t boundary = 0;
  if (data.dim == 2 && !colorfield) {  // curves, not a mesh
    const std::string detail = naming_file(input, [&] {
      const MethodResult found = finder.run(data.coordinates, data.dim, detector);
      boundary = found.boundary_count;
      return fmt::format("{} boundary; detect {:.3f} s, ", found.boundary_count, found.seconds) +
             reconstruct_curves_2d(data, found.is_boundary, surface.rho, args.normal_h, surface.threads,
                                   args.curve, output);
    });
    show(fmt::format("{}: {} particles, {}; {:.3f} s -> {}", input, data.size(), detail, seconds_since(start),
                     output.string()));
    warn_boundary_fraction(input, boundary, data.size(), surface.rho);
    return {data.size(), boundary};
  }
  SurfaceStats stats;
  std::string detail;
  SurfaceMesh mesh = naming_file(input, [&] {
    if (colorfield) {
      SurfaceMesh m = colorfield_surface(data.coordinates, data.dim,
                                         {.rho = surface.rho,
                                          .cell_size = surface.cell_size,
                                          .threads = surface.threads,
                                          .vertex_normals = surface.vertex_normals,
                                          .smoothing = surface.smoothing},
                                         &stats);
      detail = fmt::format("colour field {:.3f} s", stats.reconstruction_seconds);
      return m;
    }
    // Without Open3D, before the detection and normals that Poisson would then waste.
    if (surface.method == SurfaceMethod::poisson && !has_feature("open3d"))
      throw_not_built("open3d", "surface: Screened Poisson");
    const MethodResult found = finder.run(data.coordinates, data.dim, detector);
    boundary = found.boundary_count;
    const auto t = std::chrono::steady_clock::now();
    const std::vector<double> normals =
        boundary_normals(data.coordinates, data.dim, found.is_boundary,
                         {.rho = surface.rho, .h = args.normal_h, .threads = surface.threads});
    const double normal_seconds = seconds_since(t);
    SurfaceMesh m =
        reconstruct_surface(data.coordinates, data.dim, found.is_boundary, normals, surface, &stats);
    const std::string how = surface.method == SurfaceMethod::poisson
                                ? fmt::format("Poisson depth {}", stats.depth)
                                : args.surface;
    detail = fmt::format("{} boundary; detect {:.3f} s, normals {:.3f} s, {} {:.3f} s, cleanup {:.3f} s",
                         found.boundary_count, found.seconds, normal_seconds, how,
                         stats.reconstruction_seconds, stats.cleanup_seconds);
    return m;
  });
  if (args.smoothing > 0)
    detail += fmt::format(", smoothed x{} (volume {:+.2e} by Taubin, {:+.1e} corrected; moves up to {:.3g})",
                          args.smoothing, stats.taubin_volume_change, stats.smoothed_volume_change,
                          stats.smoothing_largest_move);
  if (args.vertex_normals)
    detail += fmt::format(", vertex normals {:.3f} s ({} from the triangles)", stats.normal_seconds,
                          stats.face_normal_vertices);
  if (!args.attributes.empty()) {
    const InterpolationStats interpolated = naming_file(input, [&] {
      return io::interpolate_attributes(
          mesh, data, args.attributes,
          {.rho = surface.rho, .h = args.attribute_h * surface.rho, .threads = surface.threads});
    });
    detail += fmt::format(", attributes {:.3f} s", interpolated.seconds);
    if (interpolated.vertices_without_support > 0)
      detail += fmt::format(" ({} vertices without a particle within 2h took the nearest's)",
                            interpolated.vertices_without_support);
  }
  io::write_mesh(output, mesh);
  const MeshTopology t = inspect_mesh(mesh, {.self_intersections = args.check_mesh});
  show(fmt::format(
      "{}: {} particles, {}; {} triangles, {}, {} component{}, volume {:.6g}; {}; {:.3f} s -> {}", input,
      data.size(), detail, t.triangles,
      t.manifold() ? "closed manifold" : (t.closed() ? "closed" : "NOT closed"), t.components,
      t.components == 1 ? "" : "s", t.volume, triangle_quality(t), seconds_since(start), output.string()));
  if (!colorfield) warn_boundary_fraction(input, boundary, data.size(), surface.rho);
  return {data.size(), boundary};
}

void run_reconstruct(const ReconstructArgs& args) {
  const std::vector<InputFrame> frames = expand_inputs(args.inputs, frame_range(args.frames));
  // With --output-dir and .vtp outputs: a .pvd of the frames (ParaView's time series).
  Frames named;
  for (const auto& frame : frames) named.files.push_back(frame.path);
  std::optional<CollectionOutput> collection;
  const std::vector<fs::path> outputs = surface_paths(args, frames, [&](const std::vector<fs::path>& paths) {
    collection.emplace(args.output_dir, named, args.output_dir.empty() ? std::vector<fs::path>{} : paths);
    std::vector<std::optional<long>> numbers;
    for (const InputFrame& f : frames) numbers.push_back(f.index);
    collection->number_frames(numbers);
    return collection->path();
  });
  const auto write_collection = [&] {
    const std::string note = collection->write();
    if (!note.empty()) std::fputs(fmt::format("{}\n", note).c_str(), stderr);
    if (!collection->path().empty() && !args.quiet)
      fmt::print("{}: the frames as a ParaView time series\n", collection->path().string());
  };
  const bool colorfield = args.surface == "colorfield";
  const Method method = parse_method(args.method);
  args.common.options(method);  // every flag checked before the first frame
  if (!args.output_dir.empty()) create_output_dir(args.output_dir);

  BoundaryFinder finder;
  // Under mpirun the frames are handed out to the ranks (cli/mpi_cli.hpp); a surface is not shared.
  if (mpi_ranks() > 1) {
    if (args.keep_going)
      throw InputError("--keep-going is not available under mpirun with several ranks (docs/scaling.md)");
    std::vector<std::string> labels;
    for (const auto& frame : frames) labels.push_back(frame.path);
    Batch batch(frames.size(), false);
    const FarmDone done = farm_batch(
        labels,
        [&](std::size_t f) {
          FarmedFrame farmed;
          farmed.tally = reconstruct_frame(
              args, labels[f], outputs[f], colorfield, method, finder,
              [&](const std::string& line) { farmed.summary = line; }, farmed.time);
          return farmed;
        },
        args.quiet, batch);
    if (mpi_rank() != 0) return;
    for (std::size_t f = 0; f < frames.size(); ++f)
      if (done.done[f]) collection->add(f, outputs[f], done.times[f]);
    write_collection();
    return batch.finish();
  }
  Progress progress(frames.size());
  const auto show = [&](const std::string& line) {
    progress.clear();
    if (!args.quiet) fmt::print("{}\n", line);
    std::fflush(stdout);
  };
  Batch batch(frames.size(), args.keep_going);
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const std::string& input = frames[f].path;
    progress.update(f, input);
    batch.run(input, [&] {
      std::optional<double> time;
      const FrameTally tally =
          reconstruct_frame(args, input, outputs[f], colorfield, method, finder, show, time);
      collection->commit(f, outputs[f], time);
      return tally;
    });
  }
  progress.clear();
  write_collection();
  batch.finish();
}

}  // namespace

void register_reconstruct(CLI::App& app) {
  auto args = std::make_shared<ReconstructArgs>();
  CLI::App* cmd = app.add_subcommand(
      "reconstruct",
      "Reconstruct the free surface of one or more particle files: a closed triangle mesh (3D) or closed "
      "curves (2D)");
  cmd->add_option("inputs", args->inputs,
                  input_help() +
                      "; several with --output-dir; frame_{}.vtk or frame_{:04}.vtk for "
                      "a run's frames")
      ->required();
  cmd->add_option(
      "-o,--output", args->output,
      "Surface mesh: .vtp (VTK XML PolyData, for ParaView), .ply (binary), .vtk (legacy polydata), .obj or "
      ".stl; with a {} placeholder, one per frame of a pattern input");
  cmd->add_option("--output-dir", args->output_dir,
                  "Directory for one surface per input (created if missing); with .vtp outputs also a .pvd "
                  "time series of them");
  const std::vector<std::string> meshes = io::format_names(&io::FileFormat::mesh_as);
  const std::vector<std::string> curves = io::format_names(&io::FileFormat::curves_as);
  std::vector<std::string> either = meshes;
  for (const std::string& c : curves)
    if (std::find(either.begin(), either.end(), c) == either.end()) either.push_back(c);
  cmd->add_option("--output-format", args->output_format,
                  fmt::format("With --output-dir: {}; for 2D data {}; with -o it must agree with the extension",
                              fmt::join(meshes, ", "), fmt::join(curves, ", ")))
      ->check(CLI::IsMember(either))
      ->capture_default_str()
      ->each([args](const std::string&) { args->output_format_given = true; });
  add_batch_options(cmd, args->frames, args->keep_going);
  add_method_option(cmd, args->method, "Boundary detector");
  cmd->add_option("--surface", args->surface,
                  "apss: spheres fitted to the boundary particles and their normals, evaluated in a narrow "
                  "band around them, marching tetrahedra; imls: the same band with tangent planes averaged; "
                  "poisson: Screened Poisson from the boundary particles and their normals; colorfield: "
                  "marching through the SPH colour field of all particles (the usual SPH way)")
      ->check(CLI::IsMember({"apss", "imls", "poisson", "colorfield"}))
      ->capture_default_str();
  cmd->add_option("--depth", args->depth,
                  "Poisson octree depth, 1-14 (0: the smallest whose finest cell is at most --cell-size rho)")
      ->capture_default_str();
  cmd->add_option("--cell-size", args->cell_size,
                  "Grid spacing (apss, imls, colorfield) or finest cell (Poisson, depth 0), in units of rho")
      ->capture_default_str();
  cmd->add_option("--surface-kernel", args->kernel,
                  "apss, imls: width h of the Gaussian exp(-r^2/h^2), cut at 3h, in units of rho (0: 0.5)")
      ->capture_default_str();
  cmd->add_option("--band", args->band,
                  "apss, imls: the field is computed within this distance of a boundary particle, in units "
                  "of rho, 1 to 3 x the kernel (0: 1)")
      ->capture_default_str();
  cmd->add_option(
         "--min-component", args->min_component,
         "Drop mesh components that fewer than this many boundary particles are nearest to (0: keep all)")
      // As a size_t, -1 wrapped to 2^64 - 1; no frame has 2^32 or more particles (issue 27).
      ->check(CLI::Range(std::int64_t{0}, std::int64_t{4294967295}))
      ->capture_default_str();
  cmd->add_option("--normal-h", args->normal_h, "Gaussian smoothing length of the normals (0: rho)")
      ->capture_default_str();
  cmd->add_flag(
      "--normals", args->vertex_normals,
      "Unit outward normals at the mesh vertices, from the field's gradient (apss, imls, colorfield; "
      "Poisson: the triangles' area-weighted normals), after every cleanup; in .vtp/.vtk "
      "(Normals), .ply (nx ny nz) and .obj (vn); not .stl");
  cmd->add_option(
         "--smooth", args->smoothing,
         "Taubin lambda/mu smoothing iterations (0: none), each component then moved along its normals "
         "to its volume before the smoothing")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  cmd->add_option("--interpolate-attributes", args->attributes,
                  "Particle attributes (velocity, pressure, ... as the input names them; several, or "
                  "comma-separated) interpolated onto the mesh vertices: Shepard-normalised cubic-spline SPH "
                  "sum over the particles within 2h (h: --attribute-h); in .vtp, .vtk and .ply outputs "
                  "(OBJ and STL have no place for them)")
      ->delimiter(',');
  cmd->add_option("--attribute-h", args->attribute_h,
                  "Smoothing length h of --interpolate-attributes, in units of rho (0: 1; the support is 2h)")
      ->check(CLI::Range(0.0, 100.0))
      ->capture_default_str();
  add_curve_options(cmd, args->curve);
  add_common_options(cmd, args->common);
  cmd->add_flag("-q,--quiet", args->quiet, "No per-frame summary");
  cmd->add_flag("--check-mesh", args->check_mesh,
                "Also count self-intersecting triangle pairs in the summary (CGAL's exact test; slower)");
  cmd->callback([args] { run_reconstruct(*args); });
}

}  // namespace brink::cli
