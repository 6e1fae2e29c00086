// brink reconstruct: the free surface of one frame or of a simulation's frames as a triangle mesh:
// detect (any method) -> normals -> the narrow-band APSS surface (or IMLS, or Screened Poisson) ->
// cleanup; or the colour-field baseline.
#include <fmt/format.h>
#include <fmt/ranges.h>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "brink/error.hpp"
#include "brink/features.hpp"
#include "brink/formats.hpp"
#include "brink/io.hpp"
#include "brink/mesh_io.hpp"
#include "brink/reconstruct.hpp"
#include "brink/share.hpp"
#include "brink/surface.hpp"
#include "cli/batch.hpp"
#include "cli/commands.hpp"
#include "cli/common_options.hpp"
#include "cli/frame_patterns.hpp"
#include "cli/frame_times.hpp"
#include "cli/json_summary.hpp"
#include "cli/mesh_quality_summary.hpp"
#include "cli/mpi_cli.hpp"
#include "cli/paths.hpp"
#include "cli/progress.hpp"
#include "cli/reconstruct_options.hpp"
#include "cli/standard_streams.hpp"
#include "io/core/atomic_file.hpp"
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
  std::vector<std::string> attributes;  // to interpolate onto the vertices
  bool quiet = false;
  bool keep_going = false;
  bool check_mesh = false;
  bool output_format_given = false;
  bool json = false;  // JSON lines on stdout instead of the summary lines
  std::string frames;
  CommonArgs common;
  ReconstructFlags flags;  // the library's named options (brink/reconstruct.hpp)

  bool given(const std::string& name) const {
    return flags.values.count(name) != 0 || flags.switches.count(name) != 0;
  }
  std::string word(const std::string& name, const char* unset) const {
    const auto it = flags.values.find(name);
    return it == flags.values.end() ? unset : it->second;
  }
};

// .vtk, .vtp and .svg take curves; .vtk takes meshes too.
bool is_curve_path(const fs::path& path) {
  const io::FileFormat* f = io::format_of(path);
  return f && !f->curves_as.empty();
}

// What a 2D frame writes under --output-dir without --output-format: `mesh_output` (the 3D
// default's name) as a legacy .vtk, the one curve format that VTK, ParaView and meshio all read
// (meshio reads no .vtp; ParaView groups numbered .vtk files into a time series itself).
fs::path default_curve_output(const fs::path& mesh_output) {
  for (const io::FileFormat& f : io::file_formats())
    if (f.curves_as == "vtk") return fs::path(mesh_output).replace_extension(std::string(f.extension));
  return mesh_output;  // not reached: the table has the legacy .vtk row
}

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// Whether an output can hold what --normals and --interpolate-attributes add (before any work).
void check_vertex_data(const ReconstructArgs& args, const fs::path& out) {
  const std::string format = io::mesh_format_of(out);
  if (format.empty()) return;  // a 2D curve output: refused once the data is read as 2D
  if (args.given("vertex_normals") && !io::mesh_format_holds(format, io::MeshData::normals))
    throw InputError(fmt::format("{}: --normals: STL holds facet normals only; write {}", out.string(),
                                 io::alternatives(io::extensions_holding(&io::FileFormat::mesh_normals))));
  if (!args.attributes.empty() && !io::mesh_format_holds(format, io::MeshData::attributes))
    throw InputError(fmt::format("{}: --interpolate-attributes: {} cannot hold vertex attributes; write {}",
                                 out.string(), format == "obj" ? "OBJ" : "STL",
                                 io::alternatives(io::extensions_holding(&io::FileFormat::mesh_attributes))));
}

