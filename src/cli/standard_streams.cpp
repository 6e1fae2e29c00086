#include "cli/standard_streams.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "brink/error.hpp"
#include "brink/formats.hpp"

namespace brink::cli {

namespace fs = std::filesystem;

void check_standard_input(const std::vector<std::string>& inputs, const std::string& format,
                          const std::string& output_dir) {
  const auto uses = std::count(inputs.begin(), inputs.end(), std::string(kStandardStream));
  if (uses == 0) return;
  if (inputs.size() > 1) throw InputError("- (standard input) must be the only input: it holds one frame");
  if (!output_dir.empty())
    throw InputError("- (standard input) has no name to give its output in --output-dir: use -o OUTPUT");
  if (format.empty())
    throw InputError(fmt::format("- (standard input) needs --format to say what it holds ({})",
                                 io::alternatives(io::format_names(&io::FileFormat::reads_as))));
}

std::string_view standard_input_bytes() {
  static const std::string bytes = [] {
    std::string all;
    char buffer[1 << 16];
    while (true) {
      const ssize_t got = ::read(STDIN_FILENO, buffer, sizeof buffer);
      if (got < 0 && errno == EINTR) continue;
      if (got < 0)
        throw InputError(fmt::format("{}: byte {}: read failed: {}", kStandardInputName, all.size(),
                                     std::strerror(errno)));
      if (got == 0) break;
      all.append(buffer, static_cast<std::size_t>(got));
    }
    return all;
  }();
  return bytes;
}

StandardOutput::StandardOutput(const std::string& output, const std::string& format, bool json) {
  if (output != kStandardStream) return;
  if (format.empty())
    throw InputError("-o - (standard output) needs --output-format to say what to write there");
  if (json) throw InputError("-o - and --json would both write to standard output: give one of them");
  const std::string extension = "." + format;
  const io::FileFormat* row = io::format_of("x" + extension);
  if (!row || (row->particles_as.empty() && row->mesh_as.empty() && row->curves_as.empty()))
    throw InputError(fmt::format("--output-format {} cannot go to standard output", format));
  stand_in_ = fs::temp_directory_path() / fmt::format("brink-stdout-{}{}", ::getpid(), extension);
}

StandardOutput::~StandardOutput() {
  if (stand_in_.empty()) return;
  std::error_code ec;
  fs::remove(stand_in_, ec);
}

void StandardOutput::send() {
  std::ifstream in(stand_in_, std::ios::binary);
  // Removed while open: a closed pipe (SIGPIPE) or Ctrl-C during the copy leaves nothing behind.
  std::error_code ec;
  fs::remove(stand_in_, ec);
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    std::fwrite(buffer, 1, static_cast<std::size_t>(in.gcount()), stdout);
    if (std::ferror(stdout)) break;  // main() reports a stdout that cannot take it
  }
  std::fflush(stdout);
}

}  // namespace brink::cli
