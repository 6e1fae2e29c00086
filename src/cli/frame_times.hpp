// The frames of a batch and their simulation times: .pvd inputs expanded into their files, times
// from --times, the collection or the files themselves, and the .pvd written for an --output-dir run.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace brink::cli {

struct Frames {
  std::vector<std::string> files;
  std::vector<std::optional<double>> times;  // from a .pvd input's timestep; else empty
  std::string collection_stem;               // of the single .pvd input, if that is all there was
};

// Inputs as given, each .pvd replaced by the files it lists (in its order). Throws InputError naming
// the .pvd for a malformed collection.
Frames expand_collections(const std::vector<std::string>& inputs);

// --times: a comma- or space-separated list ("0,0.1,0.2") or a file of numbers, one frame each.
// Throws InputError when a value is not a finite number or their count is not `frames`.
std::vector<double> parse_times(const std::string& spec, std::size_t frames);

// Collects each written frame's output and time, then writes DIR/NAME.pvd for .vtu/.vtp outputs
// (ParaView's collection reader takes only XML data sets); frames without a time get their index among
// the input frames (with --keep-going a failed frame leaves a gap, not a renumbering).
// A series run frame by frame commits frame by frame (issue 27): after each frame's output is renamed
// into place, the .pvd is replaced atomically by one that lists every frame of this run done so far,
// and none that is not. So the .pvd on disk is always a whole file whose members all exist and are
// whole: the earlier series' index until this run's first frame is done, then this run's. (Frame
// files keep the names the user asked for, so the earlier index still lists a frame this run has just
// replaced between that frame's rename and the index's, the first frame only: one rename apart.)
class CollectionOutput {
 public:
  CollectionOutput(std::filesystem::path dir, const Frames& frames,
                   const std::vector<std::filesystem::path>& outputs);

  // The .pvd to write, or empty when the outputs are not .vtu/.vtp.
  const std::filesystem::path& path() const { return path_; }
  // The output of input frame `frame` (0-based), with its time if it has one.
  void add(std::size_t frame, const std::filesystem::path& output, std::optional<double> time);
  // add(), then the .pvd rewritten at once: for frames written one by one, each output already in place.
  void commit(std::size_t frame, const std::filesystem::path& output, std::optional<double> time);
  // Untimed frames of a pattern input (frame_{}.vtk) take the numbers in their names as steps
  // (fluid_0, fluid_100 ... -> 0, 100 ...): one per input frame, all set, or the place in the input.
  void number_frames(const std::vector<std::optional<long>>& numbers);
  // Writes the collection (unless commit() wrote it with every frame already); returns a note for
  // stderr when some frame had no time ("" otherwise).
  std::string write();

 private:
  std::filesystem::path path_;
  std::vector<std::filesystem::path> files_;
  std::vector<std::optional<double>> times_;
  std::vector<std::size_t> frames_;
  std::vector<long> numbers_;  // by input frame; empty: the place in the input
  std::size_t listed_ = 0;     // how many of files_ the .pvd on disk lists

  bool all_timed() const;
  void write_index();
};

}  // namespace brink::cli
