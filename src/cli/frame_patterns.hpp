// splashsurf-style frame sequences on the command line: an input name with a {} placeholder stands
// for the frames of a run (brink/frames.hpp: every file whose name has a number there, padded or not,
// in the order of the numbers; {:0N} for N-digit names), gaps skipped with one note; --frames A..B
// (or -s/-e) bounds the numbers. An output name with the same placeholder gets each frame's number.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace brink::cli {

struct FrameRange {
  std::optional<long> first;  // inclusive; none: from the first file found
  std::optional<long> last;   // inclusive; none: to the last
};

struct InputFrame {
  std::string path;
  std::optional<long> index;  // set for frames of a pattern
};

// True when `name` holds a {} or {:0N} placeholder.
bool has_placeholder(const std::string& name);

// `pattern` with its placeholder replaced by `index` (padded as the placeholder says). Throws
// InputError for a malformed or repeated placeholder.
std::string fill_placeholder(const std::string& pattern, long index);

// "A..B", "A.." or "..B" (inclusive, 0 <= A <= B). Throws InputError naming --frames otherwise.
FrameRange parse_frame_range(const std::string& text);

// The inputs with every pattern expanded to its frames, in order; a note on stderr for each pattern
// whose frames have gaps. Throws InputError for a pattern that matches no file (in the range), and for
// a range without any pattern.
std::vector<InputFrame> expand_inputs(const std::vector<std::string>& inputs,
                                      const std::optional<FrameRange>& frames);

}  // namespace brink::cli
