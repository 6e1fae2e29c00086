#!/usr/bin/python3
"""Seconds from a SIGINT to the KeyboardInterrupt in the long Python calls (issue 27: within 0.5 s),
the signal sent at a few moments into each call so that it meets each stage: the band's block
allocation (the first 1.3 s of a surface at cell 0.1 rho on a 300K ball), the band field after it, the
wait for Open3D's Poisson solve, and the 2D curves. Prints one line per call and moment.
Usage: OMP_WAIT_POLICY=PASSIVE bench/interrupt_latency.py"""
import os
import signal
import threading
import time

import numpy as np

import brink


def latency(call, at):
    sent = {}

    def fire():
        sent["at"] = time.perf_counter()
        os.kill(os.getpid(), signal.SIGINT)

    timer = threading.Timer(at, fire)
    start = time.perf_counter()
    timer.start()
    try:
        call()
        outcome = "returned"
    except KeyboardInterrupt:
        outcome = "interrupted"
    end = time.perf_counter()
    timer.join()
    return outcome, end - sent.get("at", end), end - start


def report(name, call, moments):
    for at in moments:
        outcome, after, total = latency(call, at)
        print(f"{name:<34} signal at {at:4.1f} s: {outcome}, {after:5.3f} s after the signal ({total:5.2f} s)")


def main():
    # A shell's background job starts with SIGINT ignored, and Python then installs no handler.
    signal.signal(signal.SIGINT, signal.default_int_handler)
    rng = np.random.default_rng(1)
    points = rng.normal(size=(300_000, 3))
    points = points / np.linalg.norm(points, axis=1)[:, None] * rng.random((300_000, 1)) ** (1 / 3) * 60
    flags = brink.detect(points, 2.0)
    normals = brink.boundary_normals(points, flags, 2.0)
    report("surface, cell 0.1 (blocks, field)",
           lambda: brink.reconstruct_surface(points, 2.0, is_boundary=flags, normals=normals, cell_size=0.1),
           (0.1, 0.5, 1.0, 3.0))
    if brink.features()["open3d"]:
        report("surface, poisson depth 10",
               lambda: brink.reconstruct_surface(points, 2.0, is_boundary=flags, normals=normals,
                                                 surface="poisson", depth=10),
               (0.5, 2.0))
    disk = np.random.default_rng(2).random((1_000_000, 2)) * 1000
    disk = disk[np.linalg.norm(disk - 500, axis=1) < 500]
    disk_flags = brink.detect(disk, 2.0)
    disk_normals = brink.boundary_normals(disk, disk_flags, 2.0)
    report("curves, 780K particles",
           lambda: brink.reconstruct_curves(disk, 2.0, is_boundary=disk_flags, normals=disk_normals, offset=0.5),
           (0.1, 0.3, 1.0))


if __name__ == "__main__":
    main()
