#!/usr/bin/env python3
"""What the Python layer adds to a call: brink.detect on a 100K-particle frame against the same
brink::find_boundary call timed in C++ inside the module (same process, array, options and threads).

The two are timed in turn, pair after pair (in alternating order), so drift in the machine's load affects both alike; the
overhead is the median of the pairs' ratios. On a busy machine that figure is as noisy as the call
itself, so a second one is taken within single calls: the wall time of brink.find_boundary (which also
copies the viewpoints out, so it costs more than brink.detect) less the seconds the library measured
for itself in that same call. A third figure is the layer's fixed cost per call, on a frame so small
(100 particles) that timing noise is microseconds: nothing it does depends on the frame's size (the
points are read in place, the flags handed over without a copy). Target (issue 12): at most 2 % of the
C++ call.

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
    parser.add_argument("--repeats", type=int, default=20)
    parser.add_argument("--threads", type=int, default=0, help="0 = all cores")
    parser.add_argument("--method", default="hpr")
    args = parser.parse_args()

    points, rho = frame(), 1.0
    options = {"threads": args.threads}
    brink.detect(points, rho, method=args.method, **options)  # warm up: page in, start OpenMP's threads
    python_seconds, cpp_seconds = [], []
    for pair in range(args.repeats):
        # Which goes first alternates, so neither always finds the caches or OpenMP's threads warmer.
        if pair % 2:
            cpp_seconds.extend(_brink.time_find_boundary(points, rho, args.method, options, 1))
        start = time.perf_counter()
        brink.detect(points, rho, method=args.method, **options)
        python_seconds.append(time.perf_counter() - start)
        if not pair % 2:
            cpp_seconds.extend(_brink.time_find_boundary(points, rho, args.method, options, 1))

    # The same pairing of the C++ call with itself: how far the paired figure strays by noise alone.
    control = []
    for pair in range(args.repeats):
        first, second = _brink.time_find_boundary(points, rho, args.method, options, 2)
        control.append(first / second if pair % 2 else second / first)

    within = []  # (Python wall seconds, the library's own seconds) of the same call
    for _ in range(args.repeats):
        start = time.perf_counter()
        result = brink.find_boundary(points, rho, method=args.method, **options)
        within.append((time.perf_counter() - start, result.seconds))

    tiny = frame(100)
    tiny_python, tiny_cpp = [], []
    for _ in range(1000):
        start = time.perf_counter()
        brink.detect(tiny, rho, method=args.method, **options)
        tiny_python.append(time.perf_counter() - start)
        tiny_cpp.extend(_brink.time_find_boundary(tiny, rho, args.method, options, 1))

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
    print("Noise floor: the C++ call against itself, paired the same way: %+.2f %%"
          % (100 * (statistics.median(control) - 1)))
    extra = [wall - library for wall, library in within]
    share = [(wall - library) / library for wall, library in within]
    print("Within one call: brink.find_boundary adds median %.3f ms (max %.3f ms) = %+.3f %% of the library's "
          "own time (max %+.3f %%)" % (1e3 * statistics.median(extra), 1e3 * max(extra),
                                       100 * statistics.median(share), 100 * max(share)))
    fixed = statistics.median(tiny_python) - statistics.median(tiny_cpp)
    print("Fixed cost of the Python layer per brink.detect call (100 particles, 1000 calls): %.1f us = %.4f %% "
          "of the 100K call's C++ median" % (1e6 * fixed, 100 * fixed / statistics.median(cpp_seconds)))


if __name__ == "__main__":
    main()
