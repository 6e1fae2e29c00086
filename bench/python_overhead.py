#!/usr/bin/env python3
"""What the Python layer adds to a call: brink.detect on a 100K-particle frame against the same
brink::find_boundary call timed in C++ inside the module (same process, array, options and threads).

The two are timed in turn, pair after pair, so drift in the machine's load affects both alike; the
overhead is the median of the pairs' ratios. Target (issue 12): at most 2 % of the C++ call.

Usage: PYTHONPATH=build/python /usr/bin/python3 bench/python_overhead.py [--repeats 15] [--threads 0]
"""
import argparse
import statistics
import time

import numpy as np

import brink
from brink import _brink


def frame(count=100_000, seed=2016):
    """A jittered cubic lattice of unit spacing (47^3 sites, the first `count` kept): a 3D block of
    fluid with rho = 1."""
    side = int(np.ceil(count ** (1 / 3)))
    grid = np.stack(np.meshgrid(*[np.arange(side, dtype=float)] * 3, indexing="ij"), axis=-1).reshape(-1, 3)
    jitter = np.random.default_rng(seed).uniform(-0.1, 0.1, grid.shape)
    return np.ascontiguousarray((grid + jitter)[:count])


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=15)
    parser.add_argument("--threads", type=int, default=0, help="0 = all cores")
    parser.add_argument("--method", default="hpr")
    args = parser.parse_args()

    points, rho = frame(), 1.0
    options = {"threads": args.threads}
    brink.detect(points, rho, method=args.method, **options)  # warm up: page in, start OpenMP's threads
    python_seconds, cpp_seconds = [], []
    for _ in range(args.repeats):
        start = time.perf_counter()
        brink.detect(points, rho, method=args.method, **options)
        python_seconds.append(time.perf_counter() - start)
        cpp_seconds.extend(_brink.time_find_boundary(points, rho, args.method, options, 1))

    ratios = [p / c for p, c in zip(python_seconds, cpp_seconds)]
    overhead = statistics.median(ratios) - 1.0
    print("frame: %d particles (3D), %s, rho %g, threads %s, %d pairs"
          % (len(points), args.method, rho, args.threads or "all", args.repeats))
    print("C++    brink::find_boundary  median %8.2f ms   min %8.2f ms"
          % (1e3 * statistics.median(cpp_seconds), 1e3 * min(cpp_seconds)))
    print("Python brink.detect          median %8.2f ms   min %8.2f ms"
          % (1e3 * statistics.median(python_seconds), 1e3 * min(python_seconds)))
    print("Python overhead: %+.2f %% of the C++ call (median of paired ratios; min vs min %+.2f %%), target <= 2 %%"
          % (100 * overhead, 100 * (min(python_seconds) / min(cpp_seconds) - 1)))


if __name__ == "__main__":
    main()
