#include "cli/batch.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <new>

#include "brink/error.hpp"
#include "cli/flag_terms.hpp"
#include "cli/json_summary.hpp"

namespace brink::cli {

void add_batch_options(CLI::App* cmd, std::string& frames, bool& keep_going) {
  CLI::Option* range = cmd->add_option(
      "--frames", frames,
      "With an input pattern frame_{}.EXT: only the frames numbered FIRST..LAST (inclusive; either side "
      "may be left out; numbers without a file are skipped). Default: every file the pattern matches");
  // splashsurf's -s/-e: one side of the same range each, so that both spellings mean one thing.
  auto side = [&frames](bool first) {
    return [&frames, first](long value) {
      const std::size_t dots = frames.find("..");
      const std::string low = dots == std::string::npos ? "" : frames.substr(0, dots);
      const std::string high = dots == std::string::npos ? "" : frames.substr(dots + 2);
      frames = first ? fmt::format("{}..{}", value, high) : fmt::format("{}..{}", low, value);
    };
  };
  CLI::Option* start = cmd->add_option_function<long>(
      "-s,--start-index", side(true), "The first frame number of a pattern (as --frames FIRST..)");
  CLI::Option* end = cmd->add_option_function<long>(
      "-e,--end-index", side(false), "The last frame number of a pattern (as --frames ..LAST)");
  range->excludes(start)->excludes(end);
  cmd->add_flag("--keep-going", keep_going,
                "In a batch, report a bad frame and go on with the others (exit 1 at the end)");
}

std::optional<FrameRange> frame_range(const std::string& frames) {
  if (frames.empty()) return std::nullopt;
  return parse_frame_range(frames);
}

void Batch::add_done(const FrameTally& tally, double seconds) {
  total_.particles += tally.particles;
  total_.boundary += tally.boundary;
  ++done_;
  seconds_ += seconds;
}

void Batch::add_failed(const std::string& input, const std::string& message, double seconds) {
  if (json_) {
    fmt::print("{}\n", error_json(input, message));
    std::fflush(stdout);
  }
  std::fputs(fmt::format("brink: error: {} (--keep-going: next frame)\n", message).c_str(), stderr);
  std::fflush(stderr);
  failed_.push_back(input);
  seconds_ += seconds;
}

void Batch::run(const std::string& input, const std::function<FrameTally()>& work) {
  const auto start = std::chrono::steady_clock::now();
  const auto seconds = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  auto failed = [&](const std::string& what) {
    if (!keep_going_) {
      if (json_) {
        fmt::print("{}\n", error_json(input, what));
        std::fflush(stdout);
      }
      throw;  // inside the catch handlers below: the error as it was
    }
    add_failed(input, what, seconds());
  };
  try {
    const FrameTally t = work();
    add_done(t, seconds());
  } catch (const InputError& e) {
    failed(in_flag_terms(e.what()));
  } catch (const std::filesystem::filesystem_error& e) {
    failed(e.what());
  } catch (const std::bad_alloc&) {
    failed(input + ": not enough memory for this input");
  }
}

void Batch::finish() const {
  if (json_) {
    fmt::print("{}\n", total_json(done_, failed_.size(), total_.particles, total_.boundary, seconds_));
    std::fflush(stdout);
  } else if (frames_ > 1) {
    fmt::print("total: {} frame{}, {} particles, {} boundary, {:.3f} s{}\n", done_, done_ == 1 ? "" : "s",
               total_.particles, total_.boundary, seconds_,
               failed_.empty() ? "" : fmt::format(", {} failed", failed_.size()));
    std::fflush(stdout);
  }
  if (failed_.empty()) return;
  std::string names;
  for (const auto& f : failed_) names += (names.empty() ? "" : ", ") + f;
  throw InputError(fmt::format("{} of {} frames failed: {}", failed_.size(), frames_, names));
}

}  // namespace brink::cli
