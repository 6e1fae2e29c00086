"""Shared fixtures: the bundled frames of data/, the CLI and the direct C++ reference program.

CTest passes BRINK_SOURCE_DIR, BRINK_CLI and BRINK_REFERENCE; run by hand, the paths default to the
source tree and its build/ folder, and the tests that need a missing program are skipped."""
import os
import pathlib
import subprocess

import numpy as np
import pytest
from scipy.spatial import cKDTree

import brink

SOURCE_DIR = pathlib.Path(os.environ.get("BRINK_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
DATA = SOURCE_DIR / "data"

# The bundled frames with their rho (data/README.md).
FRAMES = {
    "dam_break_2d": (DATA / "dam_break_2d_t0.4.xyz", 0.038973316441317865),
    "vortex_2d": (DATA / "sandim_vortex_frame100.dat", 0.022105),
    "bunny_3d": (DATA / "bunny_volume_14k.ply", 0.30269443325815193),
}


def requires(part):
    """Marks a test of an optional part (brink.features()): skipped, saying why, in a build without it."""
    return pytest.mark.skipif(not brink.features()[part],
                              reason=f"this brink was built without {part} (BRINK_WITH_{part.upper()}=OFF)")


def _program(variable, default):
    path = os.environ.get(variable) or str(SOURCE_DIR / "build" / "bin" / default)
    return path if os.access(path, os.X_OK) else None


@pytest.fixture(scope="session")
def cli():
    path = _program("BRINK_CLI", "brink")
    if path is None:
        pytest.skip("the brink CLI is not built (set BRINK_CLI)")
    return path


@pytest.fixture(scope="session")
def reference():
    """Runs brink_python_reference: the C++ library's detect_boundary / exact_boundary called directly."""
    path = _program("BRINK_REFERENCE", "brink_python_reference")
    if path is None:
        pytest.skip("brink_python_reference is not built (set BRINK_REFERENCE)")

    def run(file, rho, method, threads=0):
        out = subprocess.run([path, str(file), repr(rho), method, str(threads)], check=True,
                             capture_output=True, text=True).stdout.strip()
        return np.frombuffer(out.encode(), dtype=np.uint8) == ord("1")

    return run


@pytest.fixture(scope="session")
def frames():
    """name -> (path, points, rho) for the bundled frames, read once."""
    return {name: (path, brink.read(path)[0], rho) for name, (path, rho) in FRAMES.items()}


def run_cli(cli, *args):
    """Runs the CLI; returns (exit code, stdout, stderr)."""
    done = subprocess.run([cli, *map(str, args)], capture_output=True, text=True)
    return done.returncode, done.stdout, done.stderr


def cli_flags(cli, tmp_path, file, rho, *options):
    """The CLI's flags for one file (its .txt output: one 0/1 per line)."""
    out = tmp_path / "cli_flags.txt"
    code, _, err = run_cli(cli, "detect", file, "-o", out, "--rho", repr(rho), "-q", *options)
    assert code == 0, err
    return np.loadtxt(out, dtype=np.uint8) == 1


def assert_cli_mesh(cli, tmp_path, path, rho, mesh, *options):
    """`brink reconstruct PATH --rho RHO OPTIONS...` writes the very OBJ bytes that brink.write_mesh
    writes for `mesh`."""
    code, _, err = run_cli(cli, "reconstruct", path, "-o", tmp_path / "cli.obj", "--rho", repr(rho), "-q",
                           *options)
    assert code == 0, err
    brink.write_mesh(tmp_path / "py.obj", mesh)
    assert (tmp_path / "py.obj").read_bytes() == (tmp_path / "cli.obj").read_bytes()


def boundary_to_vertices(points, rho, mesh):
    """The mean distance from the boundary particles to the mesh's nearest vertex: an upper bound of
    their distance to the mesh (a lower bound would need the triangles), for comparing two meshes."""
    boundary = points[brink.detect(points, rho)]
    return cKDTree(mesh.vertices).query(boundary)[0].mean()
