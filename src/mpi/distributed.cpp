#include "mpi/distributed.hpp"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <limits>
#include <memory>
#include <numeric>

#include "brink/error.hpp"
#include "brink/share.hpp"
#include "mpi/collective.hpp"
#include "mpi/decomposition.hpp"

namespace brink::mpi {
namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// CPU seconds of the process so far: on a machine shared with other work, the cost that the wall
// clock hides.
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// MPI_Alltoallv of `send` (per-destination blocks of `counts` items) for any trivially copyable
// item type sent as bytes; returns the received items, blocks in source rank order. Counts are in
// items; each block must stay below 2^31 bytes.
template <class T>
std::vector<T> all_to_all(MPI_Comm comm, const std::vector<T>& send,
                          const std::vector<std::uint64_t>& counts) {
  const int size = size_of(comm);
  std::vector<int> send_bytes(size), recv_bytes(size), send_at(size), recv_at(size);
  for (int r = 0; r < size; ++r) {
    if (counts[r] * sizeof(T) > static_cast<std::uint64_t>(std::numeric_limits<int>::max()))
      throw InputError("mpi: a rank's share exceeds 2 GiB for one peer: use more ranks");
    send_bytes[r] = static_cast<int>(counts[r] * sizeof(T));
  }
  MPI_Alltoall(send_bytes.data(), 1, MPI_INT, recv_bytes.data(), 1, MPI_INT, comm);
  std::uint64_t in = 0, out = 0;
  for (int r = 0; r < size; ++r) {
    send_at[r] = static_cast<int>(out), recv_at[r] = static_cast<int>(in);
    out += static_cast<std::uint64_t>(send_bytes[r]);
    in += static_cast<std::uint64_t>(recv_bytes[r]);
  }
  if (in > static_cast<std::uint64_t>(std::numeric_limits<int>::max()) ||
      out > static_cast<std::uint64_t>(std::numeric_limits<int>::max()))
    throw InputError("mpi: a rank's share exceeds 2 GiB: use more ranks");
  std::vector<T> received(in / sizeof(T));
  MPI_Alltoallv(send.data(), send_bytes.data(), send_at.data(), MPI_BYTE, received.data(), recv_bytes.data(),
                recv_at.data(), MPI_BYTE, comm);
  return received;
}

// The particles bound for each rank, grouped by destination.
template <class T>
struct Outbox {
  std::vector<std::vector<T>> to;
  explicit Outbox(int ranks) : to(ranks) {}
  // All items in destination order, and the number of items for each destination.
  std::vector<T> flat(std::vector<std::uint64_t>& counts) const {
    std::vector<T> all;
    counts.assign(to.size(), 0);
    for (std::size_t r = 0; r < to.size(); ++r) {
      all.insert(all.end(), to[r].begin(), to[r].end());
      counts[r] = to[r].size();
    }
    return all;
  }
};

constexpr int kGatherTag = 11;
constexpr std::uint64_t kBlock = std::uint64_t{1} << 20;  // particles per message of gather_in_order

// A stage that only the root runs (an allocation) while the others wait in a collective: its error
// reaches every rank.
void agree_on_root(MPI_Comm comm, int root, const std::function<void()>& stage) {
  agree(comm, [&] {
    if (rank_of(comm) == root) stage();
  });
}

}  // namespace