// Output names, checked before any work: a mesh extension, no input overwritten, no two alike; the
// .pvd of a .vtp series too.
std::vector<fs::path> surface_paths(const ReconstructArgs& args, const std::vector<InputFrame>& frames,
                                    const std::function<fs::path(const std::vector<fs::path>&)>& collection,
                                    const std::string& output) {
  const std::vector<fs::path> outputs =
      output_paths(frames, output, args.output_dir, args.output_format_given ? args.output_format : "",
                   [&](const std::string& input) {
                     return fs::path(args.output_dir) / (output_stem(input) + "." + args.output_format);
                   });
  ReadFiles reads;  // a .pvtu input's pieces too: one may be a .vtp, a surface extension
  for (const auto& in : frames) reads.add_input(in.path, args.common.input_format);
  std::set<fs::path> seen;
  for (const fs::path& out : outputs) {
    if (io::mesh_format_of(out).empty() && !is_curve_path(out))
      throw InputError(fmt::format("{}: unknown surface extension '{}' (expected {}; 2D: {})", out.string(),
                                   out.extension().string(),
                                   io::extensions_for(&io::FileFormat::mesh_as, ", "),
                                   io::extensions_for(&io::FileFormat::curves_as, ", ")));
    if (!seen.insert(fs::weakly_canonical(out)).second)
      throw InputError(fmt::format("{}: two surfaces would be written to the same file", out.string()));
    reads.refuse_overwrite(out);
    io::refuse_special_target(out);  // as the writer would, but before any work
    check_vertex_data(args, out);
    if (!args.output_dir.empty() && !args.output_format_given) {  // where a 2D frame's curves go
      reads.refuse_overwrite(default_curve_output(out));
      io::refuse_special_target(default_curve_output(out));
    }
  }
  if (const fs::path pvd = collection(outputs); !pvd.empty()) {
    if (seen.count(fs::weakly_canonical(pvd)))
      throw InputError(fmt::format("{}: a surface would be written over the series' .pvd", pvd.string()));
    reads.refuse_overwrite(pvd);
    io::refuse_special_target(pvd);
  }
  return outputs;
}

double stage_seconds(const Reconstruction& r, std::string_view name) {
  for (const StageTime& s : r.stages)
    if (s.name == name) return s.seconds;
  return 0.0;
}

// "B boundary; detect ... s, normals ... s, apss ... s, cleanup ... s[, smoothed ...]" and the rest of a
// mesh's summary before its topology.
std::string mesh_summary(const ReconstructArgs& args, const Reconstruction& r) {
  const SurfaceStats& stats = r.surface_stats;
  const std::string surface = args.word("surface", "apss");
  std::string detail;
  if (surface == "colorfield") {
    detail = fmt::format("colour field {:.3f} s", stats.reconstruction_seconds);
  } else {
    const std::string how = surface == "poisson" ? fmt::format("Poisson depth {}", stats.depth) : surface;
    detail = fmt::format("{} boundary; detect {:.3f} s, normals {:.3f} s, {} {:.3f} s, cleanup {:.3f} s",
                         r.boundary_count, stage_seconds(r, "detect"), stage_seconds(r, "normals"), how,
                         stats.reconstruction_seconds, stats.cleanup_seconds);
  }
  if (args.given("smooth") && std::stoi(args.word("smooth", "0")) > 0)
    detail += fmt::format(", smoothed x{} (volume {:+.2e} by Taubin, {:+.1e} corrected; moves up to {:.3g})",
                          args.word("smooth", "0"), stats.taubin_volume_change, stats.smoothed_volume_change,
                          stats.smoothing_largest_move);
  if (args.given("vertex_normals"))
    detail += fmt::format(", vertex normals {:.3f} s ({} from the triangles)", stats.normal_seconds,
                          stats.face_normal_vertices);
  if (!args.attributes.empty()) {
    detail += fmt::format(", attributes {:.3f} s", r.interpolation.seconds);
    if (r.interpolation.vertices_without_support > 0)
      detail += fmt::format(" ({} vertices without a particle within 2h took the nearest's)",
                            r.interpolation.vertices_without_support);
  }
  return detail;
}

std::string curves_summary(const ReconstructArgs& args, const Reconstruction& r) {
  const CurveSet& set = r.curves;
  std::size_t holes = 0;
  for (const Curve& c : set.curves) holes += c.is_hole();
  return fmt::format(
      "{} boundary; detect {:.3f} s, normals {:.3f} s, {} curves {:.3f} s; {} curve{} ({} hole{}), area "
      "{:.6g}, "
      "offset {:.4g}",
      r.boundary_count, stage_seconds(r, "detect"), stage_seconds(r, "normals"),
      args.word("curve_field", "apss"), stage_seconds(r, "curves"), set.curves.size(),
      set.curves.size() == 1 ? "" : "s", holes, holes == 1 ? "" : "s", set.area(), set.offset);
}

