#include "cli/paths.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <set>
#include <system_error>

#include "brink/error.hpp"
#include "brink/formats.hpp"
#include "brink/io.hpp"
#include "cli/frame_outputs.hpp"
#include "cli/mpi_cli.hpp"
#include "io/core/atomic_file.hpp"
#include "io/core/index_names.hpp"

namespace brink::cli {

namespace fs = std::filesystem;

namespace {

// The extension as written (its case kept, for output names), ".bgeo.gz" as one.
std::string extension_of(const fs::path& path) {
  const std::string name = path.filename().string();
  return name.substr(name.size() - io::lower_extension(path).size());
}

}  // namespace

std::string output_stem(const fs::path& input) {
  const std::string name = input.filename().string();
  if (!io::gzip_format_of(input)) return input.stem().string();
  return fs::path(name.substr(0, name.size() - io::kGzipSuffix.size())).stem().string();
}

fs::path batch_output_path(const fs::path& given, const fs::path& dir, const std::string& format) {
  // NAME.EXT.gz is named as NAME.EXT would be: the output is not compressed.
  const std::string given_name = given.filename().string();
  const fs::path input = io::gzip_format_of(given)
                             ? fs::path(given_name.substr(0, given_name.size() - io::kGzipSuffix.size()))
                             : given.filename();
  std::string ext = format;
  const std::string in = extension_of(input);
  if (ext.empty()) {
    // An input that io also writes, attributes and all, stays in its format; the text formats hold
    // labels (text) or positions and labels (xyz) only, so text-like inputs give label-only .txt.
    const std::string same = io::output_format(input);
    // (.csv inputs too, as before CSV output existed: --output-format csv asks for it.)
    ext = same.empty() || same == "text" || same == "xyz" || same == "csv" ? "txt" : in.substr(1);
  }
  const std::string name = input.filename().string();
  return dir / (name.substr(0, name.size() - in.size()) + "." + ext);
}

std::vector<fs::path> output_paths(const std::vector<InputFrame>& frames, const std::string& output,
                                   const std::string& output_dir, const std::string& format,
                                   const std::function<fs::path(const std::string&)>& in_dir) {
  const bool batch = !output_dir.empty();
  if (batch == !output.empty())
    throw InputError(
        "give exactly one of -o OUTPUT (one input, or a frame_{}.EXT pattern) and --output-dir DIR");
  std::vector<fs::path> outputs;
  if (batch) {
    for (const auto& f : frames) outputs.push_back(in_dir(f.path));
    return outputs;
  }
  if (!format.empty()) {
    std::string ext = io::lower_extension(output);
    if (!ext.empty()) ext.erase(0, 1);
    if (ext != format && !(format == "txt" && ext == "out"))
      throw InputError(
          fmt::format("--output-format {} conflicts with -o {} (its extension decides the format); "
                      "give one of them",
                      format, output));
  }
  if (has_placeholder(output)) {
    for (const auto& f : frames) {
      if (!f.index)
        throw InputError(
            fmt::format("-o {}: a pattern output needs pattern inputs (frame_{{}}.EXT), but {} is "
                        "a plain file name",
                        output, f.path));
      outputs.emplace_back(fill_placeholder(output, *f.index));
    }
    return outputs;
  }
  if (frames.size() != 1)
    throw InputError(fmt::format("{} inputs given with -o: use --output-dir DIR or an -o pattern with {{}}",
                                 frames.size()));
  outputs.emplace_back(output);
  return outputs;
}

namespace {

// An output whose extension io writes. The viewpoints file must keep their positions: not io's
// label-only text, except .txt, which write_viewpoints writes with positions.
void check_extension(const fs::path& output, bool viewpoints) {
  const std::string ext = extension_of(output);
  const std::string format = io::output_format(output);
  const io::FileFormat* row = io::format_of(output);
  if (!format.empty() && !(viewpoints && !row->alias_of.empty())) return;
  std::vector<std::string> allowed;
  for (const io::FileFormat& f : io::file_formats())
    if (!f.particles_as.empty() && !(viewpoints && !f.alias_of.empty())) allowed.emplace_back(f.extension);
  throw InputError(fmt::format("{}: unknown output extension '{}' (expected {})", output.string(), ext,
                               fmt::join(allowed, ", ")));
}

}  // namespace

void check_outputs(const ReadFiles& reads, const std::vector<fs::path>& outputs, const std::string& extra) {
  std::set<fs::path> seen;
  std::vector<fs::path> all;
  for (const auto& o : outputs) {
    all.push_back(o);
    if (!io::is_collection_path(o) && !is_pvtu(o)) check_extension(o, false);
    if (!is_pvtu(o)) continue;
    io::refuse_unlistable_name(o, pvtu_piece(o.filename(), 0));  // as the index writer would, before any work
    // .pvtu: the CLI's index over pieces OUT/OUT_<rank>_g<N>.vtu, written before it under names no
    // file has; the other piece names there are removed after it (refuse_removal below), the plain
    // OUT_<rank>.vtu among them.
    for (int rank = 0; rank < std::max(1, mpi_ranks()); ++rank) all.push_back(pvtu_piece(o, rank));
  }
  if (!extra.empty()) {
    check_extension(extra, true);
    all.emplace_back(extra);
  }
  for (const auto& o : all) {
    // With an error code: a folder under a regular file ("a.txt/out.ply") threw filesystem_error,
    // which ended as an internal error; AtomicFile reports it as a missing folder instead.
    std::error_code ec;
    fs::path key = fs::weakly_canonical(o, ec);
    if (ec) key = fs::absolute(o, ec).lexically_normal();
    if (!seen.insert(key).second)
      throw InputError(fmt::format("{}: two outputs would be written to the same file", o.string()));
    reads.refuse_overwrite(o);
    io::refuse_special_target(o);  // as the writer would, but before any work
  }
  for (const auto& o : outputs)
    if (is_pvtu(o))
      reads.refuse_removal(
          pvtu_piece(o, 0).parent_path(), [&](std::string_view name) { return is_piece_name(o, name); }, o);
}

void create_output_dir(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw InputError(fmt::format("{}: cannot create the output folder ({})", dir.string(),
                                 ec ? ec.message() : "a file of that name is in the way"));
}

}  // namespace brink::cli
