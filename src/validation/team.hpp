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

// Code that starts OpenMP teams of its own (Eigen's dense products and LU) takes omp_get_max_threads()
// as its size: this sets that to `threads`' team for the calling thread only (the value is per thread)
// and puts it back at the end of the scope, so a `threads` option reaches those teams too.
class ThreadLimit {
 public:
  explicit ThreadLimit(int threads) : saved_(omp_get_max_threads()) {
    omp_set_num_threads(team_size(threads));
  }
  ~ThreadLimit() { omp_set_num_threads(saved_); }
  ThreadLimit(const ThreadLimit&) = delete;
  ThreadLimit& operator=(const ThreadLimit&) = delete;

 private:
  int saved_;
};

}  // namespace brink
