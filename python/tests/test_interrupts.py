"""Ctrl-C during a long call (issue 27 #13): the library polls Python's signal handlers between chunks of
work, so KeyboardInterrupt stops detect(), find_boundary(), exact_boundary(), compare(), a Detector's
frame, boundary_normals(), the surface's band allocation, field and contouring, the wait for a Poisson
solve and the 2D curves while they run; it once took effect only when the call returned (signal at 1 s,
KeyboardInterrupt at 8.5 s). The calls of a few seconds below check that the interrupt comes out as
KeyboardInterrupt with no result; the call of minutes in a child is the one a brink without the polls
cannot pass. By hand the interrupt arrives 0.05-0.13 s after the signal (1.5M points, HPR and exact)."""
import os
import signal
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import brink
from conftest import requires

NOT_RETURNED = object()


@pytest.fixture(autouse=True)
def python_handles_sigint():
    # A shell's background job starts with SIGINT ignored, and Python then installs no handler: the
    # signals below would be lost.
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    yield
    signal.signal(signal.SIGINT, previous)


@pytest.fixture(scope="module")
def many_points():
    # Seconds of work for any method at rho = 1, far more than the 0.2 s before the signal.
    return np.random.default_rng(0).random((1_500_000, 3)) * 100


def interrupted_during(call):
    """Runs call() with a SIGINT 0.2 s in; True when it was stopped (no result returned)."""
    result = NOT_RETURNED
    timer = threading.Timer(0.2, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    try:
        result = call()
    except KeyboardInterrupt:
        pass
    finally:
        timer.join()
    return result is NOT_RETURNED


@pytest.mark.parametrize("name", ["detect_hpr", "exact_boundary", "find_boundary", "detector", "compare"])
def test_ctrl_c_stops_a_long_call(many_points, name):
    calls = {
        "detect_hpr": lambda: brink.detect(many_points, 1.0),
        "exact_boundary": lambda: brink.exact_boundary(many_points, 1.0),
        "find_boundary": lambda: brink.find_boundary(many_points, 1.0),
        "detector": lambda: brink.Detector(1.0).detect(many_points),
        "compare": lambda: brink.compare(many_points, 1.0, methods=["hpr"]),
    }
    assert interrupted_during(calls[name])


def test_ctrl_c_ends_a_call_of_minutes_in_a_child(tmp_path):
    # Every viewpoint sees all 1M points (visibility_radius 100): minutes of hulls (200K points took
    # 48 s). Stopped at 0.5 s, the child must end within the 60 s guard (a hang guard, not a timing:
    # by hand it ends 0.1 s after the signal), by KeyboardInterrupt from inside the call.
    script = tmp_path / "long_call.py"
    script.write_text(
        "import os, signal, threading\n"
        "import numpy as np\n"
        "import brink\n"
        "points = np.random.default_rng(0).random((1_000_000, 3)) * 30\n"
        "threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGINT)).start()\n"
        "try:\n"
        "    brink.detect(points, 1.0, visibility_radius=100.0, threads=2)\n"
        "    print('returned')\n"
        "except KeyboardInterrupt:\n"
        "    print('interrupted')\n")
    done = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, timeout=60,
                          env={**os.environ, "OMP_WAIT_POLICY": "PASSIVE"})
    assert done.stdout == "interrupted\n", done.stderr


def test_a_call_after_an_interrupt_gives_the_full_answer(many_points):
    few = many_points[:2000] / 10
    assert interrupted_during(lambda: brink.exact_boundary(many_points, 1.0))
    assert np.array_equal(brink.exact_boundary(few, 1.0), brink.exact_boundary(few.copy(), 1.0))
    assert brink.detect(few, 1.0).shape == (2000,)


