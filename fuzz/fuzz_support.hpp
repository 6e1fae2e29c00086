// Shared by the harnesses: the fuzz input as a file (the readers take paths), one per process so that
// parallel fuzzing jobs do not share it.
#pragma once

#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "brink/io.hpp"

namespace brink_fuzz {

// TMPDIR, else /dev/shm where there is one: on a disk's file system each input's write and read cost
// about as much as the parse (the VTK harness: 6,700 inputs/s in /tmp on ext4, 20,000 in /dev/shm).
inline std::filesystem::path scratch_root() {
  const char* tmp = std::getenv("TMPDIR");
  if (tmp && *tmp) return tmp;
  std::error_code ec;
  if (std::filesystem::is_directory("/dev/shm", ec)) return "/dev/shm";
  return "/tmp";
}

// Removed when the process exits normally; libFuzzer's crash and interrupt exits skip destructors, so
// after those a few small files stay behind.
class ScratchDir {
 public:
  ScratchDir() : path_(scratch_root() / ("brink-fuzz-" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline std::filesystem::path scratch_dir() {
  static const ScratchDir dir;
  return dir.path();
}

inline std::filesystem::path write_input(const std::uint8_t* data, std::size_t size, const char* name) {
  const std::filesystem::path path = scratch_dir() / name;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();
  if (size && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
  return path;
}

// What a reader returns must be what the API promises: dim 2 or 3, whole particles, finite values,
// each attribute a whole value per particle; and at least one particle unless `may_be_empty` (a
// collection's frame may hold none).
inline void check_read(const brink::io::ParticleData& particles, bool may_be_empty = false) {
  if (particles.dim != 2 && particles.dim != 3) std::abort();
  if (particles.coordinates.size() % static_cast<std::size_t>(particles.dim) != 0) std::abort();
  if (!may_be_empty && particles.size() == 0) std::abort();
  for (double c : particles.coordinates)
    if (!std::isfinite(c)) std::abort();
  for (const auto& a : brink::io::attribute_values(particles))
    if (particles.size() == 0 ? !a.bytes.empty() : a.bytes.size() % particles.size() != 0) std::abort();
}

}  // namespace brink_fuzz
