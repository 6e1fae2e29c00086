"""The flags do not depend on the thread count, and the GIL is released while the library works."""
import os
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import brink


@pytest.mark.parametrize("method", ["hpr", "exact", "muller", "marrone"])
def test_flags_do_not_depend_on_threads(method, frames):
    _, points, rho = frames["bunny_3d"]
    one = brink.detect(points, rho, method=method, threads=1)
    np.testing.assert_array_equal(brink.detect(points, rho, method=method, threads=2), one)
    np.testing.assert_array_equal(brink.detect(points, rho, method=method, threads=3), one)


def test_exact_boundary_does_not_depend_on_threads(frames):
    _, points, rho = frames["dam_break_2d"]
    np.testing.assert_array_equal(brink.exact_boundary(points, rho, threads=1),
                                  brink.exact_boundary(points, rho, threads=2))


def test_other_python_threads_run_during_a_call():
    points = np.random.default_rng(5).random((120_000, 3))
    done = threading.Event()
    call = []

    def work():
        start = time.perf_counter()
        brink.detect(points, 0.02, threads=1)
        call.extend([start, time.perf_counter()])
        done.set()

    worker = threading.Thread(target=work)
    ticks = []
    worker.start()
    while not done.is_set():
        ticks.append(time.perf_counter())
        time.sleep(0.001)
    worker.join()
    start, end = call
    assert end - start > 0.05, "the call is too short to tell"
    # Holding the GIL, the call would stall this loop for its whole length: no tick inside it, and one
    # gap as long as the call.
    inside = [t for t in ticks if start < t < end]
    assert len(inside) >= 10
    assert max(np.diff([start, *inside, end])) < (end - start) / 2


def test_detector_shared_by_threads_gives_each_its_own_frame(frames):
    # Calls from two Python threads take turns on one Detector's buffers instead of mixing them.
    rho = 0.03
    detector = brink.Detector(rho=rho, threads=1)
    names = ["dam_break_2d", "vortex_2d"]
    expected = {name: brink.detect(frames[name][1], rho, threads=1) for name in names}
    results = {name: [] for name in names}

    def run(name):
        for _ in range(3):
            results[name].append(detector.detect(frames[name][1]))

    threads = [threading.Thread(target=run, args=(name,)) for name in names]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for name in names:
        assert len(results[name]) == 3
        for flags in results[name]:
            np.testing.assert_array_equal(flags, expected[name])


def test_huge_omp_num_threads_is_capped_in_every_thread():
    # OMP_NUM_THREADS=100000 crashed libgomp with threads=0 (issue 27); a thread other than the main
    # one reads the environment's value, so the cap is the library's, not one omp_set_num_threads call.
    script = ("import threading, numpy as np, brink\n"
              "p = np.random.default_rng(3).random((400, 3))\n"
              "one = brink.detect(p, 0.3, threads=1)\n"
              "out = []\n"
              "t = threading.Thread(target=lambda: out.append(brink.detect(p, 0.3)))\n"
              "t.start(); t.join()\n"
              "assert (brink.detect(p, 0.3) == one).all() and (out[0] == one).all()\n")
    env = dict(os.environ, OMP_NUM_THREADS="100000")
    done = subprocess.run([sys.executable, "-c", script], env=env, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
