#include "cli/labels.hpp"

#include <fmt/format.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>

#include "brink/error.hpp"

namespace brink::cli {

namespace {

// A FIFO hung eval, a device such as /dev/zero grew without bound, a directory read as "0 labels".
void require_regular(const std::filesystem::path& path) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0)
    throw InputError(fmt::format("{}: cannot open the labels file: {}", path.string(), std::strerror(errno)));
  const char* what = S_ISDIR(info.st_mode)    ? "a directory"
                     : S_ISFIFO(info.st_mode) ? "a FIFO (named pipe)"
                     : S_ISREG(info.st_mode)  ? nullptr
                                              : "a device or socket";
  if (what) throw InputError(fmt::format("{}: is {}, not a labels file", path.string(), what));
}

}  // namespace

std::vector<std::uint8_t> read_labels(const std::filesystem::path& path, std::size_t expected) {
  require_regular(path);
  std::ifstream in(path);
  if (!in) throw InputError(fmt::format("{}: cannot open the labels file", path.string()));
  std::vector<std::uint8_t> labels;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const auto last = line.find_last_not_of(" \t\r");
    const std::string value = line.substr(first, last - first + 1);
    if (value != "0" && value != "1")
      throw InputError(fmt::format("{}: line {}: expected 0 or 1, found '{}'", path.string(), number, value));
    labels.push_back(value == "1");
    if (labels.size() > expected)  // stop here: the rest of a huge file cannot make the count right
      throw InputError(
          fmt::format("{}: line {}: more labels than the {} particles", path.string(), number, expected));
  }
  if (labels.size() != expected)
    throw InputError(fmt::format("{}: {} labels for {} particles", path.string(), labels.size(), expected));
  return labels;
}

}  // namespace brink::cli
