#include "cli/frame_times.hpp"

#include <fmt/format.h>

#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

#include "brink/error.hpp"
#include "brink/io.hpp"
#include "cli/extensions.hpp"
#include "cli/pvtu_output.hpp"
#include "io/core/index_names.hpp"

namespace brink::cli {

namespace fs = std::filesystem;

namespace {

// "run_0010" -> "run": the name a series goes by, without its frame number.
std::string series_name(std::string stem) {
  while (!stem.empty() && (std::isdigit(static_cast<unsigned char>(stem.back())) || stem.back() == '_' ||
                           stem.back() == '-' || stem.back() == '.'))
    stem.pop_back();
  return stem;
}

}  // namespace

Frames expand_collections(const std::vector<std::string>& inputs) {
  Frames frames;
  std::size_t collections = 0;
  for (const std::string& input : inputs) {
    if (!io::is_collection_path(input)) {
      frames.files.push_back(input);
      frames.times.emplace_back();
      continue;
    }
    ++collections;
    frames.collection_stem = fs::path(input).stem().string();
    for (const io::CollectionEntry& entry : io::read_collection(input)) {
      frames.files.push_back(entry.file.string());
      frames.times.emplace_back(entry.time);
    }
  }
  if (collections != 1 || inputs.size() != 1) frames.collection_stem.clear();
  return frames;
}

std::vector<double> parse_times(const std::string& spec, std::size_t frames) {
  std::string text = spec;
  std::string where = "--times";
  std::error_code ec;
  if (fs::is_regular_file(spec, ec)) {
    std::ifstream in(spec);
    std::stringstream buffer;
    buffer << in.rdbuf();
    if (!in && !in.eof()) throw InputError(fmt::format("{}: cannot read the times", spec));
    text = buffer.str();
    where = spec;
  }
  for (char& c : text)
    if (c == ',' || c == ';') c = ' ';
  std::istringstream words(text);
  std::vector<double> times;
  std::string word;
  while (words >> word) {
    std::size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(word, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    // A file name that is not there read as "not a finite number" (issue 27).
    if (used != word.size() && where == "--times" && word == spec) {
      if (fs::exists(spec, ec)) throw InputError(fmt::format("--times {}: not a regular file", spec));
      throw InputError(fmt::format("--times {}: no such file (nor a list of times)", spec));
    }
    if (used != word.size() || !std::isfinite(value))
      throw InputError(fmt::format("{}: time {} '{}' is not a finite number", where, times.size() + 1, word));
    times.push_back(value);
  }
  if (times.size() != frames)
    throw InputError(fmt::format("{}: {} times for {} frames", where, times.size(), frames));
  return times;
}

CollectionOutput::CollectionOutput(fs::path dir, const Frames& frames, const std::vector<fs::path>& outputs) {
  if (outputs.empty()) return;
  for (const fs::path& output : outputs) {
    const io::FileFormat* f = io::format_of(output);
    if (!f || !f->in_collection) return;
  }
  std::string name = frames.collection_stem;
  if (name.empty()) name = series_name(outputs.front().stem().string());
  if (name.empty()) name = "frames";
  path_ = dir / (name + std::string(io::kCollectionExtension));
  for (const fs::path& output : outputs)
    io::refuse_unlistable_name(path_, output.filename());  // before any work
}

void CollectionOutput::add(std::size_t frame, const fs::path& output, std::optional<double> time) {
  frames_.push_back(frame);
  files_.push_back(output);
  times_.push_back(time);
}

void CollectionOutput::number_frames(const std::vector<std::optional<long>>& numbers) {
  listed_ = 0;  // the steps may change
  numbers_.clear();
  for (const std::optional<long>& n : numbers) {
    if (!n) return numbers_.clear();
    numbers_.push_back(*n);
  }
}

void CollectionOutput::commit(std::size_t frame, const fs::path& output, std::optional<double> time) {
  add(frame, output, time);
  if (path_.empty()) return;
  test_kill_point(fmt::format("pvd-frame-{}-written", frame));
  write_index();
  test_kill_point(fmt::format("pvd-frame-{}-listed", frame));
}

bool CollectionOutput::all_timed() const {
  for (const auto& t : times_)
    if (!t) return false;
  return true;
}

void CollectionOutput::write_index() {
  const bool timed = all_timed();
  std::vector<io::CollectionEntry> entries;
  const auto step = [&](std::size_t f) {
    return static_cast<double>(numbers_.empty() ? static_cast<long>(frames_[f]) : numbers_[frames_[f]]);
  };
  for (std::size_t f = 0; f < files_.size(); ++f)
    entries.push_back({timed ? *times_[f] : step(f), files_[f]});
  io::write_collection(path_, entries);
  listed_ = files_.size();
}

std::string CollectionOutput::write() {
  if (path_.empty() || files_.empty()) return "";
  if (listed_ != files_.size()) write_index();
  if (all_timed()) return "";
  if (!numbers_.empty())
    return fmt::format(
        "note: {}: not every frame carries a time (PySPH t, a VTK TimeValue, a .pvd input or --times), so "
        "the "
        "collection numbers the frames by the numbers in their names ({} to {})",
        path_.string(), numbers_[frames_.front()], numbers_[frames_.back()]);
  return fmt::format(
      "note: {}: not every frame carries a time (PySPH t, a VTK TimeValue, a .pvd input or --times), so the "
      "collection numbers the frames 0 to {} by their place in the input",
      path_.string(), frames_.back());
}

}  // namespace brink::cli
