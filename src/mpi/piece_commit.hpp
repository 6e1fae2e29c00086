// One output written as a piece per rank under an index (a .pvtu), atomically over the ranks: every
// piece is first written where no reader sees it, the pieces are put in place only once all were
// written, the root writes the index last and only then removes what the index replaced. A failure at
// any step, on any rank, removes the new pieces (and what prepare made), so an index never lists a
// missing piece; every rank then throws that error together (collective.hpp's agree).
#pragma once

#include <mpi.h>

#include <functional>
#include <vector>

namespace brink::mpi {

struct PieceSteps {
  // On the root: makes what the pieces need (their folder) and returns the new generation's number.
  std::function<unsigned()> prepare;
  // Every rank: writes its piece of `generation` out of sight; false when it has none.
  std::function<bool(unsigned generation)> write;
  // Every rank that wrote: puts the piece in place.
  std::function<void()> commit;
  // On the root: the index over the pieces of the ranks listed, then the replaced pieces removed.
  std::function<void(const std::vector<int>& ranks, unsigned generation)> index;
  // Every rank: removes its new piece, written or in place (nothing when it has none).
  std::function<void()> discard;
  // On the root, once every rank discarded: removes what prepare made.
  std::function<void()> undo_prepare;
};

// Collective over `comm`.
void commit_pieces(MPI_Comm comm, const PieceSteps& steps, int root = 0);

}  // namespace brink::mpi
