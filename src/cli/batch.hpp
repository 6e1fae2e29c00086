// The frame loop of detect and reconstruct: --keep-going (a bad frame is reported and skipped, the
// batch ends with exit 1) and the total line after a batch of several frames.
#pragma once

#include <CLI/CLI.hpp>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "cli/frame_patterns.hpp"

namespace brink::cli {

struct FrameTally {
  std::size_t particles = 0;
  std::size_t boundary = 0;
};

// Adds --frames FIRST..LAST and --keep-going.
void add_batch_options(CLI::App* cmd, std::string& frames, bool& keep_going);

// --frames as a range, or nullopt when not given.
std::optional<FrameRange> frame_range(const std::string& frames);

class Batch {
 public:
  Batch(std::size_t frames, bool keep_going) : frames_(frames), keep_going_(keep_going) {}
  bool keep_going() const { return keep_going_; }
  // --json: a failed frame also gives an error object on stdout, and finish() the total object
  // (every batch, one frame too) in place of the total line (cli/json_summary.hpp).
  void set_json(bool json) { json_ = json; }

  // Runs one frame's work. Without --keep-going an error ends the batch (rethrown; with --json after its
  // error object); with it, the error is printed ("brink: error: ...") and the batch goes on. Internal
  // errors always end it.
  void run(const std::string& input, const std::function<FrameTally()>& work);

  // The same outcome recorded by a caller that ran the frame elsewhere (a farm's rank 0, for the frames
  // of every rank): a frame done, or one that failed with `message` (printed as run() prints it).
  void add_done(const FrameTally& tally, double seconds);
  void add_failed(const std::string& input, const std::string& message, double seconds);

  // After the last frame: prints the total line (batches of more than one frame) and throws InputError
  // naming the failed frames, if any.
  void finish() const;

 private:
  std::size_t frames_;
  bool keep_going_;
  bool json_ = false;
  std::size_t done_ = 0;
  FrameTally total_;
  std::vector<std::string> failed_;
  double seconds_ = 0;
};

}  // namespace brink::cli
