#include "mpi/distributed_read.hpp"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <limits>
#include <numeric>
#include <optional>

#include "brink/error.hpp"
#include "brink/formats.hpp"
#include "io/partial_read.hpp"
#include "mpi/collective.hpp"
#include "mpi/two_dimensional.hpp"

namespace brink::mpi {
namespace {

constexpr int kScatterTag = 21;

double cpu_now() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

enum class Kind : int { whole = 0, ply = 1, pvtu = 2, hdf5 = 3, vtk_xml = 4 };

// By the format named, else the extension's row (brink/formats.hpp): only formats with ranges there.
Kind kind_of(const std::string& path, const io::ReadOptions& options) {
  const io::FileFormat* row = io::format_of(path);
  std::string f = options.format;
  if (f.empty() && row && row->ranges) f = row->reads_as;
  if (f == "ply") return Kind::ply;
  if (f == "pvtu") return Kind::pvtu;
  if (f == "hdf5") return Kind::hdf5;
  if (f == "vtkxml" || f == "vtu" || f == "vtp") return Kind::vtk_xml;
  return Kind::whole;
}

// The options of a first read: the file's own dimension, which --dim 2 then reduces over all ranks.
io::ReadOptions natural(const io::ReadOptions& options) {
  io::ReadOptions first = options;
  if (first.dim == 2) first.dim = 0;
  return first;
}

// The particles [begin, end) of a file read by ranges.
io::ParticleData read_range(Kind kind, const std::string& path, std::uint64_t begin, std::uint64_t end,
                            const io::ReadOptions& options) {
  switch (kind) {
    case Kind::ply:
      return io::read_ply_vertex_range(path, begin, end, options);
    case Kind::vtk_xml:
      return io::read_vtk_xml_point_range(path, begin, end, options);
    case Kind::hdf5:
      return io::read_hdf5_range(path, begin, end, options);
    default:
      throw InternalError(path + ": not a file read by ranges");
  }
}

// This rank's share of `n` items: [n r / P, n (r + 1) / P).
std::pair<std::uint64_t, std::uint64_t> equal_run(std::uint64_t n, int rank, int size) {
  // floor(n r / P) without the overflow of n r.
  const auto at = [&](std::uint64_t r) {
    const std::uint64_t p = static_cast<std::uint64_t>(size);
    return n / p * r + n % p * r / p;
  };
  return {at(static_cast<std::uint64_t>(rank)), at(static_cast<std::uint64_t>(rank) + 1)};
}

// The pieces of a .pvtu for this rank: consecutive pieces, each to the rank in whose equal share of
// the bytes its middle byte lies.
std::vector<std::filesystem::path> my_pieces(MPI_Comm comm, const std::string& path, int root) {
  const int me = rank_of(comm), size = size_of(comm);
  std::string names;
  std::vector<std::uint64_t> bytes;
  agree(comm, [&] {
    if (me != root) return;
    for (const auto& piece : io::pvtu_pieces(path)) {
      // A piece that is missing counts 0 bytes here; the rank that reads it reports it as the serial
      // reader does.
      std::error_code ec;
      const std::uint64_t b = std::filesystem::file_size(piece, ec);
      names += piece.string() + '\0';
      bytes.push_back(ec ? 0 : b);
    }
  });
  names = broadcast(comm, names, root);
  std::uint64_t count = bytes.size();
  MPI_Bcast(&count, 1, MPI_UINT64_T, root, comm);
  bytes.resize(count);
  MPI_Bcast(bytes.data(), static_cast<int>(count), MPI_UINT64_T, root, comm);
  const long double total = std::accumulate(bytes.begin(), bytes.end(), 0.0L);
  std::vector<std::filesystem::path> mine;
  long double before = 0;
  std::size_t at = 0;
  for (std::uint64_t p = 0; p < count; ++p) {
    const std::size_t end = names.find('\0', at);
    const long double middle = before + bytes[p] / 2.0L;
    const int owner = total > 0 ? std::min(size - 1, static_cast<int>(middle * size / total))
                                : static_cast<int>(p * size / count);
    if (owner == me) mine.emplace_back(names.substr(at, end - at));
    before += bytes[p];
    at = end + 1;
  }
  return mine;
}

io::ParticleData read_pieces(const std::string& path, const std::vector<std::filesystem::path>& pieces,
                             const io::ReadOptions& options) {
  io::PieceJoiner joiner(path);
  for (const std::filesystem::path& piece : pieces) joiner.add(io::read_pvtu_piece(piece, options));
  return joiner.finish();
}

// The root's read of the whole file, sent out in equal runs.
void scatter_whole(MPI_Comm comm, ReadShare& share, const std::function<io::ParticleData()>& read_whole,
                   int root) {
  const int me = rank_of(comm), size = size_of(comm);
  io::ParticleData data;
  agree(comm, [&] {
    if (me == root) data = read_whole();
  });
  share.layout = agree_layout(comm, data, "");
  share.total = data.size();
  MPI_Bcast(&share.total, 1, MPI_UINT64_T, root, comm);
  const int dim = share.layout.dim;
  const std::size_t record = share.layout.bytes;
  const auto [first, end] = equal_run(share.total, me, size);
  share.first = first;
  if (me == root) {
    for (int r = 0; r < size; ++r) {
      const auto [b, e] = equal_run(share.total, r, size);
      std::vector<std::byte> records = pack_records(data, share.layout, b, e);
      if (r == root) {
        share.coordinates.assign(data.coordinates.begin() + b * dim, data.coordinates.begin() + e * dim);
        share.records = std::move(records);
        continue;
      }
      send_bytes(comm, &data.coordinates[b * dim], (e - b) * dim * sizeof(double), r, kScatterTag);
      send_bytes(comm, records.data(), records.size(), r, kScatterTag);
    }
  } else {
    share.coordinates.resize((end - first) * dim);
    share.records.resize((end - first) * record);
    receive_bytes(comm, share.coordinates.data(), share.coordinates.size() * sizeof(double), root,
                  kScatterTag);
    receive_bytes(comm, share.records.data(), share.records.size(), root, kScatterTag);
  }
}

// 3-D particles whose z is 0 on every rank become 2-D, as the whole-file HDF5 reader makes them.
void flatten_if_zero_z(MPI_Comm comm, io::ParticleData& data) {
  int flat = 1;
  for (std::size_t i = 0; i < data.size() && flat; ++i) flat = data.coordinates[3 * i + 2] == 0.0;
  MPI_Allreduce(MPI_IN_PLACE, &flat, 1, MPI_INT, MPI_LAND, comm);
  if (!flat) return;
  const std::size_t n = data.size();
  for (std::size_t i = 0; i < n; ++i) {
    data.coordinates[2 * i] = data.coordinates[3 * i];
    data.coordinates[2 * i + 1] = data.coordinates[3 * i + 1];
  }
  data.coordinates.resize(2 * n);
  data.coordinates.shrink_to_fit();
  data.dim = 2;
}

}  // namespace

bool per_rank_readable(const std::string& path, const io::ReadOptions& options) {
  switch (kind_of(path, options)) {
    case Kind::ply:
      return io::ply_vertex_range_count(path).has_value();
    case Kind::vtk_xml:
      return io::vtk_xml_point_range_count(path, natural(options)).has_value();
    case Kind::pvtu:
    case Kind::hdf5:
      return true;
    case Kind::whole:
      return false;
  }
  return false;
}

ReadShare read_shared(MPI_Comm comm, const std::string& path, const io::ReadOptions& options, bool per_rank,
                      const std::function<io::ParticleData()>& read_whole, int root) {
  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = cpu_now();
  const int me = rank_of(comm), size = size_of(comm);
  ReadShare share;
  // The root looks at the file first: whether it can be shared, and its particle count.
  int kind = static_cast<int>(Kind::whole);
  std::uint64_t count = 0;
  int has_z = 0;
  agree(comm, [&] {
    if (me != root || !per_rank) return;
    kind = static_cast<int>(kind_of(path, options));
    std::optional<std::size_t> ranges;
    if (kind == static_cast<int>(Kind::ply)) {
      ranges = io::ply_vertex_range_count(path);
    } else if (kind == static_cast<int>(Kind::vtk_xml)) {
      ranges = io::vtk_xml_point_range_count(path, natural(options));
    } else if (kind == static_cast<int>(Kind::hdf5)) {
      const io::Hdf5Shape shape = io::hdf5_shape(path, options);
      ranges = shape.count;
      has_z = shape.has_z;
    }
    if (kind != static_cast<int>(Kind::pvtu)) {
      if (ranges)
        count = *ranges;
      else
        kind = static_cast<int>(Kind::whole);
    }
  });
  MPI_Bcast(&kind, 1, MPI_INT, root, comm);
  MPI_Bcast(&count, 1, MPI_UINT64_T, root, comm);
  MPI_Bcast(&has_z, 1, MPI_INT, root, comm);

  if (kind == static_cast<int>(Kind::whole)) {
    scatter_whole(comm, share, read_whole, root);
  } else {
    share.per_rank = true;
    const Kind k = static_cast<Kind>(kind);
    // Named variables, not a structured binding: the lambdas below capture them (clang 14 cannot).
    const auto run = equal_run(count, me, size);
    const std::uint64_t begin = run.first, end = run.second;
    std::vector<std::filesystem::path> pieces;
    if (k == Kind::pvtu) pieces = my_pieces(comm, path, root);
    // This rank's share read with `with`, every rank together.
    const auto read_mine = [&](const io::ReadOptions& with) {
      io::ParticleData data;
      agree(comm, [&] {
        if (k == Kind::pvtu) {
          if (!pieces.empty()) data = read_pieces(path, pieces, with);
        } else if (begin < end) {
          data = read_range(k, path, begin, end, with);
        }
      });
      return data;
    };
    // First the file's own dimension. A PySPH file is 2-D when z is absent or zero for every particle:
    // read z, then decide together.
    io::ReadOptions first_read = natural(options);
    const bool flat_decides = k == Kind::hdf5 && first_read.dim == 0 && has_z;
    if (flat_decides) first_read.dim = 3;
    io::ParticleData data = read_mine(first_read);
    if (flat_decides) flatten_if_zero_z(comm, data);
    if (k == Kind::pvtu) {
      std::uint64_t n = data.size();
      MPI_Exscan(&n, &share.first, 1, MPI_UINT64_T, MPI_SUM, comm);
      if (me == 0) share.first = 0;
      MPI_Allreduce(&n, &share.total, 1, MPI_UINT64_T, MPI_SUM, comm);
      if (share.total == 0) throw InputError(path + ": no particles in any piece");
    } else {
      share.first = begin;
      share.total = count;
    }
    // Then --dim 2, as the serial reader does it on the whole frame.
    if (options.dim == 2) {
      const Plane plane = choose_plane(comm, data, share.first, options, path);
      if (plane == Plane::drop_z) {
        data = {};
        data = read_mine(options);
      } else {
        project(data, plane);
      }
    }
    share.layout = agree_layout(comm, data, path);
    share.records = pack_records(data, share.layout, 0, data.size());
    share.coordinates = std::move(data.coordinates);
  }

  // The extent, for the planar check.
  const int dim = share.layout.dim;
  const double inf = std::numeric_limits<double>::infinity();
  share.lower = {inf, inf, inf};
  share.upper = {-inf, -inf, -inf};
  for (std::size_t i = 0; i < share.size(); ++i)
    for (int a = 0; a < dim; ++a) {
      share.lower[a] = std::min(share.lower[a], share.coordinates[i * dim + a]);
      share.upper[a] = std::max(share.upper[a], share.coordinates[i * dim + a]);
    }
  MPI_Allreduce(MPI_IN_PLACE, share.lower.data(), 3, MPI_DOUBLE, MPI_MIN, comm);
  MPI_Allreduce(MPI_IN_PLACE, share.upper.data(), 3, MPI_DOUBLE, MPI_MAX, comm);
  share.read_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  share.read_cpu_seconds = cpu_now() - cpu_start;
  return share;
}

}  // namespace brink::mpi
