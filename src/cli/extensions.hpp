// A path's extension in lower case (".PVD" -> ".pvd"), as the CLI compares them: one copy for the
// files that tell .pvd, .pvtu and time-series outputs apart.
#pragma once

#include <cctype>
#include <filesystem>
#include <string>

namespace brink::cli {

inline std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace brink::cli
