#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <system_error>

#include "brink/error.hpp"
#include "brink/frames.hpp"

namespace brink::io {

namespace fs = std::filesystem;

namespace {

struct Placeholder {
  std::size_t at = std::string::npos;
  std::size_t length = 0;
  int width = 0;  // {:0N}: N; {}: 0
};

Placeholder find_placeholder(const std::string& name) {
  Placeholder p;
  const std::size_t open = name.find('{');
  if (open == std::string::npos) return p;
  const std::size_t close = name.find('}', open);
  if (close == std::string::npos)
    throw InputError(fmt::format("{}: '{{' without '}}' (a frame placeholder is {{}} or {{:04}})", name));
  const std::string inside = name.substr(open + 1, close - open - 1);
  if (!inside.empty()) {
    int width = 0;
    const char* begin = inside.data() + 2;
    const char* end = inside.data() + inside.size();
    const bool ok = inside.size() > 2 && inside.starts_with(":0") &&
                    std::from_chars(begin, end, width).ptr == end && width >= 1 && width <= 12;
    if (!ok)
      throw InputError(fmt::format("{}: '{{{}}}' is no frame placeholder (use {{}}, or {{:0N}} for N digits)",
                                   name, inside));
    p.width = width;
  }
  p.at = open;
  p.length = close - open + 1;
  if (name.find('{', close) != std::string::npos)
    throw InputError(fmt::format("{}: more than one frame placeholder", name));
  return p;
}

// The index a file name gives, when it is prefix + digits + suffix and the digits fit the width.
std::optional<long> index_in(const std::string& file, const std::string& prefix, const std::string& suffix,
                             int width) {
  if (file.size() <= prefix.size() + suffix.size() || !file.starts_with(prefix) || !file.ends_with(suffix))
    return std::nullopt;
  const std::string_view digits =
      std::string_view(file).substr(prefix.size(), file.size() - prefix.size() - suffix.size());
  if (!std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return std::nullopt;
  long index = 0;
  if (std::from_chars(digits.data(), digits.data() + digits.size(), index).ptr !=
      digits.data() + digits.size())
    return std::nullopt;  // more digits than a long holds
  // {:0N} names exactly what fill_frame_pattern writes: N digits, more only without a leading zero.
  if (width > 0 && digits != fmt::format("{:0{}}", index, width)) return std::nullopt;
  return index;
}

}  // namespace

bool has_frame_placeholder(const std::string& name) {
  return find_placeholder(name).at != std::string::npos;
}

std::string fill_frame_pattern(const std::string& pattern, long index) {
  const Placeholder p = find_placeholder(pattern);
  if (p.at == std::string::npos) return pattern;
  return pattern.substr(0, p.at) + fmt::format("{:0{}}", index, p.width) + pattern.substr(p.at + p.length);
}

FrameSequence expand_frames(const std::string& pattern, std::optional<long> first, std::optional<long> last) {
  const Placeholder p = find_placeholder(pattern);
  if (p.at == std::string::npos)
    throw InputError(fmt::format("{}: no frame placeholder ({{}} or {{:0N}})", pattern));
  const fs::path whole(pattern);
  const std::string file_pattern = whole.filename().string();
  if (!has_frame_placeholder(file_pattern))
    throw InputError(
        fmt::format("{}: the frame placeholder must be in the file name, not a folder", pattern));
  const Placeholder in_file = find_placeholder(file_pattern);
  const std::string prefix = file_pattern.substr(0, in_file.at);
  const std::string suffix = file_pattern.substr(in_file.at + in_file.length);
  const fs::path folder = whole.has_parent_path() ? whole.parent_path() : fs::path(".");

  std::error_code ec;
  fs::directory_iterator it(folder, ec);
  if (ec)
    throw InputError(
        fmt::format("{}: cannot list the folder {}: {}", pattern, folder.string(), ec.message()));
  FrameSequence s;
  for (const fs::directory_entry& entry : it) {
    const std::string name = entry.path().filename().string();
    const std::optional<long> index = index_in(name, prefix, suffix, in_file.width);
    if (!index || (first && *index < *first) || (last && *index > *last)) continue;
    if (entry.is_directory(ec)) continue;
    s.frames.push_back({*index, (whole.has_parent_path() ? folder / name : fs::path(name)).string()});
  }
  std::sort(s.frames.begin(), s.frames.end(), [](const FrameFile& a, const FrameFile& b) {
    return a.index != b.index ? a.index < b.index : a.path < b.path;
  });
  for (std::size_t i = 1; i < s.frames.size(); ++i) {
    const FrameFile& a = s.frames[i - 1];
    const FrameFile& b = s.frames[i];
    if (a.index == b.index)
      throw InputError(fmt::format("{}: {} and {} are both frame {}", pattern, a.path, b.path, b.index));
    if (b.index > a.index + 1) {
      ++s.gaps;
      s.missing_indices += static_cast<std::size_t>(b.index - a.index - 1);
    }
  }
  if (s.frames.empty()) {
    const std::string range =
        first || last ? fmt::format(" with a frame number in {}..{}", first ? fmt::format("{}", *first) : "",
                                    last ? fmt::format("{}", *last) : "")
                      : "";
    throw InputError(
        fmt::format("{}: no file in {} matches {}{}", pattern, folder.string(), file_pattern, range));
  }
  return s;
}

}  // namespace brink::io