ShareOutcome detect_owned(MPI_Comm comm, std::span<const double> coordinates, std::uint64_t first_index,
                          int dim, const MethodOptions& options, const Travelling& travelling, int root) {
  const auto start = Clock::now();
  const int size = size_of(comm), me = rank_of(comm);
  ShareOutcome result;
  ShareStats mine;
  const std::size_t record = travelling.record_bytes;

  // The frame's lower corner anchors every method's grid, so every rank needs the global one.
  std::array<double, 3> corner{};
  std::size_t n = 0;
  agree(comm, [&] {
    if (dim != 2 && dim != 3) throw InputError("mpi: dimension must be 2 or 3");
    ghost_layer(options);  // refuses the methods without a share version, on every rank alike
    n = coordinates.size() / static_cast<std::size_t>(dim);
    if (travelling.records.size() != n * record)
      throw InternalError("mpi: the particles' records do not match their count");
    corner = lower_corner(coordinates, dim);
  });
  const double empty = std::numeric_limits<double>::infinity();
  if (n == 0) corner = {empty, empty, empty};
  MPI_Allreduce(MPI_IN_PLACE, corner.data(), 3, MPI_DOUBLE, MPI_MIN, comm);
  if (dim == 2) corner[2] = 0.0;
  result.particle_count = n;
  MPI_Allreduce(MPI_IN_PLACE, &result.particle_count, 1, MPI_UINT64_T, MPI_SUM, comm);
  if (result.particle_count == 0) {
    if (travelling.release_input) travelling.release_input();
    if (me == root) result.ranks.assign(size, ShareStats{});
    result.seconds = since(start);
    return result;
  }

  // Cells in the method's grid, the bisection, and where each particle goes.
  std::vector<Cell> cells(n);
  std::unique_ptr<ShareGrid> grid;
  agree(comm, [&] {
    grid = std::make_unique<ShareGrid>(options, dim, corner);
    for (std::size_t i = 0; i < n; ++i) cells[i] = grid->cell_of(&coordinates[i * dim]);
  });
  const Decomposition parts = Decomposition::bisect(comm, cells, dim);
  const int layers = grid->ghost().cells;
  Outbox<double> owned_out(size), ghost_out(size);
  Outbox<std::uint64_t> index_out(size);
  Outbox<std::byte> record_out(record > 0 ? size : 0);
  std::vector<int> near;
  for (std::size_t i = 0; i < n; ++i) {
    const double* p = &coordinates[i * dim];
    const int owner = parts.owner(cells[i]);
    owned_out.to[owner].insert(owned_out.to[owner].end(), p, p + dim);
    index_out.to[owner].push_back(first_index + i);
    if (record > 0) {
      const std::byte* r = &travelling.records[i * record];
      record_out.to[owner].insert(record_out.to[owner].end(), r, r + record);
    }
    near.clear();
    parts.ranks_near(cells[i], layers, owner, near);
    for (const int r : near) ghost_out.to[r].insert(ghost_out.to[r].end(), p, p + dim);
  }
  std::vector<Cell>().swap(cells);
  if (travelling.release_input) travelling.release_input();

  std::vector<std::uint64_t> counts;
  std::vector<double> share;
  OwnedShare& owned = result.owned;
  agree(comm, [&] {
    std::vector<double> send = owned_out.flat(counts);
    owned_out = Outbox<double>(0);
    share = all_to_all(comm, send, counts);
    std::vector<std::uint64_t> index_counts;
    {
      const std::vector<std::uint64_t> indices = index_out.flat(index_counts);
      index_out = Outbox<std::uint64_t>(0);
      owned.index = all_to_all(comm, indices, index_counts);
    }
    if (record > 0) {
      std::vector<std::uint64_t> record_counts;
      const std::vector<std::byte> records = record_out.flat(record_counts);
      record_out = Outbox<std::byte>(0);
      owned.records = all_to_all(comm, records, record_counts);
    }
    send = ghost_out.flat(counts);
    ghost_out = Outbox<double>(0);
    for (int r = 0; r < size; ++r) mine.ghost_bytes_out += counts[r] * sizeof(double);
    const std::vector<double> ghosts = all_to_all(comm, send, counts);
    share.insert(share.end(), ghosts.begin(), ghosts.end());
    mine.ghosts = ghosts.size() / dim;
    mine.ghost_bytes_in = ghosts.size() * sizeof(double);
  });
  mine.owned = owned.index.size();
  mine.owned_bytes_in = mine.owned * (dim * sizeof(double) + sizeof(std::uint64_t) + record);
  mine.exchange_seconds = since(start);

  // The share, on every rank.
  MethodResult flags;
  const double cpu_before = cpu_seconds();
  agree(comm, [&] { flags = find_boundary_share(share, owned.index.size(), dim, corner, options); });
  mine.detect_cpu_seconds = cpu_seconds() - cpu_before;
  mine.detect_seconds = flags.seconds;
  share.resize(owned.index.size() * dim);
  share.shrink_to_fit();
  owned.coordinates = std::move(share);
  owned.is_boundary = std::move(flags.is_boundary);
  result.boundary_count = flags.boundary_count;
  MPI_Allreduce(MPI_IN_PLACE, &result.boundary_count, 1, MPI_UINT64_T, MPI_SUM, comm);
  if (me == root) result.ranks.resize(size);
  MPI_Gather(&mine, sizeof(ShareStats), MPI_BYTE, result.ranks.data(), sizeof(ShareStats), MPI_BYTE, root,
             comm);
  result.seconds = since(start);
  return result;
}

