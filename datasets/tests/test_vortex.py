"""The 2D vortex generator against the authors' own frames (marcos-sandim/boundary-detection)."""

import os

import numpy as np
import pytest

import vortex2d
from brinkdata import flows, rk4, sampling
from brinkdata.particle_io import read_particles, read_sidecar

from conftest import REPO

COMMITTED = os.path.join(REPO, "data", "sandim_vortex_frame100.dat")
# The authors' other frames (pdata.K.dat) are not in the repository: BRINK_VORTEX_DIR names a folder
# holding them; without it only the committed frame 100 is compared.
SHARED = os.environ.get("BRINK_VORTEX_DIR", "")


def test_rings_are_the_authors_initial_disk():
    disk = sampling.authors_vortex_disk()
    assert len(disk) == 1698
    r = np.hypot(disk[:, 0] - 0.5, disk[:, 1] - 0.75)
    assert r[-1] == 0.0 and np.isclose(r.max(), 0.15)
    if SHARED and os.path.exists(os.path.join(SHARED, "pdata.200.dat")):
        theirs = np.loadtxt(os.path.join(SHARED, "pdata.200.dat"))
        assert np.abs(disk - theirs).max() < 2e-6  # they print 6 digits


def test_frame_to_time_mapping():
    # Authors' frame K is flow time tau = 0.02 min(K, 200 - K); in the cos(pi t / 8) schedule
    # tau(t) = (8 / pi) sin(pi t / 8), so frame 100 (tau = 2) is t = 2.3003 and frame 200 is t = 8.
    assert np.isclose(vortex2d.authors_frame_time(100, 8.0), 8 / np.pi * np.arcsin(np.pi / 4))
    assert np.isclose(vortex2d.authors_frame_time(100, 8.0), 2.3003, atol=1e-4)
    assert np.isclose(vortex2d.authors_frame_time(200, 8.0), 8.0)
    assert np.isclose(vortex2d.authors_frame_time(150, 8.0),
                      8.0 - vortex2d.authors_frame_time(50, 8.0))
    with pytest.raises(ValueError):
        vortex2d.authors_frame_time(100, 6.0)  # T < 2 pi never reaches tau = 2


def authors_frames():
    frames = {}
    if os.path.exists(COMMITTED):
        frames[100] = COMMITTED
    for k in (1, 50, 150):
        path = os.path.join(SHARED, "pdata.%d.dat" % k)
        if SHARED and os.path.exists(path):
            frames[k] = path
    return frames


def test_reproduces_the_authors_frames(tmp_path):
    frames = authors_frames()
    if not frames:
        pytest.skip("no authors' frame (data/sandim_vortex_frame100.dat) found")
    ks = sorted(frames)
    assert vortex2d.main(["--sampling", "rings", "--authors-frames", *map(str, ks),
                          "--out-dir", str(tmp_path)]) == 0
    for k in ks:
        ours = read_particles(tmp_path / ("vortex2d_frame%03d.xyz" % k))
        theirs = np.loadtxt(frames[k])
        # Same particles in the same order, to their 6 printed digits (plus both RK4 errors).
        assert np.abs(ours - theirs).max() < 5e-6, k
        assert read_sidecar(tmp_path / ("vortex2d_frame%03d.xyz" % k))["rho"] == 0.022105


def test_counter_clockwise_sense_is_the_mirror_image(tmp_path):
    frames = authors_frames()
    if 100 not in frames:
        pytest.skip("no authors' frame 100")
    theirs = np.loadtxt(frames[100])
    assert vortex2d.main(["--sampling", "rings", "--authors-frames", "100", "--sense", "enright",
                          "--out-dir", str(tmp_path)]) == 0
    ours = read_particles(tmp_path / "vortex2d_frame100.xyz")
    assert np.abs(ours - theirs).max() > 0.1  # the formula's sense spirals the other way ...
    # ... into the mirror image x -> 1 - x of theirs, when started from the mirrored disk.
    mirror = lambda p: p * [-1, 1] + [1, 0]  # noqa: E731
    t = vortex2d.authors_frame_time(100, 8.0)
    moved = rk4.advect(mirror(sampling.authors_vortex_disk()), flows.single_vortex_2d(8.0), [t],
                       0.01)[0]
    assert np.abs(mirror(moved) - theirs).max() < 5e-6


def test_jittered_disk_count_and_rho(tmp_path):
    assert vortex2d.main(["--times", "0", "--out-dir", str(tmp_path)]) == 0
    meta = read_sidecar(tmp_path / "vortex2d_t0.xyz")
    points = read_particles(tmp_path / "vortex2d_t0.xyz")
    assert abs(len(points) - 1698) < 20 and meta["count"] == len(points)
    assert np.all(np.hypot(points[:, 0] - 0.5, points[:, 1] - 0.75) < 0.15)
    # Same mean spacing as the authors' disk, so the same rho to 1%.
    assert abs(meta["rho"] / 0.022105 - 1) < 0.01
