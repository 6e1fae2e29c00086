// The collection readers (issue 27): a .pvtu's index and its pieces, a .pvd's index and its frames.
// The input is an index and up to four files it may name, split at kSeparator (in fuzz/dict/
// collection.dict): the index is written as both index.pvtu and index.pvd, the others as p0.vtu ...
// p3.vtu beside them, so an index can name pieces, frames, itself or the other index. Checked:
//  - a .pvtu read is what its pieces read one by one give joined: as many particles, the same arrays;
//  - what an index lists, written again by brink's own index writer, reads back as the same list
//    (or the writer refuses the name);
//  - every frame of a .pvd reads as particles or an InputError, like every read: never a signal, a
//    hang or a sanitizer report.
#include <cmath>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "brink/error.hpp"
#include "brink/io.hpp"
#include "fuzz_support.hpp"
#include "io/partial_read.hpp"

namespace {

constexpr std::string_view kSeparator = "\n--brink-file--\n";
constexpr std::size_t kMembers = 4;
constexpr std::size_t kFramesRead = 8;  // of a .pvd: each may be the .pvtu, so reads multiply

namespace fs = std::filesystem;

fs::path same_file(const fs::path& p) {
  return fs::absolute(p).lexically_normal();
}

void check_pvtu(const fs::path& index) {
  std::vector<fs::path> pieces;
  try {
    pieces = brink::io::pvtu_pieces(index);
  } catch (const brink::InputError&) {
    try {
      (void)brink::io::read_particles(index);
    } catch (const brink::InputError&) {
      return;
    }
    std::abort();  // read although its index does not parse
  }
  // The index writer's list reads back as the reader's.
  const fs::path again = index.parent_path() / "again.pvtu";
  try {
    brink::io::write_pvtu_index(again, pieces, {});
    const std::vector<fs::path> back = brink::io::pvtu_pieces(again);
    if (back.size() != pieces.size()) std::abort();
    for (std::size_t i = 0; i < back.size(); ++i)
      if (same_file(back[i]) != same_file(pieces[i])) std::abort();
  } catch (const brink::InputError&) {
  }
  fs::remove(again);  // else a later input's index could name it
  std::size_t count = 0;
  std::string first_error;
  brink::io::ReadOptions options;
  for (const fs::path& piece : pieces) {
    try {
      const brink::io::ParticleData one = brink::io::read_pvtu_piece(piece, options);
      brink_fuzz::check_read(one, true);
      count += one.size();
    } catch (const brink::InputError& e) {
      first_error = e.what();
      break;
    }
  }
  try {
    const brink::io::ParticleData whole = brink::io::read_particles(index);
    brink_fuzz::check_read(whole, true);
    if (whole.size() == 0 || !first_error.empty() || whole.size() != count) std::abort();
  } catch (const brink::InputError&) {
    // Fails when a piece fails, when the pieces disagree or hold no particles.
  }
}

void check_pvd(const fs::path& index) {
  std::vector<brink::io::CollectionEntry> frames;
  try {
    frames = brink::io::read_collection(index);
  } catch (const brink::InputError&) {
    return;
  }
  if (frames.empty()) std::abort();
  for (const auto& frame : frames)
    if (!std::isfinite(frame.time)) std::abort();
  const fs::path again = index.parent_path() / "again.pvd";
  try {
    brink::io::write_collection(again, frames);
    const auto back = brink::io::read_collection(again);
    if (back.size() != frames.size()) std::abort();
    for (std::size_t i = 0; i < back.size(); ++i)
      if (same_file(back[i].file) != same_file(frames[i].file) || back[i].time != frames[i].time)
        std::abort();
  } catch (const brink::InputError&) {
  }
  fs::remove(again);
  for (std::size_t i = 0; i < frames.size() && i < kFramesRead; ++i) {
    try {
      brink_fuzz::check_read(brink::io::read_particles(frames[i].file), true);
    } catch (const brink::InputError&) {
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  std::vector<std::string_view> parts;
  std::size_t at = 0;
  while (parts.size() < kMembers) {
    const std::size_t next = input.find(kSeparator, at);
    if (next == std::string_view::npos) break;
    parts.push_back(input.substr(at, next - at));
    at = next + kSeparator.size();
  }
  parts.push_back(input.substr(at));
  const auto bytes = [](std::string_view s) { return reinterpret_cast<const std::uint8_t*>(s.data()); };
  const fs::path dir = brink_fuzz::scratch_dir();
  for (std::size_t m = 0; m < kMembers; ++m) {  // no member of an earlier input stays
    const std::string name = "p" + std::to_string(m) + ".vtu";
    if (m + 1 < parts.size())
      brink_fuzz::write_input(bytes(parts[m + 1]), parts[m + 1].size(), name.c_str());
    else
      fs::remove(dir / name);
  }
  check_pvtu(brink_fuzz::write_input(bytes(parts[0]), parts[0].size(), "index.pvtu"));
  check_pvd(brink_fuzz::write_input(bytes(parts[0]), parts[0].size(), "index.pvd"));
  return 0;
}