def test_writers_refuse_what_readers_refuse(tmp_path):
    for name in ("none.xyz", "none.ply", "none.vtu"):
        with pytest.raises(brink.InputError, match="no particles to write"):
            brink.write(tmp_path / name, np.zeros((0, 3)))
        assert not (tmp_path / name).exists()
    with pytest.raises(brink.InputError, match=r"keep selects none"):
        brink.write(tmp_path / "kept.ply", np.ones((3, 3)), keep=np.zeros(3, dtype=bool))
    vertices = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [np.nan, 0, 0]], dtype=float)
    triangles = np.array([[0, 1, 2], [0, 1, 3]], dtype=np.uint32)
    for name in ("mesh.ply", "mesh.obj", "mesh.stl", "mesh.vtk"):
        with pytest.raises(brink.InputError, match="vertex 3: coordinate x is nan"):
            brink.write_mesh(tmp_path / name, vertices, triangles)
        assert not (tmp_path / name).exists()
    brink.write_mesh(tmp_path / "fine.ply", vertices[:3], triangles[:1])
    assert brink.read(tmp_path / "fine.ply")[0].shape == (3, 3)


def seconds_to_stop(call, at=0.2):
    """Runs call() with a SIGINT `at` s in; the seconds from the signal to the KeyboardInterrupt, or
    None when the call returned its result."""
    sent = []
    timer = threading.Timer(at, lambda: (sent.append(time.perf_counter()), os.kill(os.getpid(), signal.SIGINT)))
    timer.start()
    try:
        call()
        return None
    except KeyboardInterrupt:
        return time.perf_counter() - sent[0]
    finally:
        timer.join()


@pytest.fixture(scope="module")
def ball():
    """A ball of 300K particles with its flags and normals."""
    rng = np.random.default_rng(1)
    points = rng.normal(size=(300_000, 3))
    points = points / np.linalg.norm(points, axis=1)[:, None] * rng.random((300_000, 1)) ** (1 / 3) * 60
    flags = brink.detect(points, 2.0)
    return points, flags, brink.boundary_normals(points, flags, 2.0)


def test_ctrl_c_stops_the_surface_stages(ball):
    # What the signal meets is the normals' loop (a wide kernel: seconds), then the band's blocks being
    # allocated (1.3 s at this cell size, polled since issue 27) and the band field on a fine grid (30 s
    # uninterrupted). By hand (bench/interrupt_latency.py) each stops within 0.1 s of the signal.
    points, flags, normals = ball
    assert interrupted_during(lambda: brink.boundary_normals(points, flags, 2.0, h=6.0, support=10.0))
    assert interrupted_during(lambda: brink.reconstruct_surface(points, 2.0, is_boundary=flags, normals=normals,
                                                                cell_size=0.1))


# The two below bound the seconds from the signal to the KeyboardInterrupt by 3 s: a guard far above
# the 0.1 s they take, far below the 10-20 s the unpolled calls ran on (the interrupt then came when
# they returned).
@requires("open3d")
def test_ctrl_c_stops_waiting_for_the_poisson_solve(ball):
    # Open3D's solve (depth 9 on the ball: 12.7 s) cannot be stopped; under Ctrl-C the call stops
    # waiting for it and the solve ends in the background.
    points, flags, normals = ball
    after = seconds_to_stop(lambda: brink.reconstruct_surface(points, 2.0, is_boundary=flags, normals=normals,
                                                              surface="poisson", depth=9))
    assert after is not None and after < 3.0
    # The next solve waits for the abandoned one and gives its whole answer.
    few = points[:3000] / 6
    assert len(brink.reconstruct_surface(few, 2.0, surface="poisson", depth=6).triangles) > 0


def test_ctrl_c_stops_the_curves():
    # A disk of 2.4M particles (flags and normals made first): the curves' field and contouring took
    # 10.4 s unpolled.
    rng = np.random.default_rng(2)
    points = rng.random((3_000_000, 2)) * 1000
    points = points[np.linalg.norm(points - 500, axis=1) < 500]
    flags = brink.detect(points, 1.2)
    normals = brink.boundary_normals(points, flags, 1.2)
    after = seconds_to_stop(lambda: brink.reconstruct_curves(points, 1.2, is_boundary=flags, normals=normals,
                                                             offset=0.3), at=0.5)
    assert after is not None and after < 3.0
