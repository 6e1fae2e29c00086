#include "mpi/distributed_surface.hpp"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <ctime>
#include <exception>
#include <new>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

#include "brink/error.hpp"
#include "mpi/collective.hpp"
#include "surface/marching_tetrahedra.hpp"

namespace brink::mpi {
namespace {

constexpr int kPackageTag = 41, kPieceTag = 42;
constexpr int E = surface::BlockField::edge;

// Trivially copyable values and vectors of them, one after another in a byte buffer.
class Writer {
 public:
  template <class T>
  void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    put(&v, sizeof v);
  }
  template <class T>
  void list(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    value(static_cast<std::uint64_t>(v.size()));
    put(v.data(), v.size() * sizeof(T));
  }
  std::vector<std::byte>& bytes() { return bytes_; }

 private:
  void put(const void* data, std::size_t n) {
    const std::size_t at = bytes_.size();
    bytes_.resize(at + n);
    if (n > 0) std::memcpy(bytes_.data() + at, data, n);
  }
  std::vector<std::byte> bytes_;
};

class Reader {
 public:
  explicit Reader(const std::vector<std::byte>& bytes) : bytes_(bytes) {}
  template <class T>
  T value() {
    T v;
    take(&v, sizeof v);
    return v;
  }
  template <class T>
  std::vector<T> list() {
    std::vector<T> v(value<std::uint64_t>());
    take(v.data(), v.size() * sizeof(T));
    return v;
  }

 private:
  void take(void* out, std::size_t n) {
    if (at_ + n > bytes_.size()) throw InternalError("mpi: a contour message ends early");
    if (n > 0) std::memcpy(out, bytes_.data() + at_, n);
    at_ += n;
  }
  const std::vector<std::byte>& bytes_;
  std::size_t at_ = 0;
};

// One rank's share of the band grid: its run of blocks, then those above it that its cubes read,
// and every input within reach of them.
struct Package {
  surface::ImplicitSettings settings;
  surface::BlockBounds bounds;
  std::vector<CellCoord<3>> blocks;
  std::uint64_t own = 0;  // the first `own` blocks are the rank's run
  std::vector<Vec<3>> points, normals, sheets, particles;
  std::vector<std::vector<Vec<3>>> droplets;
};

std::vector<std::byte> pack(const Package& p) {
  Writer w;
  w.value(p.settings);
  w.value(p.bounds);
  w.list(p.blocks);
  w.value(p.own);
  w.list(p.points);
  w.list(p.normals);
  w.list(p.sheets);
  w.list(p.particles);
  w.value(static_cast<std::uint64_t>(p.droplets.size()));
  for (const auto& d : p.droplets) w.list(d);
  return std::move(w.bytes());
}

Package unpack(const std::vector<std::byte>& bytes) {
  Reader r(bytes);
  Package p;
  p.settings = r.value<surface::ImplicitSettings>();
  p.bounds = r.value<surface::BlockBounds>();
  p.blocks = r.list<CellCoord<3>>();
  p.own = r.value<std::uint64_t>();
  p.points = r.list<Vec<3>>();
  p.normals = r.list<Vec<3>>();
  p.sheets = r.list<Vec<3>>();
  p.particles = r.list<Vec<3>>();
  p.droplets.resize(r.value<std::uint64_t>());
  for (auto& d : p.droplets) d = r.list<Vec<3>>();
  return p;
}

// The inputs of implicit_surface on the root.
struct Inputs {
  const std::vector<Vec<3>>& points;
  const std::vector<Vec<3>>& normals;
  const std::vector<Vec<3>>& sheets;
  const std::vector<std::vector<Vec<3>>>& droplets;
  const SparseGrid<3>& particles;
  const surface::ImplicitSettings& settings;
};

// Blocks [first, last) of the sorted `all`, the blocks of `all` above them, and what lies within reach.
Package package(const Inputs& in, const std::vector<CellCoord<3>>& all, const surface::BlockBounds& bounds,
                std::size_t first, std::size_t last) {
  Package p;
  p.settings = in.settings;
  p.bounds = bounds;
  p.own = last - first;
  if (first == last) return p;
  p.blocks.assign(all.begin() + static_cast<std::ptrdiff_t>(first),
                  all.begin() + static_cast<std::ptrdiff_t>(last));
  // A block's upper neighbours follow it in the sorted order: those outside the run lie after it.
  std::vector<CellCoord<3>> above;
  for (std::size_t b = first; b < last; ++b)
    for (int n = 1; n < 8; ++n) {
      const CellCoord<3> c = {all[b][0] + (n & 1), all[b][1] + ((n >> 1) & 1), all[b][2] + ((n >> 2) & 1)};
      const auto at =
          std::lower_bound(all.begin() + static_cast<std::ptrdiff_t>(last), all.end(), c, cell_before<3>);
      if (at != all.end() && *at == c) above.push_back(c);
    }
  std::sort(above.begin(), above.end(), cell_before<3>);
  above.erase(std::unique(above.begin(), above.end()), above.end());
  p.blocks.insert(p.blocks.end(), above.begin(), above.end());
  Vec<3> lo, hi;
  for (int k = 0; k < 3; ++k) lo[k] = INFINITY, hi[k] = -INFINITY;
  const double cell = in.settings.cell, reach = surface::implicit_reach(in.settings);
  for (const CellCoord<3>& b : p.blocks)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], cell * static_cast<double>(E * b[k]) - reach);
      hi[k] = std::max(hi[k], cell * static_cast<double>(E * (b[k] + 1)) + reach);
    }
  const auto inside = [&](const Vec<3>& x) {
    return x[0] >= lo[0] && x[0] <= hi[0] && x[1] >= lo[1] && x[1] <= hi[1] && x[2] >= lo[2] && x[2] <= hi[2];
  };
  for (std::size_t i = 0; i < in.points.size(); ++i)
    if (inside(in.points[i])) p.points.push_back(in.points[i]), p.normals.push_back(in.normals[i]);
  for (const Vec<3>& s : in.sheets)
    if (inside(s)) p.sheets.push_back(s);
  for (const auto& d : in.droplets)
    if (std::any_of(d.begin(), d.end(), inside)) p.droplets.push_back(d);
  for (std::uint32_t s = 0; s < in.particles.point_count(); ++s)
    if (inside(in.particles.local_point(s))) p.particles.push_back(in.particles.local_point(s));
  return p;
}

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// A rank's piece: its blocks filled and its run contoured.
surface::ContourPiece run(Package& p, std::uint64_t& evaluated) {
  if (p.own == 0) return {};
  SparseGrid<3> particles;
  particles.build(p.particles, Vec<3>{}, p.settings.rho, p.settings.threads);
  std::size_t count = 0;
  const surface::BlockField field = surface::band_field(p.points, p.normals, p.sheets, p.droplets, particles,
                                                        p.settings, std::move(p.blocks), &count);
  evaluated = count;
  surface::ContourPiece piece = surface::contour_piece(field, 0, p.own, p.bounds, 0.0, p.settings.threads);
  surface::check_closed_contour(piece.openings, p.settings.rho);
  return piece;
}

