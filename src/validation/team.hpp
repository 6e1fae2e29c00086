// The OpenMP team for a `threads` option.
#pragma once

#include <omp.h>

#include <algorithm>

#include "validation/checks.hpp"

namespace brink {

// 0 means OpenMP's default, which OMP_NUM_THREADS sets: capped at kMaxThreads, as --threads is, since
// OMP_NUM_THREADS=100000 crashed libgomp (issue 27). omp_set_num_threads in the CLI covers its own
// thread only; Python's threads read the environment's value.
inline int team_size(int threads) {
  return threads > 0 ? threads : std::min(omp_get_max_threads(), kMaxThreads);
}

}  // namespace brink
