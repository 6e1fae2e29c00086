// brink detect: boundary flags for one frame or a whole simulation's frames.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "brink/error.hpp"
#include "brink/formats.hpp"
#include "brink/io.hpp"
#include "brink/points.hpp"
#include "cli/batch.hpp"
#include "cli/commands.hpp"
#include "cli/common_options.hpp"
#include "cli/frame_outputs.hpp"
#include "cli/frame_patterns.hpp"
#include "cli/frame_times.hpp"
#include "cli/json_summary.hpp"
#include "cli/mpi_cli.hpp"
#include "cli/normal_columns.hpp"
#include "cli/paths.hpp"
#include "cli/progress.hpp"
#include "cli/read_files.hpp"
#include "cli/standard_streams.hpp"
#include "cli/viewpoint_output.hpp"

namespace brink::cli {
namespace {

namespace fs = std::filesystem;

struct DetectArgs {
  std::vector<std::string> inputs;
  std::string output;
  std::string output_dir;
  std::string output_format;
  std::string viewpoints;
  std::string times;
  bool compress = false;
  bool boundary_only = false;
  bool normals = false;
  bool label_colours = false;
  bool quiet = false;
  bool keep_going = false;
  bool json = false;  // JSON lines on stdout instead of the summary lines
  std::string mpi_read = "ranks";
  std::string frames;
  std::string method = "hpr";
  CommonArgs common;
};

// One frame's outcome, for the summary line and the boundary-fraction warning.
struct FrameDone {
  FrameTally tally;
  std::string summary;
  double rho = 0.0;
  std::optional<double> time;
};

// What every mode of a detect run shares: the frames, their outputs and times, the checks done
// before the first frame.
struct DetectRun {
  const DetectArgs& args;
  StandardOutput to_stdout;        // -o -
  std::vector<std::string> names;  // the inputs as expanded from patterns, before collections
  Frames frames;
  std::vector<InputFrame> framed;
  std::vector<double> given_times;
  std::vector<fs::path> outputs;
  CollectionOutput collection;
  Method method = Method::hpr;
  FrameOutputOptions write;

