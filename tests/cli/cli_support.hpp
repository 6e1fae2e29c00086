// Runs the brink binary in a scratch directory and captures its exit code and output.
#pragma once

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "support/coordinate_rows.hpp"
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

  // Runs `brink ARGS` with the scratch directory as working directory, `env` ("NAME=VALUE ...")
  // before it on the command line.
  Run brink(const std::string& args, const std::string& env = "") const {
    return run_in(dir_, env.empty() ? brink_line(args) : env + " " + brink_line(args));
  }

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

// Coordinates (3 per particle) as .xyz text, moved by dx along x.
inline std::string xyz(std::vector<double> c, double dx = 0.0) {
  for (std::size_t i = 0; i < c.size(); i += 3) c[i] += dx;
  return test::coordinate_rows(c, 3);
}

// n lattice points as .xyz text, 5 per row and layer: `n` decides the particle count of a run.
inline std::string lattice_xyz(int n) {
  std::string text;
  for (int i = 0; i < n; ++i) {
    char line[48];
    std::snprintf(line, sizeof line, "%d %d %d\n", i % 5, (i / 5) % 5, i / 25);
    text += line;
  }
  return text;
}

// 0/1 flags from a label-only text output.
inline std::vector<std::uint8_t> read_flags(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::vector<std::uint8_t> flags;
  for (int v; in >> v;) flags.push_back(static_cast<std::uint8_t>(v));
  return flags;
}

}  // namespace brink::test