// One frame read: the library's chain (`run`: brink::reconstruct, or the same shared by MPI ranks), then
// the mesh or curve file and its summary.
FrameTally reconstruct_particles(const ReconstructArgs& args, const std::string& input,
                                 const io::ParticleData& data, double rho, const fs::path& output,
                                 Method method, const SharedRun& run,
                                 const std::function<void(const std::string&)>& show) {
  const auto start = std::chrono::steady_clock::now();
  ReconstructOptions options =
      reconstruct_options(args.flags, rho, args.common.threads, args.common.options(method, rho));
  const io::NamedAttributes attributes =
      naming_file(input, [&] { return io::particle_attributes(data, args.attributes); });
  options.attributes = attributes.attributes;
  // --output-dir without --output-format: the default follows the data (curves: .vtk).
  const fs::path written = data.dim == 2 && !args.output_dir.empty() && !args.output_format_given
                               ? default_curve_output(output)
                               : output;
  if (data.dim == 2 && !is_curve_path(written))
    throw InputError(fmt::format("{}: 2D data gives curves: write {} (not '{}')", written.string(),
                                 io::extensions_for(&io::FileFormat::curves_as, ", "),
                                 written.extension().string()));
  // Its messages name options as the library does; main's error exit and --keep-going say the flags.
  const Reconstruction r = naming_file(input, [&] { return run(data.coordinates, data.dim, options); });
  JsonObject made;  // --json: "mesh" or "curves"
  std::string detail;
  if (data.dim == 2) {
    write_curves(r.curves, written,
                 {.coordinates = data.coordinates, .is_boundary = r.detection->is_boundary});
    made = curves_json(r.curves);
    detail =
        curves_summary(args, r) + fmt::format("; {:.3f} s -> {}", seconds_since(start), written.string());
  } else {
    io::write_mesh(output, r.mesh);
    // The mesh's check, only where a summary line or the JSON shows it: on the 113K bunny it cost 5 % of
    // the reconstruct (its edge table, components, volume and triangle measures).
    if (!args.quiet || args.json || args.check_mesh) {
      const MeshTopology t = inspect_mesh(r.mesh, {.self_intersections = args.check_mesh});
      made = mesh_json(t);
      detail = fmt::format("{}; {} triangles, {}, {} component{}, volume {:.6g}; {}; {:.3f} s -> {}",
                           mesh_summary(args, r), t.triangles,
                           t.manifold() ? "closed manifold" : (t.closed() ? "closed" : "NOT closed"),
                           t.components, t.components == 1 ? "" : "s", t.volume, triangle_quality(t),
                           seconds_since(start), output.string());
    }
  }
  if (args.json) {
    const bool colorfield = args.word("surface", "") == "colorfield";
    show(surface_frame_json(input, data.size(), r.boundary_count, rho,
                            colorfield ? "colorfield" : method_name(method), seconds_since(start),
                            written.string())
             .add("stages", stages_json(r.stages))
             .add(data.dim == 2 ? "curves" : "mesh", made)
             .str());
  } else {
    show(fmt::format("{}: {} particles, {}", input, data.size(), detail));
  }
  if (r.detection) warn_boundary_fraction(input, r.boundary_count, data.size(), rho);
  return {data.size(), r.boundary_count};
}

// One frame of a serial run (or of a farm's rank): read, then reconstruct_particles. `finder` keeps the
// detector's buffers for the next frame; null for the last, whose detector is freed before the surface
// stages (its grid alone was 46 MB of the 1.9M Enright frame's peak).
FrameTally reconstruct_frame(const ReconstructArgs& args, const std::string& input, const fs::path& output,
                             Method method, BoundaryFinder* finder,
                             const std::function<void(const std::string&)>& show,
                             std::optional<double>& time) {
  const io::ParticleData data = read_input(input, args.common);
  time = data.time;
  const double rho = args.common.rho_for(data, input);
  return reconstruct_particles(
      args, input, data, rho, output, method,
      [&](std::span<const double> coordinates, int dim, const ReconstructOptions& options) {
        return reconstruct(coordinates, dim, options, finder);
      },
      show);
}

