// "-" for standard input (detect/reconstruct/eval/compare inputs, with --format) and standard output
// (detect -o -, with --output-format). Standard input is read whole, then parsed as a file's bytes
// would be; an output for standard output is written to a temporary file first and copied out only
// once it is whole, so a failing frame sends nothing.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace brink::cli {

inline constexpr std::string_view kStandardStream = "-";
// How standard input is named in messages ("standard input: line 3: ...").
inline constexpr std::string_view kStandardInputName = "standard input";

// Throws InputError when "-" is an input more than once, among several inputs, with --output-dir
// (no name to give its output), or without --format (nothing names its format).
void check_standard_input(const std::vector<std::string>& inputs, const std::string& format,
                          const std::string& output_dir);

// Everything on standard input, once (later calls get the same bytes). Throws InputError on a read
// error.
std::string_view standard_input_bytes();

// detect -o -, reconstruct -o -: a stand-in file in the temporary folder that the writers write as any
// output, and send() copies to standard output, then removes. Inactive (and free) for any other -o.
class StandardOutput {
 public:
  // Throws InputError for -o - without an --output-format, or with a format standard output cannot
  // take (.pvtu: an index and a folder of pieces), or with --json (both would go to standard output).
  StandardOutput(const std::string& output, const std::string& format, bool json);
  ~StandardOutput();
  StandardOutput(const StandardOutput&) = delete;
  StandardOutput& operator=(const StandardOutput&) = delete;

  explicit operator bool() const { return !stand_in_.empty(); }
  // The path the writers get: the stand-in when active, else `output` unchanged.
  std::string path_for(const std::string& output) const { return *this ? stand_in_.string() : output; }
  // Copies the stand-in to standard output and removes it.
  void send();

 private:
  std::filesystem::path stand_in_;
};

}  // namespace brink::cli