// A reply: 0 and the piece, or 1 (bad input), 2 (internal) and the message, or 3 (no package came).
std::vector<std::byte> reply(int status, const std::string& message, const surface::ContourPiece& piece,
                             std::uint64_t evaluated, double cpu) {
  Writer w;
  w.value(status);
  if (status != 0) {
    w.list(std::vector<char>(message.begin(), message.end()));
    return std::move(w.bytes());
  }
  w.value(evaluated);
  w.value(cpu);
  w.list(piece.corners);
  w.list(piece.keys);
  w.list(piece.points);
  return std::move(w.bytes());
}

void send_message(MPI_Comm comm, const std::vector<std::byte>& bytes, int to, int tag) {
  const std::uint64_t size = bytes.size();
  send_bytes(comm, &size, sizeof size, to, tag);
  send_bytes(comm, bytes.data(), bytes.size(), to, tag);
}

std::vector<std::byte> receive_message(MPI_Comm comm, int from, int tag) {
  std::uint64_t size = 0;
  receive_bytes(comm, &size, sizeof size, from, tag);
  std::vector<std::byte> bytes(size);
  receive_bytes(comm, bytes.data(), size, from, tag);
  return bytes;
}

// The root's word to the other ranks: 1, a contour request follows; 0, no more. Non-blocking on every
// rank (the two kinds of collective do not match), and the other ranks wait for it asleep between
// tests: they wait through rank 0's serial stages, and Open MPI's blocking wait would spin a core
// that rank 0's threads could use.
void announce(MPI_Comm comm, int root, int& go) {
  MPI_Request request;
  MPI_Ibcast(&go, 1, MPI_INT, root, comm, &request);
  int done = 0;
  MPI_Test(&request, &done, MPI_STATUS_IGNORE);
  while (!done) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    MPI_Test(&request, &done, MPI_STATUS_IGNORE);
  }
}

// Returns once a message from `from` with `tag` is waiting, asleep between probes (as announce()).
void await_message(MPI_Comm comm, int from, int tag) {
  int ready = 0;
  MPI_Iprobe(from, tag, comm, &ready, MPI_STATUS_IGNORE);
  while (!ready) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    MPI_Iprobe(from, tag, comm, &ready, MPI_STATUS_IGNORE);
  }
}

// Runs `work`, turning what it throws into a reply status and message.
template <class Work>
int guarded(Work&& work, std::string& message) {
  try {
    work();
    return 0;
  } catch (const InputError& e) {
    message = e.what();
    return 1;
  } catch (const std::bad_alloc&) {
    message = "surface: not enough memory for this rank's share of the band grid";
    return 1;
  } catch (const std::exception& e) {
    message = e.what();
    return 2;
  }
}

