#include "cli/read_files.hpp"

#include <fmt/format.h>
#include <sys/stat.h>

#include <algorithm>
#include <system_error>

#include "brink/error.hpp"
#include "brink/io.hpp"
#include "cli/extensions.hpp"
#include "io/partial_read.hpp"

namespace brink::cli {

namespace fs = std::filesystem;

namespace {

// The absolute path with "." and ".." and the symlinks of its existing part resolved: how two names
// of a file not yet written are compared.
fs::path normalised(const fs::path& path) {
  std::error_code ec;
  fs::path key = fs::weakly_canonical(path, ec);
  if (ec) key = fs::absolute(path, ec).lexically_normal();
  return key;
}

}  // namespace

void ReadFiles::add(const fs::path& path, std::string role) {
  File file{path, std::move(role), normalised(path)};
  struct stat info {};
  if (::stat(path.c_str(), &info) == 0) {
    file.exists = true;
    file.device = info.st_dev;
    file.inode = info.st_ino;
  }
  files_.push_back(std::move(file));
}

void ReadFiles::add_input(const std::string& path, const std::string& format) {
  add(path, fmt::format("the input {}", path));
  // Listing them may fail as reading them will (a malformed index): then the read reports it first.
  try {
    if (io::is_pvtu_path(path) || format == "pvtu") {
      for (const fs::path& piece : io::pvtu_pieces(path))
        add(piece, fmt::format("piece {} of {}", piece.string(), path));
    } else if (io::is_collection_path(path)) {
      for (const io::CollectionEntry& entry : io::read_collection(path)) {
        add(entry.file, fmt::format("frame {} of {}", entry.file.string(), path));
        if (io::is_pvtu_path(entry.file))
          for (const fs::path& piece : io::pvtu_pieces(entry.file))
            add(piece,
                fmt::format("piece {} of {}, a frame of {}", piece.string(), entry.file.string(), path));
      }
    }
  } catch (const InputError&) {
  }
}

void ReadFiles::refuse_overwrite(const fs::path& output) const {
  struct stat info {};
  const bool exists = ::stat(output.c_str(), &info) == 0;
  const fs::path key = normalised(output);
  for (const File& file : files_) {
    const bool same =
        exists && file.exists ? file.device == info.st_dev && file.inode == info.st_ino : file.key == key;
    if (same)
      throw InputError(
          fmt::format("{}: refusing to overwrite an input file ({})", output.string(), file.role));
  }
}

void ReadFiles::refuse_removal(const fs::path& folder, const std::string& prefix, const std::string& suffix,
                               const fs::path& output) const {
  const fs::path where = normalised(folder);
  for (const File& file : files_) {
    const std::string name = file.key.filename().string();
    if (file.key.parent_path() != where || name.size() <= prefix.size() + suffix.size() ||
        !name.starts_with(prefix) || !name.ends_with(suffix))
      continue;
    const std::string number = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
    if (std::all_of(number.begin(), number.end(), [](char c) { return c >= '0' && c <= '9'; }))
      throw InputError(
          fmt::format("{}: refusing to write it: it would remove the stale piece {}, which is {}",
                      output.string(), file.path.string(), file.role));
  }
}

}  // namespace brink::cli
