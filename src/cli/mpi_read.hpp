// The read of one frame shared by the ranks (MPI builds only): each rank its share where the format
// allows, else rank 0 reads and scatters; rho (--rho auto: from the whole frame on rank 0) on every
// rank; a 3D frame on one plane refused as read_input refuses it. Collective.
#pragma once

#include <mpi.h>

#include "cli/common_options.hpp"
#include "cli/mpi_cli.hpp"
#include "mpi/distributed.hpp"
#include "mpi/distributed_read.hpp"

namespace brink::cli {

mpi::ReadShare read_distributed(MPI_Comm comm, const DistributedFrame& frame, const CommonArgs& common,
                                double& rho);

// read_distributed, then each rank's detection of the particles it owns (mpi::detect_owned), the
// share's buffers given up to the detection as it needs their memory; an error names the frame.
struct DetectedShare {
  mpi::ReadShare share;
  mpi::ShareOutcome outcome;
  double rho = 0.0;
};
DetectedShare read_and_detect(MPI_Comm comm, const DistributedFrame& frame, const CommonArgs& common,
                              Method method);

}  // namespace brink::cli
