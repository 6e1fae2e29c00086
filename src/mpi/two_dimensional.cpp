#include "mpi/two_dimensional.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>

#include "brink/error.hpp"
#include "mpi/collective.hpp"

namespace brink::mpi {
namespace {

// The lowest rank that holds particles (size when none does).
int first_holder(MPI_Comm comm, bool holds) {
  int rank = holds ? rank_of(comm) : size_of(comm);
  MPI_Allreduce(MPI_IN_PLACE, &rank, 1, MPI_INT, MPI_MIN, comm);
  return rank;
}

// The serial reader's refusal: particle 0's z and the first particle whose z differs from it.
std::string refusal(MPI_Comm comm, const io::ParticleData& data, std::uint64_t first,
                    const std::string& path) {
  const std::vector<double>& c = data.coordinates;
  const std::size_t n = data.size();
  double z0 = n > 0 ? c[2] : 0.0;
  MPI_Bcast(&z0, 1, MPI_DOUBLE, first_holder(comm, n > 0), comm);
  std::uint64_t other = std::numeric_limits<std::uint64_t>::max();
  for (std::size_t i = 0; i < n; ++i)
    if (c[3 * i + 2] != z0) {
      other = first + i;
      break;
    }
  MPI_Allreduce(MPI_IN_PLACE, &other, 1, MPI_UINT64_T, MPI_MIN, comm);
  const bool mine = other >= first && other - first < n;
  double z = mine ? c[3 * (other - first) + 2] : 0.0;
  MPI_Bcast(&z, 1, MPI_DOUBLE, first_holder(comm, mine), comm);
  return fmt::format(
      "{}: `dim` 2 would drop z, which is not constant (particle 0 has z = {}, particle {} has {}), "
      "and neither x nor y is; pass `drop_z` to drop it on purpose",
      path, z0, other, z);
}

}  // namespace

Plane choose_plane(MPI_Comm comm, const io::ParticleData& data, std::uint64_t first,
                   const io::ReadOptions& options, const std::string& path) {
  const std::size_t n = data.size();
  int dim = n > 0 ? data.dim : 0;
  MPI_Allreduce(MPI_IN_PLACE, &dim, 1, MPI_INT, MPI_MAX, comm);
  if (dim != 3) return Plane::keep;
  // An axis is constant when its least and greatest values over the frame agree (every coordinate
  // is finite, and -0 counts as 0 here as in the serial comparison).
  const double inf = std::numeric_limits<double>::infinity();
  double lower[3] = {inf, inf, inf}, upper[3] = {-inf, -inf, -inf};
  for (std::size_t i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a) {
      lower[a] = std::min(lower[a], data.coordinates[3 * i + a]);
      upper[a] = std::max(upper[a], data.coordinates[3 * i + a]);
    }
  MPI_Allreduce(MPI_IN_PLACE, lower, 3, MPI_DOUBLE, MPI_MIN, comm);
  MPI_Allreduce(MPI_IN_PLACE, upper, 3, MPI_DOUBLE, MPI_MAX, comm);
  const auto constant = [&](int a) { return lower[a] == upper[a]; };
  if (constant(2) || options.drop_z) return Plane::drop_z;
  if (constant(0)) return Plane::yz;
  if (constant(1)) return Plane::xz;
  const std::string message = refusal(comm, data, first, path);
  agree(comm, [&] { throw InputError(message); });
  return Plane::keep;  // not reached: agree throws
}

void project(io::ParticleData& data, Plane plane) {
  if (plane != Plane::yz && plane != Plane::xz) return;
  const int a = plane == Plane::yz ? 1 : 0;  // the varying one of x and y, then z
  const std::size_t n = data.size();
  std::vector<double>& c = data.coordinates;
  for (std::size_t i = 0; i < n; ++i) {
    const double u = c[3 * i + a], v = c[3 * i + 2];
    c[2 * i] = u;
    c[2 * i + 1] = v;
  }
  c.resize(2 * n);
  c.shrink_to_fit();
  data.dim = 2;
}

}  // namespace brink::mpi
