// The pieces of a .pvtu output and how one run replaces another's as one commit. OUT.pvtu lists
// OUT/OUT_<rank>_g<N>.vtu, one per MPI rank: every run writes its pieces under a new generation N, so
// the pieces the earlier index lists stay untouched until the new index is renamed over it; only then
// are the earlier run's pieces removed. An interruption at any point leaves either the earlier output
// or the new one whole (at worst with unlisted pieces that the next run removes).
#pragma once

#include <filesystem>
#include <span>
#include <string_view>

namespace brink::cli {

bool is_pvtu(const std::filesystem::path& output);
// The piece of `rank` under a .pvtu index in generation `generation`: OUT.pvtu -> OUT/OUT_<rank>_g<N>.vtu;
// generation 0 is the name brink used before generations, OUT/OUT_<rank>.vtu.
std::filesystem::path pvtu_piece(const std::filesystem::path& index, int rank, unsigned generation = 0);
// One more than the highest generation of the piece files now in the index's folder (1 when none): a
// name that no file there has (a folder of that name is in the way, and the write says so).
unsigned next_piece_generation(const std::filesystem::path& index);
// Whether `filename` is a piece name of `index` (OUT_<digits>.vtu or OUT_<digits>_g<digits>.vtu).
bool is_piece_name(const std::filesystem::path& index, std::string_view filename);
// After `index` was renamed into place over `pieces`: removes the other piece names in its folder (the
// earlier run's pieces, pieces of an interrupted run), regular files only. Other files are left alone.
void remove_stale_pieces(const std::filesystem::path& index, std::span<const std::filesystem::path> pieces);

// A point where a test may stop the process as a power cut would (SIGKILL, nothing cleaned up): when
// the environment variable BRINK_TEST_KILL_AT equals `point`. Used only by the tests of the commit
// order; unset, it does nothing.
void test_kill_point(std::string_view point);

}  // namespace brink::cli
