// Output naming and the checks made before any work starts, so a bad call fails fast and writes nothing.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "cli/frame_patterns.hpp"
#include "cli/read_files.hpp"

namespace brink::cli {

// DIR/<input stem>.<format>; format "" keeps an input in its format when io writes that format with
// its attributes (.ply .vtk .vtu .vtp .bgeo .bgeo.gz: io::output_format) and writes .txt otherwise.
std::filesystem::path batch_output_path(const std::filesystem::path& input, const std::filesystem::path& dir,
                                        const std::string& format);

// The name an output in --output-dir takes from its input: the file name without its extension, and
// without .EXT.gz for a gzip-compressed input ("frame.vtk.gz" -> "frame").
std::string output_stem(const std::filesystem::path& input);

// The output of each frame: -o OUTPUT (a single frame; or, with a {} placeholder, each frame of a
// pattern input with its index) or --output-dir DIR (`in_dir` names each frame's output there).
// `format` is --output-format when given ("" otherwise). Throws InputError for both or neither of -o
// and --output-dir, several frames for a plain -o, a pattern -o for inputs without one, and an
// --output-format that disagrees with the extension of -o (which decides the format).
std::vector<std::filesystem::path> output_paths(
    const std::vector<InputFrame>& frames, const std::string& output, const std::string& output_dir,
    const std::string& format, const std::function<std::filesystem::path(const std::string&)>& in_dir);

// Throws InputError when an output has an unknown extension, would overwrite (or, a .pvtu's stale
// pieces, remove) a file the run reads, or two outputs collide; the extensions are those
// io::output_format knows. A .pvtu output is checked with the pieces it writes (one per MPI rank).
// `extra` (may be empty) is the viewpoints file, which must keep their positions (not .out, io's
// label-only text).
void check_outputs(const ReadFiles& reads, const std::vector<std::filesystem::path>& outputs,
                   const std::string& extra);

// Creates the --output-dir folder (and its parents). Throws InputError naming the path when it cannot
// (a regular file in the way, no permission): that is the user's environment, not brink's fault.
void create_output_dir(const std::filesystem::path& dir);

}  // namespace brink::cli
