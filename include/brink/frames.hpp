// The frames of a simulation run named by one pattern, as splashsurf names them (implemented in
// src/io/core/frame_sequence.cpp): frame_{}.vtk stands for every file frame_<digits>.vtk in that folder,
// padded or not (frame_7.vtk, frame_0100.vtk), in the order of their numbers; {:0N} for exactly the
// N-digit zero-padded names (frame_{:04}.vtk: frame_0007.vtk).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace brink::io {

struct FrameFile {
  long index = 0;  // the number in the file name
  std::string path;
};

struct FrameSequence {
  std::vector<FrameFile> frames;  // by index, ascending
  // Indices missing between the first and the last frame found (a run that wrote every 100th step
  // has 99 per step: PySPH numbers its dumps by iteration), and the runs of them.
  std::size_t missing_indices = 0;
  std::size_t gaps = 0;
};

// True when `name` holds a {} or {:0N} placeholder (N 1 to 12).
bool has_frame_placeholder(const std::string& name);

// `pattern` with its placeholder replaced by `index` ({}: unpadded; {:0N}: N digits at least).
// Throws InputError for a malformed or repeated placeholder.
std::string fill_frame_pattern(const std::string& pattern, long index);

// Every existing file that the pattern's file name matches, in its folder, with first <= index <= last
// where those are given (indices need not all exist). The placeholder must be in the file name, not a
// folder. Throws InputError naming the pattern and the folder when nothing matches (or nothing in the
// range), when the folder cannot be listed, and when two files give one index (frame_7 and frame_07).
FrameSequence expand_frames(const std::string& pattern, std::optional<long> first = std::nullopt,
                            std::optional<long> last = std::nullopt);

}  // namespace brink::io
