"""`pip install .` gives a real package: a wheel with dist-info, type information and the Poisson
plug-in beside the module, installed into a fresh venv that sees Debian's numpy. The wheel is built by
setup.py from the CMake build folder the tests run in (BRINK_CMAKE_BUILD_DIR: nothing is recompiled)."""
import os
import pathlib
import re
import subprocess
import sys

import pytest

import brink
from conftest import requires

ROOT = pathlib.Path(__file__).resolve().parents[2]
BUILD_DIR = os.environ.get("BRINK_BUILD_DIR")

pytestmark = pytest.mark.skipif(not BUILD_DIR, reason="needs BRINK_BUILD_DIR (set by CTest)")


@pytest.fixture(scope="module")
def venv(tmp_path_factory):
    where = tmp_path_factory.mktemp("venv") / "v"
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(where)], check=True)
    python = where / "bin" / "python"
    # setup.py writes setuptools' build/ and egg-info beside itself: keep them out of the checkout's way.
    env = dict(os.environ, BRINK_CMAKE_BUILD_DIR=BUILD_DIR, PYTHONPATH="", PIP_NO_INDEX="1")
    done = subprocess.run([str(python), "-m", "pip", "install", "--no-build-isolation", "--no-deps", "-q",
                           str(ROOT)], capture_output=True, text=True, env=env)
    assert done.returncode == 0, done.stdout + done.stderr
    return python


def run(python, code):
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "BRINK_POISSON_MODULE")}
    done = subprocess.run([str(python), "-c", code], capture_output=True, text=True, env=env, cwd="/")
    assert done.returncode == 0, done.stderr
    return done.stdout


def cmake_version():
    text = (ROOT / "CMakeLists.txt").read_text()
    return re.search(r"project\(brink VERSION ([0-9.]+)", text).group(1)


def test_metadata_names_the_cmake_version_and_the_licence(venv):
    out = run(venv, "import importlib.metadata as m; d = m.metadata('brink'); "
                    "print(m.version('brink')); print(d['License'])")
    version, licence = out.split("\n")[:2]
    assert version == cmake_version()
    assert licence == "GPL-3.0-or-later"


def test_module_imports_from_the_venv_with_its_type_information(venv):
    out = run(venv, "import brink, pathlib; p = pathlib.Path(brink.__file__).parent; print(p); "
                    "print(sorted(f.name for f in p.iterdir()))")
    location, names = out.split("\n")[:2]
    assert pathlib.Path(location).is_relative_to(venv.parent.parent)
    assert "py.typed" in names
    assert ("libbrink_open3d.so" in names) == brink.features()["open3d"]
    assert (pathlib.Path(location) / "__init__.pyi").exists() or "_brink.pyi" in names


@requires("open3d")
def test_poisson_loads_the_plugin_beside_the_module(venv):
    # A lattice ball; which plug-in file the process mapped shows the lookup found the wheel's own
    # (beside _brink, by dladdr), not the build tree's.
    code = ("import brink, numpy as np, pathlib\n"
            "g = np.stack(np.meshgrid(*[np.arange(-5.0, 6.0)] * 3, indexing='ij'), -1).reshape(-1, 3)\n"
            "p = g[np.linalg.norm(g, axis=1) <= 5]\n"
            "mesh = brink.reconstruct_surface(p, 1.0, surface='poisson', depth=5)\n"
            "print(len(mesh.triangles), brink.inspect_mesh(mesh)['closed'])\n"
            "maps = pathlib.Path('/proc/self/maps').read_text().split()\n"
            "print(sorted({m for m in maps if m.endswith('libbrink_open3d.so')}))\n")
    triangles, closed, mapped = run(venv, code).split(maxsplit=2)
    assert int(triangles) > 100 and closed == "True"
    assert pathlib.Path(eval(mapped)[0]).is_relative_to(venv.parent.parent)