// Under mpirun, one frame shared by the ranks, its surface too (cli/mpi_cli.hpp); rank 0 reports it as
// the serial batch of one frame does (--json: the frame, then the total).
void reconstruct_shared_frame(const ReconstructArgs& args, const std::string& input, const fs::path& output,
                              Method method, StandardOutput& to_stdout) {
  // Detection is shared where the method has a share version and the surface needs it.
  bool share_detection = args.word("surface", "") != "colorfield";
  try {
    ghost_layer(args.common.options(method));
  } catch (const InputError&) {
    share_detection = false;
  }
  reconstruct_distributed(
      {input, output, std::nullopt, {}, args.quiet, true}, args.common, method, share_detection,
      [&](io::ParticleData& data, double rho, const SharedRun& run, const SharingNote& sharing) {
        const auto show = [&](const std::string& line) {  // the summary says how the band was shared
          const std::string note = args.json ? "" : sharing();
          if (!args.quiet || args.json)
            fmt::print(to_stdout ? stderr : stdout, "{}{}\n", line, note.empty() ? "" : "; " + note);
          std::fflush(stdout);
        };
        Batch batch(1, false);
        batch.set_json(args.json);
        batch.run(input, [&] {
          const FrameTally tally = reconstruct_particles(args, input, data, rho, output, method, run, show);
          if (to_stdout) to_stdout.send();
          return tally;
        });
        batch.finish();
      });
}

// The chain allocates and frees buffers of tens of MB per stage (the band's blocks, the contour's
// corners, the sliver removal's meshes). glibc gives each one above its mmap threshold back to the
// system when freed, and the next stage's buffer is faulted in again page by page: on the 113K bunny
// a third of the faults (29.8K -> 19.9K) and about a tenth of the CPU. Kept in the heap instead, for
// this process only (the library leaves the allocator alone), at the cost of some peak memory where a
// freed block does not fit the next request (+5 % at 1.9M, +8 to 13 % at 20M; docs/performance.md).
void reuse_freed_memory() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, std::numeric_limits<int>::max());
#endif
}