  explicit DetectRun(const DetectArgs& a);
  const std::vector<std::string>& inputs() const { return frames.files; }
  // The time a user gives wins over a collection's, which wins over the file's own.
  std::optional<double> time_of(std::size_t f) const {
    if (!given_times.empty()) return given_times[f];
    return frames.times[f];
  }
  FrameDone process(std::size_t f, BoundaryFinder& finder);
  void warn(std::size_t f, const FrameDone& done) const {
    warn_boundary_fraction(inputs()[f], done.tally.boundary, done.tally.particles, done.rho);
  }
  // The .pvd lists the frames done, in frame order, whether run here or farmed out.
  void write_collection();
};

// -o, once standard input is known to be used as it may be.
const std::string& checked_output(const DetectArgs& a) {
  check_standard_input(a.inputs, a.common.input_format, a.output_dir);
  return a.output;
}

std::vector<std::string> pattern_paths(const std::vector<InputFrame>& patterned) {
  std::vector<std::string> names;
  for (const auto& f : patterned) names.push_back(f.path);
  return names;
}

DetectRun::DetectRun(const DetectArgs& a)
    : args(a),
      to_stdout(checked_output(a), a.output_format, a.json),
      framed(expand_inputs(a.inputs, frame_range(a.frames))),
      collection("", {}, {}) {
  names = pattern_paths(framed);
  frames = expand_collections(names);
  const bool to_dir = !args.output_dir.empty();
  // A .pvd collection expands to its own files: those frames have no pattern index.
  if (inputs() != names) {
    framed.clear();
    for (const auto& file : inputs()) framed.push_back({file, std::nullopt});
  }
  if (!args.viewpoints.empty() && inputs().size() != 1) throw InputError("--viewpoints needs a single input");
  if (!args.times.empty()) given_times = parse_times(args.times, inputs().size());
  outputs = output_paths(framed, to_stdout.path_for(args.output), args.output_dir, args.output_format,
                         [&](const std::string& input) {
                           return batch_output_path(input, args.output_dir, args.output_format);
                         });
  // Every file read, for the overwrite checks: the inputs (a .pvd with its frames, a .pvtu with its
  // pieces) and a --times file (parse_times reads a regular file of that name).
  ReadFiles reads;
  for (const std::string& name : names) reads.add_input(name, args.common.input_format);
  std::error_code ec;
  if (!args.times.empty() && fs::is_regular_file(args.times, ec))
    reads.add(args.times, fmt::format("the --times file {}", args.times));
  check_outputs(reads, outputs, args.viewpoints);
  collection = CollectionOutput(args.output_dir, frames, to_dir ? outputs : std::vector<fs::path>{});
  std::vector<std::optional<long>> numbers;
  for (const InputFrame& f : framed) numbers.push_back(f.index);
  collection.number_frames(numbers);
  if (!collection.path().empty()) check_outputs(reads, {collection.path()}, "");
  if (args.normals)
    for (const auto& o : outputs) check_normals_output(o);
  if (args.label_colours)
    for (const auto& o : outputs)
      if (io::output_format(o) != "ply")
        throw InputError(fmt::format("{}: --label-colours needs a .ply output", o.string()));
  method = parse_method(args.method);
  args.common.options(method);  // every flag checked before the first frame
  if (!args.output_dir.empty()) create_output_dir(args.output_dir);
  write = {args.boundary_only, args.normals, args.compress, args.label_colours, args.common.threads};
}

// One frame: read, detect, write.
FrameDone DetectRun::process(std::size_t f, BoundaryFinder& finder) {
  const std::string& input = inputs()[f];
  io::ParticleData data = read_input(input, args.common);
  if (const auto time = time_of(f)) data.time = time;
  const double rho = args.common.rho_for(data, input);
  const MethodOptions options = args.common.options(method, rho);
  // The positions checked once, for the detector and the normals (named as the detector's check).
  const ValidatedPoints points =
      naming_file(input, [&] { return check_points(data.coordinates, data.dim, method_name(method)); });
  const MethodResult outcome = naming_file(input, [&] { return finder.run(points, options); });
  // Both outputs or neither: an unwritable --viewpoints file must not leave the particles written.
  write_frame_outputs(
      input, outputs[f], data, outcome.is_boundary, rho, write,
      [&](io::OutputSet& set) {
        if (!args.viewpoints.empty()) write_viewpoints(set, args.viewpoints, outcome.viewpoints, data.dim);
      },
      &points);
  if (to_stdout) to_stdout.send();
  return FrameDone{{data.size(), outcome.boundary_count},
                   args.json
                       ? detect_frame_json(input, outcome, rho, outputs[f].string()).str()
                       : fmt::format("{}: {} particles, {} viewpoints ({} cavity), {} boundary, {:.3f} s",
                                     input, data.size(), outcome.viewpoint_count,
                                     outcome.cavity_viewpoint_count, outcome.boundary_count, outcome.seconds),
                   rho,
                   data.time};
}

void DetectRun::write_collection() {
  const std::string note = collection.write();
  if (!note.empty()) std::fputs(fmt::format("{}\n", note).c_str(), stderr);
  if (!collection.path().empty() && !args.quiet && !args.json)
    fmt::print("{}: the frames as a ParaView time series\n", collection.path().string());
}

// Under mpirun, one frame shared by the ranks (cli/mpi_cli.hpp).
void detect_shared_frame(const DetectRun& run) {
  if (!run.args.viewpoints.empty())
    throw InputError("--viewpoints is not available for one frame shared by several MPI ranks");
  detect_distributed({run.inputs()[0], run.outputs[0], run.time_of(0), run.write, run.args.quiet,
                      run.args.mpi_read == "ranks"},
                     run.args.common, run.method);
}

// Under mpirun, frames handed out to the ranks as they become free.
void detect_farmed(DetectRun& run) {
  BoundaryFinder finder;
  Batch batch(run.inputs().size(), run.args.keep_going);
  batch.set_json(run.args.json);
  const FarmDone done = farm_batch(
      run.inputs(),
      [&](std::size_t f) {
        const FrameDone frame = run.process(f, finder);
        run.warn(f, frame);
        return FarmedFrame{frame.summary, frame.tally, frame.time};
      },
      run.args.quiet && !run.args.json, batch);
  if (mpi_rank() != 0) return;
  for (std::size_t f = 0; f < run.inputs().size(); ++f)
    if (done.done[f]) run.collection.add(f, run.outputs[f], done.times[f]);
  run.write_collection();
  batch.finish();
}

// One process, the frames one after another.
void detect_serially(DetectRun& run) {
  BoundaryFinder finder;
  const std::vector<std::string>& inputs = run.inputs();
  Batch batch(inputs.size(), run.args.keep_going);
  batch.set_json(run.args.json);
  Progress progress(inputs.size());
  for (std::size_t f = 0; f < inputs.size(); ++f) {
    progress.update(f, inputs[f]);
    batch.run(inputs[f], [&] {
      const FrameDone done = run.process(f, finder);
      run.collection.commit(f, run.outputs[f], done.time);
      progress.clear();
      if (!run.args.quiet || run.args.json) fmt::print(run.to_stdout ? stderr : stdout, "{}\n", done.summary);
      std::fflush(stdout);
      run.warn(f, done);
      return done.tally;
    });
  }
  progress.clear();
  run.write_collection();
  batch.finish();
}

void run_detect(const DetectArgs& args) {
  DetectRun run(args);
  const bool several = !args.output_dir.empty() || run.inputs().size() > 1;
  if (mpi_ranks() > 1) return several ? detect_farmed(run) : detect_shared_frame(run);
  detect_serially(run);
}

// --output-format's names: the particle outputs' extensions without the dot, each name once.
std::vector<std::string> output_format_choices() {
  std::vector<std::string> names;
  for (const io::FileFormat& f : io::file_formats())
    if (!f.particles_as.empty() && f.alias_of.empty()) names.emplace_back(f.extension.substr(1));
  return names;
}

}  // namespace

void register_detect(CLI::App& app) {
  auto args = std::make_shared<DetectArgs>();
  CLI::App* cmd = app.add_subcommand("detect", "Flag the boundary particles of one or more particle files");
  cmd->add_option("inputs", args->inputs,
                  input_help() +
                      "; several, or a .pvd collection's frames, with --output-dir; "
                      "frame_{}.vtk or frame_{:04}.vtk for a run's frames")
      ->required();
  cmd->add_option(
      "-o,--output", args->output,
      "Output file: .txt/.out (one 0/1 per line), .xyz (x y z and 0/1; z = 0 in 2D; ParaView opens .xyz as "
      "PLOT3D), .csv (a header x,y,z,...,boundary: ParaView's CSV reader, spreadsheets), .ply, .vtk, .vtu, "
      ".vtp, "
      ".bgeo or .bgeo.gz (every input attribute + 'boundary'; for ParaView use .vtu or .vtk: a .ply point "
      "cloud "
      "has no cells, so only its Point Gaussian representation shows it, and its PLY reader drops "
      "'boundary', see "
      "--label-colours), .pvtu (an index over .vtu pieces OUT/OUT_<rank>_g<N>.vtu, one per MPI rank, with "
      "'input_index'); with a {} placeholder, one per frame of a pattern input; - for standard output (with "
      "--output-format; the summary goes to stderr)");
  cmd->add_option(
      "--output-dir", args->output_dir,
      "Directory for one output per input (created if missing); with .vtu/.vtp outputs also a .pvd "
      "time series of them");
  const std::vector<std::string> formats = output_format_choices();
  cmd->add_option("--output-format", args->output_format,
                  fmt::format("With --output-dir: {} (default: the input's own format where brink writes it, "
                              "txt otherwise); with -o it must agree with the extension",
                              fmt::join(formats, ", ")))
      ->check(CLI::IsMember(formats));
  cmd->add_option(
      "--times", args->times,
      "The frames' times for the .pvd and the outputs' TimeValue: a list (0,0.1,0.2) or a file of "
      "numbers, one per frame (default: from the files or the .pvd input, else the frame index)");
  cmd->add_flag("--compress", args->compress, "zlib-compress .vtu/.vtp outputs (smaller, slower)");
  cmd->add_flag(
      "--label-colours", args->label_colours,
      ".ply output: also colour the particles by 'boundary' (red/green/blue: boundary red, interior "
      "grey), the one form ParaView's PLY reader keeps");
  add_batch_options(cmd, args->frames, args->keep_going);
  add_method_option(cmd, args->method, "Detector");
  add_common_options(cmd, args->common);
  cmd->add_option("--viewpoints", args->viewpoints,
                  "Also write the viewpoints (.txt/.xyz: x y [z] kind; .ply/.vtk/.vtu/.vtp/.bgeo: points "
                  "with 'kind'); kind 0 = "
                  "empty cell, 1 = cavity");
  cmd->add_flag("--boundary-only", args->boundary_only,
                "Write only the boundary particles (any output format)");
  cmd->add_flag("--normals", args->normals,
                "Also write the outward normals of the boundary particles (zero for interior particles): "
                "nx ny [nz] in .ply, a 3-component 'Normals' array in .vtk (VECTORS), .vtu and .vtp, "
                "Normals:0..2 columns in .csv");
  cmd->add_flag("-q,--quiet", args->quiet, "No per-frame summary");
  cmd->add_flag("--json", args->json,
                "JSON lines on stdout instead of the summaries: one object per frame (kind, file, particles, "
                "boundary, rho, method, viewpoints, seconds, stages, output), an error object per failed "
                "frame (kind, file, error) and a total (kind, frames, failed, particles, boundary, seconds)");
  cmd->add_option(
         "--mpi-read", args->mpi_read,
         "Under mpirun, one frame: ranks (each rank reads its share of a binary .ply, a raw appended "
         ".vtu/.vtp, a PySPH .h5/.hdf5 or a .pvtu; other formats and --rho auto are read by rank 0) or root "
         "(rank 0 reads every format and scatters it)")
      ->check(CLI::IsMember({"ranks", "root"}))
      ->capture_default_str();
  cmd->callback([args] { run_detect(*args); });
}

}  // namespace brink::cli
