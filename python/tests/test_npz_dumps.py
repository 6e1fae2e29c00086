"""PySPH .npz dumps that cost more than their size (issue 27 #9, #10), through the CLI: a pickle whose
'properties' dict has 300,000 keys took more than 120 s (a lookup per key over all keys), and one whose
4,000 keys alias one 1 MB array needed 4 GB (a copy per key). The first must read (the 60 s bound is a
guard against the quadratic step, not a speed test: it reads in about 2 s), the second is refused."""
import io
import subprocess
import zipfile

import numpy as np
import pytest

from conftest import requires


def npy_object(obj):
    """A .npy of one pickled object, as PySPH's dump writes particles.npy."""
    array = np.empty((), dtype=object)
    array[()] = obj
    out = io.BytesIO()
    np.save(out, array, allow_pickle=True)
    return out.getvalue()


def pysph_dump(path, arrays, properties):
    with zipfile.ZipFile(path, "w") as archive:
        archive.writestr("particles.npy", npy_object({"fluid": {"arrays": arrays, "properties": properties}}))
        archive.writestr("solver_data.npy", npy_object({"t": 0.5}))


def lattice():
    grid = np.indices((5, 5, 5)).reshape(3, -1).astype(float)
    return {"x": grid[0], "y": grid[1], "z": grid[2]}


@requires("npz")
def test_300000_property_keys_read_in_linear_time(cli, tmp_path):
    arrays = lattice()
    arrays["m"] = np.arange(125, dtype=np.float32)
    properties = {f"p{i}": {"stride": 1, "type": "double"} for i in range(300_000)}
    properties["m"] = {"stride": 1, "type": "float"}
    pysph_dump(tmp_path / "keys.npz", arrays, properties)
    done = subprocess.run([cli, "detect", "keys.npz", "-o", "out.vtu", "--rho", "1.5", "-q"], cwd=tmp_path,
                          capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    import brink
    _, attributes = brink.read(tmp_path / "out.vtu")
    assert np.array_equal(attributes["m"], arrays["m"])


@requires("npz")
def test_keys_aliasing_one_array_are_refused(cli, tmp_path):
    arrays = lattice()
    shared = np.zeros(125)
    for i in range(4000):
        arrays[f"a{i}"] = shared  # one object: the pickle's memo names it once, then 3,999 times by reference
    pysph_dump(tmp_path / "alias.npz", arrays, {})
    assert (tmp_path / "alias.npz").stat().st_size < 200_000
    done = subprocess.run([cli, "detect", "alias.npz", "-o", "out.txt", "--rho", "1.5", "-q"], cwd=tmp_path,
                          capture_output=True, text=True, timeout=60)
    assert done.returncode == 1
    assert done.stderr.startswith("brink: error: alias.npz: particles.npy['fluid']['arrays']: 'a1' is the same "
                                  "array as 'a0'"), done.stderr
    assert not (tmp_path / "out.txt").exists()
    # Distinct arrays of equal values are not aliases.
    arrays = lattice()
    arrays.update({f"a{i}": np.zeros(125) for i in range(3)})
    pysph_dump(tmp_path / "distinct.npz", arrays, {})
    done = subprocess.run([cli, "detect", "distinct.npz", "-o", "out.txt", "--rho", "1.5", "-q"], cwd=tmp_path,
                          capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
