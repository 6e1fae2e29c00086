"""The scripts in examples/ run as the README shows them, quickly, and print what they found."""
import importlib.util
import os
import subprocess
import sys

import numpy as np
import pytest

import brink
from conftest import FRAMES, SOURCE_DIR

EXAMPLES = SOURCE_DIR / "examples"


def run_example(name, *args):
    env = dict(os.environ, OMP_WAIT_POLICY="PASSIVE",
               PYTHONPATH=os.pathsep.join([os.path.dirname(os.path.dirname(brink.__file__)),
                                           os.environ.get("PYTHONPATH", "")]))
    done = subprocess.run([sys.executable, str(EXAMPLES / name), *map(str, args)], capture_output=True, text=True,
                          env=env, timeout=120)
    assert done.returncode == 0, done.stderr
    return done.stdout


def needs(module):
    return pytest.mark.skipif(importlib.util.find_spec(module) is None, reason=module + " is not installed")


@needs("pysph")
def test_pysph_frame():
    out = run_example("pysph_frame.py")
    assert out.startswith("PySPH array 'fluid': 2211 particles, ")
    boundary = int(out.split(", ")[1].split()[0])
    # The column's outline (4 sides of a 33 x 67 lattice) is 196 particles; HPR keeps about one layer.
    assert 150 < boundary < 400


@needs("open3d")
def test_open3d_cloud(tmp_path):
    out = run_example("open3d_cloud.py", "-o", tmp_path / "bunny.ply", "--threads", 2)
    path, rho = FRAMES["bunny_3d"]
    points, _ = brink.read(path)
    expected = int(brink.detect(points, rho).sum())
    assert out.startswith("bunny_volume_14k.ply: 14354 points, %d boundary" % expected)
    assert (tmp_path / "bunny.ply").stat().st_size > 0


def test_detector_frames_builtin_run():
    lines = run_example("detector_frames.py").splitlines()
    assert len(lines) == 5 and all(" boundary" in line for line in lines)


def test_detector_frames_files_equal_detect(tmp_path):
    names = ["dam_break_2d", "vortex_2d"]
    out = run_example("detector_frames.py", *(FRAMES[n][0] for n in names), "--rho", 0.03, "--out-dir", tmp_path)
    assert len(out.splitlines()) == 2
    for name in names:
        points, _ = brink.read(FRAMES[name][0])
        written, attributes = brink.read(tmp_path / (FRAMES[name][0].stem + ".ply"))
        np.testing.assert_array_equal(written, points)
        np.testing.assert_array_equal(attributes["boundary"], brink.detect(points, 0.03))