SurfaceMesh contour_shared(MPI_Comm comm, int root, const Inputs& in, std::size_t* evaluated,
                           BandShare& share) {
  std::vector<CellCoord<3>> blocks = surface::band_blocks(in.points, in.sheets, in.droplets, in.settings);
  if (blocks.empty()) return {};  // as contour() of no blocks: no rank is asked
  surface::BlockBounds bounds;
  bounds.lo = bounds.hi = blocks.front();
  for (const CellCoord<3>& b : blocks)
    for (int k = 0; k < 3; ++k)
      bounds.lo[k] = std::min(bounds.lo[k], b[k]), bounds.hi[k] = std::max(bounds.hi[k], b[k]);
  int go = 1;
  announce(comm, root, go);
  const int ranks = size_of(comm);
  const std::size_t n = blocks.size();
  const auto first = [&](int r) { return n * static_cast<std::size_t>(r) / static_cast<std::size_t>(ranks); };
  std::string failed;  // the root's own error, thrown once every rank has answered
  int status = 0;
  for (int r = 0; r < ranks; ++r) {
    if (r == root) continue;
    std::vector<std::byte> bytes;
    if (status == 0)
      status = guarded([&] { bytes = pack(package(in, blocks, bounds, first(r), first(r + 1))); }, failed);
    send_message(comm, status == 0 ? bytes : std::vector<std::byte>{}, r, kPackageTag);
  }
  std::vector<surface::ContourPiece> pieces(static_cast<std::size_t>(ranks));
  share.blocks.assign(static_cast<std::size_t>(ranks), 0);
  share.cpu_seconds.assign(static_cast<std::size_t>(ranks), 0.0);
  for (int r = 0; r < ranks; ++r) share.blocks[r] = first(r + 1) - first(r);
  std::uint64_t total = 0;
  if (status == 0)
    status = guarded(
        [&] {
          Package own = package(in, blocks, bounds, first(root), first(root + 1));
          std::uint64_t count = 0;
          const double cpu = cpu_seconds();
          pieces[root] = run(own, count);
          share.cpu_seconds[root] = cpu_seconds() - cpu;
          total += count;
        },
        failed);
  std::vector<CellCoord<3>>().swap(blocks);
  for (int r = 0; r < ranks; ++r) {  // every answer is taken, failed or not, so no rank is left waiting
    if (r == root) continue;
    await_message(comm, r, kPieceTag);
    const std::vector<std::byte> bytes = receive_message(comm, r, kPieceTag);
    Reader answer(bytes);
    const int their = answer.value<int>();
    if (their != 0) {
      const std::vector<char> text = answer.list<char>();
      if (status == 0 && their != 3) status = their, failed.assign(text.begin(), text.end());
      continue;
    }
    total += answer.value<std::uint64_t>();
    share.cpu_seconds[r] = answer.value<double>();
    pieces[r].corners = answer.list<std::uint64_t>();
    pieces[r].keys = answer.list<std::uint64_t>();
    pieces[r].points = answer.list<double>();
  }
  if (status == 1) throw InputError(failed);
  if (status != 0) throw InternalError(failed);
  if (evaluated) *evaluated = total;
  return surface::join_pieces(pieces, bounds, in.settings.cell, in.settings.threads,
                              in.settings.recheck_triangles);
}

}  // namespace

SharedContour::SharedContour(MPI_Comm comm, int root) : comm_(comm), root_(root) {}

SharedContour::~SharedContour() {
  int go = 0;
  announce(comm_, root_, go);
}

surface::ImplicitContour SharedContour::contour() const {
  return
      [comm = comm_, root = root_, last = last_](
          const std::vector<Vec<3>>& points, const std::vector<Vec<3>>& normals,
          const std::vector<Vec<3>>& sheets, const std::vector<std::vector<Vec<3>>>& droplets,
          const SparseGrid<3>& particles, const surface::ImplicitSettings& settings, std::size_t* evaluated) {
        return contour_shared(comm, root, {points, normals, sheets, droplets, particles, settings}, evaluated,
                              *last);
      };
}

void serve_contours(MPI_Comm comm, int root) {
  while (true) {
    int go = 0;
    announce(comm, root, go);
    if (!go) return;
    const std::vector<std::byte> bytes = receive_message(comm, root, kPackageTag);
    surface::ContourPiece piece;
    std::uint64_t evaluated = 0;
    std::string message;
    const double cpu = cpu_seconds();
    const int status = bytes.empty() ? 3
                                     : guarded(
                                           [&] {
                                             Package p = unpack(bytes);
                                             piece = run(p, evaluated);
                                           },
                                           message);
    send_message(comm, reply(status, message, piece, evaluated, cpu_seconds() - cpu), root, kPieceTag);
  }
}

}  // namespace brink::mpi
