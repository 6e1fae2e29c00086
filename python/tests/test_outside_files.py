"""brink.write and brink.read stay within the files they are given (issue 27): no regular file is
renamed over a FIFO, device or socket; a file size limit is a clean InputError; an HDF5 file whose
data lives in other files is refused. Special files are made in tmp_path, never real devices."""
import os
import stat
import subprocess
import sys

import numpy as np
import pytest

import brink
from conftest import requires

POINTS = np.arange(30, dtype=float).reshape(10, 3)


def test_write_refuses_a_fifo_and_leaves_it_a_fifo(tmp_path):
    target = tmp_path / "out.xyz"
    os.mkfifo(target)
    with pytest.raises(brink.InputError, match=r"out\.xyz: not a regular file \(a FIFO\)"):
        brink.write(target, POINTS, labels={"boundary": np.ones(10, bool)})
    assert stat.S_ISFIFO(os.lstat(target).st_mode)
    assert [p.name for p in tmp_path.iterdir()] == ["out.xyz"]  # no temporary left


def test_write_refuses_a_device_node(tmp_path):
    target = tmp_path / "out.ply"
    try:
        os.mknod(target, stat.S_IFCHR | 0o600, os.makedev(1, 7))  # /dev/full's numbers, our own node
    except PermissionError:
        pytest.skip("mknod needs root")
    with pytest.raises(brink.InputError, match=r"out\.ply: not a regular file \(a character device\)"):
        brink.write(target, POINTS)
    assert stat.S_ISCHR(os.lstat(target).st_mode)


def test_file_size_limit_is_an_input_error(tmp_path):
    # A child Python (which ignores SIGXFSZ, as the CLI now does) under a 1 KiB RLIMIT_FSIZE.
    script = (
        "import resource, numpy as np, brink\n"
        "resource.setrlimit(resource.RLIMIT_FSIZE, (1024, 1024))\n"
        "try:\n"
        "    brink.write('big.ply', np.zeros((10000, 3)))\n"
        "except brink.InputError as e:\n"
        "    print(e)\n"
    )
    # This brink, wherever it was imported from (a relative PYTHONPATH would not hold in tmp_path).
    here = os.path.dirname(os.path.dirname(os.path.abspath(brink.__file__)))
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(filter(None, [here, os.environ.get("PYTHONPATH")])))
    run = subprocess.run([sys.executable, "-c", script], cwd=tmp_path, env=env, capture_output=True,
                         text=True)
    assert run.returncode == 0, run.stderr
    assert "big.ply: byte 1024: write failed: file size limit exceeded (ulimit -f)" in run.stdout
    assert list(tmp_path.iterdir()) == []  # the temporary removed


def _pysph(path, make_x):
    h5py = pytest.importorskip("h5py")
    with h5py.File(path, "w") as f:
        arrays = f.create_group("particles/fluid/arrays")
        arrays["y"] = np.arange(4.0)
        arrays["z"] = np.arange(4.0)
        make_x(h5py, arrays)


@requires("hdf5")
def test_hdf5_external_storage_is_refused(tmp_path):
    secret = tmp_path / "secret.bin"
    secret.write_bytes(np.arange(4.0).tobytes())
    _pysph(tmp_path / "ext.h5",
           lambda h5py, a: a.create_dataset("x", (4,), "<f8", external=[(str(secret), 0, 32)]))
    with pytest.raises(brink.InputError, match=r"ext\.h5: /particles/fluid/arrays/x: .*external storage"):
        brink.read(tmp_path / "ext.h5")


@requires("hdf5")
def test_hdf5_external_link_is_refused(tmp_path):
    _pysph(tmp_path / "other.h5", lambda h5py, a: a.create_dataset("x", data=np.arange(4.0)))
    _pysph(tmp_path / "link.h5",
           lambda h5py, a: a.__setitem__("x", h5py.ExternalLink(str(tmp_path / "other.h5"),
                                                                 "/particles/fluid/arrays/x")))
    with pytest.raises(brink.InputError, match=r"link\.h5: /particles/fluid/arrays/x: an external link"):
        brink.read(tmp_path / "link.h5")


def test_write_refuses_what_the_readers_refuse(tmp_path):
    # A NaN position was written, and then brink refused to read its own file.
    points = POINTS.copy()
    points[4, 1] = np.nan
    with pytest.raises(brink.InputError, match=r"nan\.ply: particle 4: coordinate y is nan"):
        brink.write(tmp_path / "nan.ply", points)
    assert list(tmp_path.iterdir()) == []
