#include "mpi/collective.hpp"

#include <algorithm>
#include <exception>
#include <filesystem>
#include <new>

#include "brink/error.hpp"

namespace brink::mpi {

int rank_of(MPI_Comm comm) {
  int r = 0;
  MPI_Comm_rank(comm, &r);
  return r;
}

int size_of(MPI_Comm comm) {
  int s = 1;
  MPI_Comm_size(comm, &s);
  return s;
}

namespace {
constexpr std::size_t kMessageBytes = std::size_t{1} << 30;
}

void send_bytes(MPI_Comm comm, const void* data, std::size_t count, int to, int tag) {
  const char* bytes = static_cast<const char*>(data);
  for (std::size_t at = 0; at < count; at += kMessageBytes)
    MPI_Send(bytes + at, static_cast<int>(std::min(kMessageBytes, count - at)), MPI_BYTE, to, tag, comm);
}

void receive_bytes(MPI_Comm comm, void* data, std::size_t count, int from, int tag) {
  char* bytes = static_cast<char*>(data);
  for (std::size_t at = 0; at < count; at += kMessageBytes)
    MPI_Recv(bytes + at, static_cast<int>(std::min(kMessageBytes, count - at)), MPI_BYTE, from, tag, comm,
             MPI_STATUS_IGNORE);
}

std::string broadcast(MPI_Comm comm, std::string text, int root) {
  unsigned long long length = text.size();
  MPI_Bcast(&length, 1, MPI_UNSIGNED_LONG_LONG, root, comm);
  text.resize(length);
  MPI_Bcast(text.data(), static_cast<int>(length), MPI_CHAR, root, comm);
  return text;
}

void agree(MPI_Comm comm, const std::function<void()>& stage) {
  // 0: fine, 1: bad input, 2: internal error.
  int kind = 0;
  std::string message;
  try {
    stage();
  } catch (const InputError& e) {
    kind = 1, message = e.what();
  } catch (const std::filesystem::filesystem_error& e) {
    kind = 1, message = e.what();
  } catch (const std::bad_alloc&) {
    kind = 1, message = "not enough memory for this input";
  } catch (const std::exception& e) {
    kind = 2, message = e.what();
  }
  const int size = size_of(comm);
  // The lowest failing rank speaks for all.
  int first = kind != 0 ? rank_of(comm) : size;
  MPI_Allreduce(MPI_IN_PLACE, &first, 1, MPI_INT, MPI_MIN, comm);
  if (first == size) return;
  MPI_Bcast(&kind, 1, MPI_INT, first, comm);
  message = broadcast(comm, message, first);
  if (kind == 1) throw InputError(message);
  throw InternalError(message);
}

}  // namespace brink::mpi
