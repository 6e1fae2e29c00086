// Errors under MPI: a stage that throws on one rank must end every rank, with one message and no
// rank left waiting in a collective for it.
#pragma once

#include <mpi.h>

#include <cstddef>
#include <functional>
#include <string>

namespace brink::mpi {

// Runs `stage` on every rank of `comm` (a collective call), then agrees on the outcome: when it threw
// on any rank, every rank throws the error of the lowest such rank (InputError for bad input, an
// unreadable file or too little memory; InternalError for the rest), so all ranks leave together.
void agree(MPI_Comm comm, const std::function<void()>& stage);

// The communicator's rank and size.
int rank_of(MPI_Comm comm);
int size_of(MPI_Comm comm);

// Point-to-point bytes of any count, in messages of at most 1 GiB (MPI counts are int).
void send_bytes(MPI_Comm comm, const void* data, std::size_t count, int to, int tag);
void receive_bytes(MPI_Comm comm, void* data, std::size_t count, int from, int tag);

// Sends `text` from rank `root` to every rank of `comm`; returns it on every rank.
std::string broadcast(MPI_Comm comm, std::string text, int root = 0);

}  // namespace brink::mpi
