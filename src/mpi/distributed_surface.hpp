// The band surface of one frame shared by the ranks of a communicator: the root, which holds the
// frame, cuts the band grid's sorted blocks into one run per rank and sends each rank its run, the
// blocks just above it (whose values its cubes read) and the oriented points, sheets, droplets and
// particles within reach of them (surface::implicit_reach: a ghost band wide enough that every value
// equals the serial one); each rank fills its blocks and contours its cubes; the root joins the
// pieces on the global edge keys of the triangulation (surface::join_pieces). The mesh equals
// surface::implicit_surface's vertex for vertex, in the same order.
#pragma once

#include <mpi.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "surface/implicit_surface.hpp"

namespace brink::mpi {

// How the last shared contour went, by rank: the blocks of its run and the CPU seconds of filling and
// contouring them (its process's CPU clock, every thread).
struct BandShare {
  std::vector<std::uint64_t> blocks;
  std::vector<double> cpu_seconds;
};

// On the root: what reconstruct_surface calls instead of implicit_surface while it lives; its end
// (the destructor, on success or while an exception unwinds) lets serve_contours() return on the
// other ranks. Collective with them.
class SharedContour {
 public:
  explicit SharedContour(MPI_Comm comm, int root = 0);
  ~SharedContour();
  SharedContour(const SharedContour&) = delete;
  SharedContour& operator=(const SharedContour&) = delete;
  surface::ImplicitContour contour() const;
  const BandShare& last() const { return *last_; }

 private:
  MPI_Comm comm_;
  int root_;
  std::shared_ptr<BandShare> last_ = std::make_shared<BandShare>();
};

// On every rank but the root: contours the root's requests until its SharedContour ends.
void serve_contours(MPI_Comm comm, int root = 0);

}  // namespace brink::mpi
