#include "mpi/piece_commit.hpp"

#include "mpi/collective.hpp"

namespace brink::mpi {

void commit_pieces(MPI_Comm comm, const PieceSteps& steps, int root) {
  const int me = rank_of(comm), size = size_of(comm);
  unsigned generation = 0;
  agree(comm, [&] {
    if (me == root) generation = steps.prepare();
  });
  MPI_Bcast(&generation, 1, MPI_UNSIGNED, root, comm);
  const auto roll_back = [&] {
    steps.discard();
    agree(comm, [] {});  // every rank's piece is gone before the root undoes prepare
    if (me == root) steps.undo_prepare();
  };
  int mine = 0;
  try {
    agree(comm, [&] { mine = steps.write(generation) ? 1 : 0; });
  } catch (...) {
    roll_back();
    throw;
  }
  std::vector<int> wrote(me == root ? size : 0);
  MPI_Gather(&mine, 1, MPI_INT, wrote.data(), 1, MPI_INT, root, comm);
  try {
    agree(comm, [&] {
      if (mine) steps.commit();
    });
    agree(comm, [&] {
      if (me != root) return;
      std::vector<int> ranks;
      for (int r = 0; r < size; ++r)
        if (wrote[r]) ranks.push_back(r);
      steps.index(ranks, generation);
    });
  } catch (...) {
    roll_back();
    throw;
  }
}

}  // namespace brink::mpi