void run_reconstruct(const ReconstructArgs& args) {
  reuse_freed_memory();
  const std::vector<InputFrame> frames = expand_inputs(args.inputs, frame_range(args.frames));
  // With --output-dir and .vtp outputs: a .pvd of the frames (ParaView's time series).
  Frames named;
  for (const auto& frame : frames) named.files.push_back(frame.path);
  std::optional<CollectionOutput> collection;
  StandardOutput to_stdout(args.output, args.output_format_given ? args.output_format : "",
                           args.json);  // -o -
  const std::vector<fs::path> outputs = surface_paths(
      args, frames,
      [&](const std::vector<fs::path>& paths) {
        collection.emplace(args.output_dir, named, args.output_dir.empty() ? std::vector<fs::path>{} : paths);
        std::vector<std::optional<long>> numbers;
        for (const InputFrame& f : frames) numbers.push_back(f.index);
        collection->number_frames(numbers);
        return collection->path();
      },
      to_stdout.path_for(args.output));
  const auto write_collection = [&] {
    const std::string note = collection->write();
    if (!note.empty()) std::fputs(fmt::format("{}\n", note).c_str(), stderr);
    if (!collection->path().empty() && !args.quiet && !args.json)
      fmt::print("{}: the frames as a ParaView time series\n", collection->path().string());
  };
  const Method method = parse_method(args.method);
  args.common.options(method);  // every flag checked before the first frame
  if (!args.output_dir.empty()) create_output_dir(args.output_dir);

  BoundaryFinder finder;
  if (mpi_ranks() > 1 && args.keep_going)
    throw InputError("--keep-going is not available under mpirun with several ranks (docs/scaling.md)");
  // Under mpirun one frame is shared by the ranks, its surface too; several are handed out to them
  // (cli/mpi_cli.hpp).
  if (mpi_ranks() > 1 && args.output_dir.empty() && frames.size() == 1)
    return reconstruct_shared_frame(args, frames[0].path, outputs[0], method, to_stdout);
  if (mpi_ranks() > 1) {
    std::vector<std::string> labels;
    for (const auto& frame : frames) labels.push_back(frame.path);
    Batch batch(frames.size(), false);
    batch.set_json(args.json);
    const FarmDone done = farm_batch(
        labels,
        [&](std::size_t f) {
          FarmedFrame farmed;
          farmed.tally = reconstruct_frame(
              args, labels[f], outputs[f], method, &finder,
              [&](const std::string& line) { farmed.summary = line; }, farmed.time);
          return farmed;
        },
        args.quiet && !args.json, batch);
    if (mpi_rank() != 0) return;
    for (std::size_t f = 0; f < frames.size(); ++f)
      if (done.done[f]) collection->add(f, outputs[f], done.times[f]);
    write_collection();
    return batch.finish();
  }
  Progress progress(frames.size());
  const auto show = [&](const std::string& line) {
    progress.clear();
    if (!args.quiet || args.json) fmt::print(to_stdout ? stderr : stdout, "{}\n", line);
    std::fflush(stdout);
  };
  Batch batch(frames.size(), args.keep_going);
  batch.set_json(args.json);
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const std::string& input = frames[f].path;
    progress.update(f, input);
    batch.run(input, [&] {
      std::optional<double> time;
      const FrameTally tally = reconstruct_frame(args, input, outputs[f], method,
                                                 f + 1 < frames.size() ? &finder : nullptr, show, time);
      if (to_stdout) to_stdout.send();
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
      "Surface mesh: .vtp (VTK XML PolyData, for ParaView), .ply (binary), .vtk (legacy), .obj or "
      ".stl; with a {} placeholder, one per frame of a pattern input; - for standard output (with "
      "--output-format; the summary goes to stderr)");
  cmd->add_option("--output-dir", args->output_dir,
                  "Directory for one surface per input (created if missing); with .vtp outputs also a .pvd "
                  "time series of them");
  const std::vector<std::string> meshes = io::format_names(&io::FileFormat::mesh_as);
  const std::vector<std::string> curves = io::format_names(&io::FileFormat::curves_as);
  std::vector<std::string> either = meshes;
  for (const std::string& c : curves)
    if (std::find(either.begin(), either.end(), c) == either.end()) either.push_back(c);
  cmd->add_option("--output-format", args->output_format,
                  fmt::format("With --output-dir: {}; for 2D data {} (without this option: vtk); with -o "
                              "it must agree with the extension",
                              fmt::join(meshes, ", "), fmt::join(curves, ", ")))
      ->check(CLI::IsMember(either))
      ->capture_default_str()
      ->each([args](const std::string&) { args->output_format_given = true; });
  add_batch_options(cmd, args->frames, args->keep_going);
  add_method_option(cmd, args->method, "Boundary detector");
  add_reconstruct_flags(cmd, args->flags);
  cmd->add_option("--interpolate-attributes", args->attributes,
                  "Particle attributes (velocity, pressure, ... as the input names them; several, or "
                  "comma-separated) interpolated onto the mesh vertices: Shepard-normalised cubic-spline SPH "
                  "sum over the particles within 2h (h: --attribute-h); in .vtp, .vtk and .ply outputs "
                  "(OBJ and STL have no place for them)")
      ->delimiter(',');
  add_common_options(cmd, args->common);
  cmd->add_flag("-q,--quiet", args->quiet, "No per-frame summary");
  cmd->add_flag("--json", args->json,
                "JSON lines on stdout instead of the summaries: one object per frame (kind, file, particles, "
                "boundary, rho, method, seconds, output, stages, and mesh: triangles, components, volume, "
                "closed, manifold, quality; or curves: count, holes, area), an error object per failed frame "
                "(kind, file, error) and a total (kind, frames, failed, particles, boundary, seconds)");
  cmd->add_flag("--check-mesh", args->check_mesh,
                "Also count self-intersecting triangle pairs in the summary (CGAL's exact test; slower)");
  cmd->callback([args] { run_reconstruct(*args); });
}

}  // namespace brink::cli
