// Runs the brink binary in a scratch directory and captures its exit code and output.
#pragma once

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "support/run_cli.hpp"

namespace brink::test {

class Scratch {
 public:
  Scratch() {
    std::random_device rd;
    dir_ =
        std::filesystem::temp_directory_path() / ("brink-cli-" + std::to_string(rd()) + std::to_string(rd()));
    std::filesystem::create_directories(dir_);
  }
  ~Scratch() { std::filesystem::remove_all(dir_); }
  std::filesystem::path operator/(const std::string& name) const { return dir_ / name; }
  const std::filesystem::path& path() const { return dir_; }

  // Runs `brink ARGS` with the scratch directory as working directory.
  Run brink(const std::string& args) const { return run_in(dir_, brink_line(args)); }

  void write(const std::string& name, const std::string& content) const {
    std::ofstream(dir_ / name, std::ios::binary) << content;
  }

  // Files in the directory other than the ones listed.
  std::vector<std::string> files() const {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(dir_))
      names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
  // The files whose names start with `prefix`, sorted.
  std::vector<std::string> files_matching(const std::string& prefix) const {
    std::vector<std::string> names = files();
    std::erase_if(names, [&](const std::string& n) { return !n.starts_with(prefix); });
    return names;
  }

 private:
  std::filesystem::path dir_;
};

// 0/1 flags from a label-only text output.
inline std::vector<std::uint8_t> read_flags(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::vector<std::uint8_t> flags;
  for (int v; in >> v;) flags.push_back(static_cast<std::uint8_t>(v));
  return flags;
}

}  // namespace brink::test
