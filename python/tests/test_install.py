"""cmake --install puts a working package where the interpreter looks under the prefix."""
import os
import pathlib
import shutil
import subprocess
import sys

import pytest

BUILD_DIR = os.environ.get("BRINK_BUILD_DIR")
INSTALL_DIR = os.environ.get("BRINK_PYTHON_INSTALL_DIR")


@pytest.mark.skipif(not (BUILD_DIR and INSTALL_DIR and shutil.which("cmake")),
                    reason="needs BRINK_BUILD_DIR and BRINK_PYTHON_INSTALL_DIR (set by CTest) and cmake")
def test_installed_package_imports_and_detects(tmp_path):
    subprocess.run(["cmake", "--install", BUILD_DIR, "--prefix", str(tmp_path), "--component", "python"],
                   check=True, capture_output=True)
    site = tmp_path / INSTALL_DIR
    code = ("import brink, numpy as np; print(brink.__file__); "
            "print(int(brink.detect(np.random.default_rng(0).random((500, 3)), 0.1).sum()))")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                          env=dict(os.environ, PYTHONPATH=str(site)), cwd=tmp_path)
    location, count = done.stdout.split()
    assert pathlib.Path(location).is_relative_to(site)
    assert 0 < int(count) <= 500
    # The type stubs come along, for a type checker to find.
    source = pathlib.Path(__file__).resolve().parents[1] / "brink"
    for name in ("__init__.pyi", "py.typed"):
        assert (site / "brink" / name).read_bytes() == (source / name).read_bytes(), name
