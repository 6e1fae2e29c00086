#include "cli/pvtu_output.hpp"

#include <signal.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "brink/formats.hpp"
#include "cli/extensions.hpp"

namespace brink::cli {

namespace fs = std::filesystem;

namespace {

bool all_digits(std::string_view s) {
  return !s.empty() && s.size() <= 9 &&
         std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// The generation of a piece name (0: OUT_<rank>.vtu), or -1 when `filename` is none of `index`'s.
long generation_of(const fs::path& index, std::string_view filename) {
  const std::string prefix = index.stem().string() + "_";
  if (filename.size() <= prefix.size() + 4 || !filename.starts_with(prefix) ||
      !filename.ends_with(io::kPieceExtension))
    return -1;
  const std::string_view middle = filename.substr(prefix.size(), filename.size() - prefix.size() - 4);
  const std::size_t g = middle.find("_g");
  if (g == std::string_view::npos) return all_digits(middle) ? 0 : -1;
  const std::string_view rank = middle.substr(0, g), generation = middle.substr(g + 2);
  if (!all_digits(rank) || !all_digits(generation)) return -1;
  return std::stol(std::string(generation));
}

}  // namespace

bool is_pvtu(const fs::path& output) {
  return io::is_pvtu_path(output);
}

fs::path pvtu_piece(const fs::path& index, int rank, unsigned generation) {
  const std::string stem = index.stem().string();
  std::string name = stem + "_" + std::to_string(rank);
  if (generation > 0) name += "_g" + std::to_string(generation);
  return index.parent_path() / stem / (name + std::string(io::kPieceExtension));
}

unsigned next_piece_generation(const fs::path& index) {
  long highest = 0;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(pvtu_piece(index, 0).parent_path(), ec))
    if (e.is_regular_file(ec))
      highest = std::max(highest, generation_of(index, e.path().filename().string()));
  return static_cast<unsigned>(highest + 1);
}

bool is_piece_name(const fs::path& index, std::string_view filename) {
  return generation_of(index, filename) >= 0;
}

void remove_stale_pieces(const fs::path& index, std::span<const fs::path> pieces) {
  std::error_code ec;
  std::vector<fs::path> stale;
  for (const fs::directory_entry& e : fs::directory_iterator(pvtu_piece(index, 0).parent_path(), ec))
    if (e.is_regular_file(ec) && is_piece_name(index, e.path().filename().string()) &&
        std::find(pieces.begin(), pieces.end(), e.path()) == pieces.end())
      stale.push_back(e.path());
  for (const fs::path& p : stale) fs::remove(p, ec);
}

void test_kill_point(std::string_view point) {
  const char* at = std::getenv("BRINK_TEST_KILL_AT");
  if (at != nullptr && point == at) ::raise(SIGKILL);
}

}  // namespace brink::cli
