#include "cli/frame_patterns.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cstdio>

#include "brink/error.hpp"
#include "brink/frames.hpp"
#include "cli/mpi_cli.hpp"

namespace brink::cli {

bool has_placeholder(const std::string& name) {
  return io::has_frame_placeholder(name);
}

std::string fill_placeholder(const std::string& pattern, long index) {
  return io::fill_frame_pattern(pattern, index);
}

FrameRange parse_frame_range(const std::string& text) {
  FrameRange r;
  const std::size_t dots = text.find("..");
  // An empty side is open; a given one is a whole number >= 0.
  auto side = [](std::string_view s, std::optional<long>& value) {
    if (s.empty()) return true;
    long v = 0;
    if (std::from_chars(s.data(), s.data() + s.size(), v).ptr != s.data() + s.size() || v < 0) return false;
    value = v;
    return true;
  };
  const bool ok = dots != std::string::npos && dots + 2 <= text.size() && text != ".." &&
                  side(std::string_view(text).substr(0, dots), r.first) &&
                  side(std::string_view(text).substr(dots + 2), r.last) &&
                  (!r.first || !r.last || *r.first <= *r.last);
  if (!ok)
    throw InputError(fmt::format(
        "--frames '{}': expected FIRST..LAST, e.g. 0..100 (inclusive, 0 <= FIRST <= LAST; one side may "
        "be left out)",
        text));
  return r;
}

std::vector<InputFrame> expand_inputs(const std::vector<std::string>& inputs,
                                      const std::optional<FrameRange>& frames) {
  std::vector<InputFrame> out;
  bool any_pattern = false;
  for (const std::string& input : inputs) {
    if (!has_placeholder(input)) {
      out.push_back({input, std::nullopt});
      continue;
    }
    any_pattern = true;
    const io::FrameSequence s =
        io::expand_frames(input, frames ? frames->first : std::nullopt, frames ? frames->last : std::nullopt);
    for (const io::FrameFile& f : s.frames) out.push_back({f.path, f.index});
    if (s.gaps > 0 && mpi_rank() == 0) {  // every rank expands the pattern; one says so
      std::fputs(fmt::format("brink: note: {}: {} frames from {} to {}, {} numbers missing in {} gap{} "
                             "(skipped)\n",
                             input, s.frames.size(), s.frames.front().index, s.frames.back().index,
                             s.missing_indices, s.gaps, s.gaps == 1 ? "" : "s")
                     .c_str(),
                 stderr);
      std::fflush(stderr);
    }
  }
  if (frames && !any_pattern)
    throw InputError("--frames (or -s/-e) needs an input with a {} placeholder, e.g. frame_{}.vtk");
  return out;
}

}  // namespace brink::cli