InOrder gather_in_order(MPI_Comm comm, const OwnedShare& owned, std::uint64_t particle_count, int dim,
                        std::size_t record_bytes, int root) {
  const int size = size_of(comm), me = rank_of(comm);
  InOrder all;
  std::vector<std::uint8_t> seen;
  agree_on_root(comm, root, [&] {
    all.coordinates.assign(particle_count * dim, 0.0);
    all.records.assign(particle_count * record_bytes, std::byte{0});
    all.is_boundary.assign(particle_count, 0);
    seen.assign(particle_count, 0);
  });
  const std::uint64_t count = owned.index.size();
  if (me != root) {
    // The owned particles in blocks of at most kBlock of them, below MPI's 2^31 count for any record.
    MPI_Send(&count, 1, MPI_UINT64_T, root, kGatherTag, comm);
    for (std::uint64_t at = 0; at < count; at += kBlock) {
      const int k = static_cast<int>(std::min<std::uint64_t>(kBlock, count - at));
      MPI_Send(&owned.index[at], k, MPI_UINT64_T, root, kGatherTag, comm);
      MPI_Send(&owned.coordinates[at * dim], k * dim, MPI_DOUBLE, root, kGatherTag, comm);
      MPI_Send(&owned.is_boundary[at], k, MPI_UINT8_T, root, kGatherTag, comm);
      if (record_bytes > 0)
        send_bytes(comm, &owned.records[at * record_bytes], k * record_bytes, root, kGatherTag);
    }
    agree(comm, [] {});
    return all;
  }
  std::vector<std::uint64_t> index;
  std::vector<double> coordinates;
  std::vector<std::uint8_t> flags;
  std::vector<std::byte> records;
  bool overlap = false;
  const auto place = [&](std::size_t k, const std::uint64_t* idx, const double* c, const std::uint8_t* f,
                         const std::byte* r) {
    for (std::size_t i = 0; i < k; ++i) {
      const std::uint64_t at = idx[i];
      if (at >= particle_count || seen[at]) {
        overlap = true;
        continue;
      }
      seen[at] = 1;
      std::copy(c + i * dim, c + (i + 1) * dim, &all.coordinates[at * dim]);
      all.is_boundary[at] = f[i];
      if (record_bytes > 0)
        std::copy(r + i * record_bytes, r + (i + 1) * record_bytes, &all.records[at * record_bytes]);
    }
  };
  place(owned.index.size(), owned.index.data(), owned.coordinates.data(), owned.is_boundary.data(),
        owned.records.data());
  for (int source = 0; source < size; ++source) {
    if (source == root) continue;
    std::uint64_t theirs = 0;
    MPI_Recv(&theirs, 1, MPI_UINT64_T, source, kGatherTag, comm, MPI_STATUS_IGNORE);
    for (std::uint64_t at = 0; at < theirs; at += kBlock) {
      const int k = static_cast<int>(std::min<std::uint64_t>(kBlock, theirs - at));
      index.resize(k), coordinates.resize(static_cast<std::size_t>(k) * dim), flags.resize(k);
      records.resize(static_cast<std::size_t>(k) * record_bytes);
      MPI_Recv(index.data(), k, MPI_UINT64_T, source, kGatherTag, comm, MPI_STATUS_IGNORE);
      MPI_Recv(coordinates.data(), k * dim, MPI_DOUBLE, source, kGatherTag, comm, MPI_STATUS_IGNORE);
      MPI_Recv(flags.data(), k, MPI_UINT8_T, source, kGatherTag, comm, MPI_STATUS_IGNORE);
      if (record_bytes > 0) receive_bytes(comm, records.data(), records.size(), source, kGatherTag);
      place(k, index.data(), coordinates.data(), flags.data(), records.data());
    }
  }
  agree(comm, [&] {
    std::size_t missing = 0;
    for (const std::uint8_t s : seen) missing += s == 0;
    if (overlap || missing > 0)
      throw InternalError(
          "mpi: the owned particles do not cover the frame once (overlapping first_index ranges)");
  });
  return all;
}

DistributedResult find_boundary_distributed(MPI_Comm comm, std::span<const double> coordinates,
                                            std::uint64_t first_index, int dim, const MethodOptions& options,
                                            int root) {
  const auto start = Clock::now();
  const int size = size_of(comm), me = rank_of(comm);
  ShareOutcome shared = detect_owned(comm, coordinates, first_index, dim, options, {}, root);
  DistributedResult result;
  result.particle_count = shared.particle_count;
  result.boundary_count = shared.boundary_count;
  result.ranks = std::move(shared.ranks);
  const OwnedShare& owned_share = shared.owned;

  const int owned = static_cast<int>(owned_share.index.size());
  std::vector<int> owned_counts(me == root ? size : 0), at(me == root ? size : 0);
  MPI_Gather(&owned, 1, MPI_INT, owned_counts.data(), 1, MPI_INT, root, comm);
  std::vector<std::uint64_t> all_index;
  std::vector<std::uint8_t> all_flags;
  if (me == root) {
    std::exclusive_scan(owned_counts.begin(), owned_counts.end(), at.begin(), 0);
    const std::size_t total =
        static_cast<std::size_t>(at.back()) + static_cast<std::size_t>(owned_counts.back());
    all_index.resize(total);
    all_flags.resize(total);
  }
  MPI_Gatherv(owned_share.index.data(), owned, MPI_UINT64_T, all_index.data(), owned_counts.data(), at.data(),
              MPI_UINT64_T, root, comm);
  MPI_Gatherv(owned_share.is_boundary.data(), owned, MPI_UINT8_T, all_flags.data(), owned_counts.data(),
              at.data(), MPI_UINT8_T, root, comm);
  agree(comm, [&] {
    if (me != root) return;
    result.is_boundary.assign(result.particle_count, 0);
    for (std::size_t i = 0; i < all_index.size(); ++i) {
      if (all_index[i] >= result.particle_count)
        throw InternalError(
            "mpi: a particle index beyond the frame came back (overlapping first_index ranges)");
      result.is_boundary[all_index[i]] = all_flags[i];
    }
  });
  result.seconds = since(start);
  return result;
}

}  // namespace brink::mpi
